#pragma once
// The studio's own arena file: JSON, versioned, lossless. docs/formats.md describes it.
#include <optional>
#include <string>
#include <string_view>

#include "core/arena/arena.hpp"
#include "core/arena/problem.hpp"

namespace sms {

inline constexpr std::string_view kArenaFormatName = "swarm-mission-studio/arena";
// Version 2 adds demonstrations' flows; a file with none is written as version 1, byte for byte
// what the studio wrote before (arena digests, and the results that record them, stay valid).
inline constexpr int kArenaFormatVersion = 2;
inline constexpr int kArenaFormatFirstVersion = 1;
// The version write_arena_json gives this arena: the oldest that holds everything in it.
int arena_format_version(const Arena& arena);

std::string write_arena_json(const Arena& arena);

struct ArenaReadResult {
  std::optional<Arena> arena;  // empty when any problem is an error
  Problems problems;           // every problem found, each with its JSON pointer
};

// Reads a JSON arena file. Structural problems (wrong types, unknown fields, bad colours) are
// reported here, with every one found; value rules (sizes, placement) are validate()'s.
ArenaReadResult read_arena_json(std::string_view text);

}  // namespace sms
