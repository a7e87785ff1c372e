#pragma once
// The one thread that renders (ImGui's context is a global and an OpenGL context belongs to a
// thread). Callers from any thread queue a drawing and get its image back as a future; the
// OSMesa context is made on the thread at the first request and reused, so only the first
// frame pays for it.
#include <condition_variable>
#include <deque>
#include <future>
#include <memory>
#include <mutex>
#include <thread>

#include "studio/render/offscreen_renderer.hpp"

namespace sms::render {

class RenderThread {
 public:
  RenderThread();
  ~RenderThread();
  RenderThread(const RenderThread&) = delete;
  RenderThread& operator=(const RenderThread&) = delete;

  // The future throws RenderError for an impossible size or a renderer that cannot start.
  std::future<Image> submit(int width, int height, DrawFunction draw);
  Image render(int width, int height, DrawFunction draw) { return submit(width, height, std::move(draw)).get(); }

 private:
  struct Request {
    int width = 0, height = 0;
    DrawFunction draw;
    std::promise<Image> result;
  };
  void work();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Request> queue_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace sms::render
