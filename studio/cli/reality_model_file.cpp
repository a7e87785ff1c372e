#include "studio/cli/reality_model_file.hpp"

#include <iostream>

#include "core/formats/reality_model_json.hpp"
#include "studio/cli/arena_files.hpp"
#include "studio/cli/commands.hpp"

namespace sms::cli {

std::optional<sim::RealityModel> load_reality_model_or_report(const std::string& path, const Arena& arena, int& exit_code) {
  if (path.empty()) return reality_model_of(arena);
  std::string error;
  const auto text = read_text_file(path, error);
  if (!text) {
    std::cerr << "studio: " << error << "\n";
    exit_code = kExitIo;
    return std::nullopt;
  }
  auto read = read_reality_model_json(*text);
  for (const std::string& e : read.errors) std::cerr << path << ": " << e << "\n";
  if (!read.model) exit_code = kExitBadInput;
  return std::move(read.model);
}

}  // namespace sms::cli
