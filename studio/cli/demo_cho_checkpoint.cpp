#include "studio/cli/demo_cho_checkpoint.hpp"

#include <iostream>
#include <utility>

#include "studio/cli/arena_files.hpp"

namespace sms::cli {

DemoChoCheckpoint::DemoChoCheckpoint(design::DemoChoObserver& next, std::filesystem::path path, const design::DemoChoSettings& settings,
                                     DesignContext context, design::DemoChoResult earlier, const exec::RunCache* cache,
                                     store::RunCacheFile* cache_file)
    : next_(next), path_(std::move(path)), settings_(settings), context_(std::move(context)), so_far_(std::move(earlier)), cache_(cache),
      cache_file_(cache_file), earlier_seconds_(context_.seconds) {}

void DemoChoCheckpoint::on_event(const design::DemoChoEvent& event) {
  next_.on_event(event);
  design::add_event(so_far_, event);
  so_far_.stopped = true;
  so_far_.end = design::DemoChoEnd::Stopped;
  std::string error;
  if (cache_ && cache_file_ && !cache_file_->append(*cache_, error)) {
    // Without its runs the saved result could not be resumed to what it would have become.
    if (!warned_) std::cerr << "studio: could not save the run cache: " << error << "\n";
    warned_ = true;
    return;
  }
  if (path_.empty()) return;
  context_.seconds = earlier_seconds_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // A full disk must not end a design of hours: the final write reports it again, with an exit code.
  if (!write_text_file_atomically(path_, write_demo_cho_json(so_far_, settings_, context_), error) && !warned_) {
    std::cerr << "studio: could not save the design so far: " << error << "\n";
    warned_ = true;
  }
}

}  // namespace sms::cli
