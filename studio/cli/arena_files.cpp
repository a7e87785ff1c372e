#include "studio/cli/arena_files.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/formats/arena_argos.hpp"
#include "core/arena/validation.hpp"
#include "core/formats/arena_json.hpp"
#include "core/formats/design_json.hpp"
#include "studio/cli/commands.hpp"

namespace sms::cli {

namespace fs = std::filesystem;

namespace {
constexpr std::uintmax_t kMaxFileSize = 64ull << 20;  // an arena file is kilobytes; refuse giants


// "-": the whole of stdin (a program piping an arena in; mpirun forwards it to rank 0).
std::optional<std::string> read_stdin(std::string& error) {
  std::string content;
  char buffer[65536];
  while (std::cin.read(buffer, sizeof buffer) || std::cin.gcount() > 0) {
    content.append(buffer, static_cast<std::size_t>(std::cin.gcount()));
    if (content.size() > kMaxFileSize) {
      error = "cannot read the arena on stdin: larger than 64 MiB";
      return std::nullopt;
    }
  }
  if (std::cin.bad()) {
    error = "cannot read the arena on stdin";
    return std::nullopt;
  }
  return content;
}

}  // namespace

std::optional<std::string> read_text_file(const fs::path& path, std::string& error) {
  if (path == "-") return read_stdin(error);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    error = "cannot read " + path.string() + ": " + (fs::exists(path, ec) ? "not a regular file" : "no such file");
    return std::nullopt;
  }
  if (fs::file_size(path, ec) > kMaxFileSize) {
    error = "cannot read " + path.string() + ": larger than 64 MiB";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot read " + path.string() + ": " + std::strerror(errno);
    return std::nullopt;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

FileKind kind_of(const fs::path& path, const std::string& content) {
  const std::string ext = path.extension().string();
  if (ext == ".argos" || ext == ".xml") return FileKind::Argos;
  if (ext == ".json") return FileKind::Json;
  const auto first = content.find_first_not_of(" \t\r\n");
  return first != std::string::npos && content[first] == '<' ? FileKind::Argos : FileKind::Json;
}

LoadedArena load_arena(const fs::path& path) {
  LoadedArena loaded;
  const auto content = read_text_file(path, loaded.error);
  if (!content) return loaded;
  if (kind_of(path, *content) == FileKind::Argos) {
    auto result = read_arena_argos(*content);
    loaded.arena = std::move(result.arena);
    loaded.problems = std::move(result.problems);
  } else if (is_design_result(*content)) {
    auto result = read_designed_arena(*content);
    loaded.arena = std::move(result.arena);
    loaded.problems = std::move(result.problems);
  } else {
    auto result = read_arena_json(*content);
    loaded.arena = std::move(result.arena);
    loaded.problems = std::move(result.problems);
  }
  return loaded;
}

bool write_text_file_atomically(const fs::path& path, const std::string& content, std::string& error) {
  const fs::path temporary = path.string() + ".tmp-studio";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      error = "cannot write " + path.string() + ": " + std::strerror(errno);
      return false;
    }
    out << content;
    out.flush();
    if (!out) {
      error = "cannot write " + path.string() + ": " + std::strerror(errno);
      std::error_code ignored;
      fs::remove(temporary, ignored);
      return false;
    }
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) {
    error = "cannot write " + path.string() + ": " + ec.message();
    fs::remove(temporary, ec);
    return false;
  }
  return true;
}

int report_problems(const fs::path& file, const Problems& problems) {
  int errors = 0;
  for (const Problem& p : problems) {
    std::cerr << file.string() << ":" << (p.line > 0 ? std::to_string(p.line) + ":" : "") << " "
              << (p.severity == Severity::Error ? "error: " : "warning: ") << (p.path.empty() ? "" : p.path + ": ") << p.message
              << "\n";
    if (p.severity == Severity::Error) ++errors;
  }
  return errors;
}

// Loads and reports; returns the arena only when the file could be read without errors.
std::optional<Arena> load_or_report(const fs::path& input, int& exit_code) {
  LoadedArena loaded = load_arena(input);
  if (!loaded.error.empty()) {
    std::cerr << "studio: " << loaded.error << "\n";
    exit_code = kExitIo;
    return std::nullopt;
  }
  report_problems(input, loaded.problems);
  if (!loaded.arena) {
    std::cerr << "studio: " << input.string() << " could not be read (see the errors above)\n";
    exit_code = kExitBadInput;
  }
  return std::move(loaded.arena);
}

bool write_or_report(const fs::path& output, const std::string& content, int& exit_code) {
  std::string error;
  if (write_text_file_atomically(output, content, error)) return true;
  std::cerr << "studio: " << error << "\n";
  exit_code = kExitIo;
  return false;
}

bool valid_or_report(const fs::path& input, const Arena& arena, int& exit_code) {
  if (report_problems(input, validate(arena)) == 0) return true;
  std::cerr << "studio: " << input.string() << " has errors (see above); fix them before simulating\n";
  exit_code = kExitBadInput;
  return false;
}

}  // namespace sms::cli
