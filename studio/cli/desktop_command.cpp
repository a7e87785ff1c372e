#include "studio/cli/desktop_command.hpp"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include "studio/cli/commands.hpp"

namespace sms::cli {

namespace {

// The window is its own program (it links libGL; this one links OSMesa), installed beside
// this one: `studio desktop` runs it with the same arguments.
void desktop(const std::vector<std::string>& args, int& exit_code) {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const auto program = self.parent_path() / "studio-desktop";
  if (ec || !std::filesystem::exists(program)) {
    std::cerr << "studio: the desktop window (studio-desktop) was not built here: it needs GLFW and OpenGL "
                 "(scripts/setup.sh installs them); `studio render-ui` draws the builder off-screen\n";
    exit_code = kExitIo;
    return;
  }
  std::vector<std::string> words{program.string()};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  execv(argv[0], argv.data());
  std::cerr << "studio: cannot run " << program.string() << "\n";
  exit_code = kExitIo;
}

}  // namespace

void add_desktop(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("desktop", "Open the builder in a desktop window (GLFW + Dear ImGui); studio desktop --help lists its options");
  cmd->prefix_command();  // every argument goes to the window program
  cmd->set_help_flag();
  cmd->callback([cmd, &exit_code] { desktop(cmd->remaining(), exit_code); });
}

}  // namespace sms::cli
