#pragma once
// Reading and writing arena files for the command line: JSON or .argos, chosen by extension
// (or by content when the extension says neither), written atomically. A design result reads
// as the arena it records.
#include <filesystem>
#include <optional>
#include <string>

#include "core/arena/arena.hpp"
#include "core/arena/problem.hpp"
#include "core/formats/design_json.hpp"  // preset_as_recorded

namespace sms::cli {

enum class FileKind { Json, Argos };

struct LoadedArena {
  std::optional<Arena> arena;
  Problems problems;  // from reading the file (not validation)
  std::string error;  // set when the file could not be read at all
};

std::optional<std::string> read_text_file(const std::filesystem::path& path, std::string& error);
FileKind kind_of(const std::filesystem::path& path, const std::string& content);
LoadedArena load_arena(const std::filesystem::path& path);

// Writes through a temporary file and a rename, so the old file survives any failure.
bool write_text_file_atomically(const std::filesystem::path& path, const std::string& content, std::string& error);

// Prints problems as "FILE:LINE: PATH: MESSAGE" lines on stderr; returns the error count.
int report_problems(const std::filesystem::path& file, const Problems& problems);

// Loads a file and prints its problems; returns the arena only when it could be read without
// errors, else sets `exit_code` (3: unreadable, 1: errors in it).
std::optional<Arena> load_or_report(const std::filesystem::path& input, int& exit_code);
// Validates an arena about to be simulated; prints every problem and returns false (setting
// `exit_code` to 1) when there is an error.
bool valid_or_report(const std::filesystem::path& input, const Arena& arena, int& exit_code);
// Writes atomically; on failure prints why and sets `exit_code` to 3.
bool write_or_report(const std::filesystem::path& output, const std::string& content, int& exit_code);

}  // namespace sms::cli
