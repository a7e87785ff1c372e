#include "studio/cli/stop_on_signals.hpp"

#include <atomic>
#include <csignal>

namespace sms::cli {

namespace {

std::atomic<exec::Evaluator*> g_running{nullptr};
extern "C" void on_interrupt(int) {
  if (exec::Evaluator* e = g_running.load()) e->request_stop();
}

}  // namespace

StopOnSignals::StopOnSignals(exec::Evaluator& evaluator) {
  g_running.store(&evaluator);
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGUSR1, on_interrupt);
}

StopOnSignals::~StopOnSignals() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGUSR1, SIG_DFL);
  g_running.store(nullptr);
}

}  // namespace sms::cli
