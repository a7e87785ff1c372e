#pragma once
// Parsing JSON text with an error that says where it failed. nlohmann's syntax errors give the
// line and column; a number no double can hold (1e400) is valid JSON that nlohmann refuses with
// out_of_range.406, which says neither, so the value's JSON pointer is found by parsing again
// while following the keys. Only for sources that use nlohmann-json already.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sms::json_parse {

// nlohmann's message without its "[json.exception.parse_error.101] " prefix.
inline std::string plain_message(const char* what) {
  std::string message = what;
  if (message.rfind("[json.exception.", 0) == 0)
    if (const auto end = message.find("] "); end != std::string::npos) message.erase(0, end + 2);
  return message;
}

// The JSON pointer of the value being read when parsing failed ("" for the whole document).
template <typename BasicJson>
std::string pointer_of_failure(std::string_view text) {
  struct Level {
    bool array = false;
    std::string key;
    std::size_t index = 0;
  };
  std::vector<Level> levels;
  using Event = typename BasicJson::parse_event_t;
  const auto follow = [&levels](int, Event event, BasicJson& parsed) {
    const auto completed = [&levels] {
      if (!levels.empty() && levels.back().array) ++levels.back().index;
    };
    switch (event) {
      case Event::object_start: levels.push_back({false, "", 0}); break;
      case Event::array_start: levels.push_back({true, "", 0}); break;
      case Event::key: if (!levels.empty()) levels.back().key = parsed.template get<std::string>(); break;
      case Event::object_end:
      case Event::array_end: if (!levels.empty()) levels.pop_back(); completed(); break;
      case Event::value: completed(); break;
    }
    return true;
  };
  try {
    const BasicJson never_complete = BasicJson::parse(text, follow);  // it fails as the first parse did
    (void)never_complete;
  } catch (const typename BasicJson::exception&) {
  }
  std::string pointer;
  for (const Level& level : levels) {
    if (level.array) {
      pointer += "/" + std::to_string(level.index);
      continue;
    }
    std::string escaped;  // RFC 6901: "~" is "~0", "/" is "~1"
    for (char c : level.key) escaped += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
    pointer += "/" + escaped;
  }
  return pointer;
}

template <typename BasicJson>
struct Parsed {
  std::optional<BasicJson> value;
  std::string error;          // what went wrong (a syntax error's message says where)
  bool out_of_range = false;  // well-formed JSON holding a number no double can hold
  std::string pointer;        // that number's JSON pointer
  std::size_t byte = 0;       // for a syntax error: the byte nlohmann stopped at

  // The error for a reader that has no field to put it at: where, and what went wrong.
  std::string described() const {
    if (!out_of_range) return "not valid JSON: " + error;
    return (pointer.empty() ? std::string("the document") : pointer) + ": " + error;
  }
};

// `text` as JSON, or why not: never throws for bad text.
template <typename BasicJson = nlohmann::json>
Parsed<BasicJson> parse(std::string_view text) {
  Parsed<BasicJson> out;
  try {
    out.value = BasicJson::parse(text);
  } catch (const typename BasicJson::parse_error& e) {
    out.error = plain_message(e.what());
    out.byte = e.byte;
  } catch (const typename BasicJson::exception& e) {
    out.out_of_range = true;
    out.pointer = pointer_of_failure<BasicJson>(text);
    out.error = plain_message(e.what()) + ": a number must fit a double (up to about 1.8e308)";
  }
  return out;
}

}  // namespace sms::json_parse
