#include "studio/cli/sibling_program.hpp"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <iostream>

#include "studio/cli/commands.hpp"

namespace sms::cli {

namespace {

void run_in_place(const std::string& program, const std::vector<std::string>& args, const std::string& missing, int& exit_code) {
  const std::filesystem::path path = sibling_program(program);
  if (path.empty() || !std::filesystem::exists(path)) {
    std::cerr << "studio: " << missing << "\n";
    exit_code = kExitIo;
    return;
  }
  std::vector<std::string> words{path.string()};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  execv(argv[0], argv.data());
  std::cerr << "studio: cannot run " << path.string() << "\n";
  exit_code = kExitIo;
}

}  // namespace

std::filesystem::path sibling_program(const std::string& name) {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return self.parent_path() / name;
}

void add_forwarded_subcommand(CLI::App& app, const std::string& name, const std::string& description, const std::string& program,
                              const std::string& missing, int& exit_code) {
  auto* cmd = app.add_subcommand(name, description);
  cmd->prefix_command();  // every argument goes to the program, --help included
  cmd->set_help_flag();
  cmd->callback([cmd, program, missing, &exit_code] { run_in_place(program, cmd->remaining(), missing, exit_code); });
}

}  // namespace sms::cli
