#pragma once
// The studio's subcommands. Each returns the process exit code:
// 0 success, 1 the input has errors, 3 a file could not be read or written, 4 the runs
// failed for another reason (an MPI worker rank that stopped answering), 130 stopped by a
// signal with a partial result.
#include <string>

namespace CLI {
class App;
}

namespace sms::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitUsage = 2;  // what CLI11 returns for a wrong command line
inline constexpr int kExitIo = 3;
inline constexpr int kExitFailure = 4;

// Registers every subcommand on the application; the chosen one sets `exit_code`.
void register_commands(CLI::App& app, int& exit_code);

}  // namespace sms::cli
