#include "studio/render/render_thread.hpp"

namespace sms::render {

RenderThread::RenderThread() : thread_([this] { work(); }) {}

RenderThread::~RenderThread() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

std::future<Image> RenderThread::submit(int width, int height, DrawFunction draw) {
  Request request{width, height, std::move(draw), {}};
  std::future<Image> result = request.result.get_future();
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(request));
  }
  wake_.notify_one();
  return result;
}

void RenderThread::work() {
  std::unique_ptr<OffscreenRenderer> renderer;
  for (;;) {
    Request request;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping, and every request answered
      request = std::move(queue_.front());
      queue_.pop_front();
    }
    try {
      if (!renderer) renderer = std::make_unique<OffscreenRenderer>();
      request.result.set_value(renderer->render(request.width, request.height, request.draw));
    } catch (...) {
      request.result.set_exception(std::current_exception());
    }
  }
}

}  // namespace sms::render
