#pragma once
// Programs installed beside `studio` and run in its place: studio-desktop (it links libGL,
// which the off-screen renderer's OSMesa must not meet in one process) and studio-serve (the
// server's libraries -- cpp-httplib with OpenSSL, SQLite -- which every other command would
// otherwise load at start).
#include <filesystem>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace sms::cli {

// The program `name` in the directory of the running executable; empty when that cannot be told.
std::filesystem::path sibling_program(const std::string& name);

// A subcommand whose arguments, every one, go to the sibling `program`, which replaces this
// process (same pid, so whoever started `studio` can signal it). When the program is missing,
// `missing` is printed and exit_code is the studio's I/O failure.
void add_forwarded_subcommand(CLI::App& app, const std::string& name, const std::string& description, const std::string& program,
                              const std::string& missing, int& exit_code);

}  // namespace sms::cli
