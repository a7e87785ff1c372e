#pragma once
// An error a request earns, carried to the HTTP layer, which renders it as
// {"error": {"code", "message", "path", ...details}} with `status`. Never for server faults.
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "core/formats/json_parse.hpp"

namespace sms::server {

using Json = nlohmann::ordered_json;

class ApiError : public std::runtime_error {
 public:
  ApiError(int status, std::string code, const std::string& message, std::string path = {}, Json details = Json::object())
      : std::runtime_error(message), status_(status), code_(std::move(code)), path_(std::move(path)), details_(std::move(details)) {}

  int status() const { return status_; }
  const std::string& code() const { return code_; }
  const std::string& path() const { return path_; }
  const Json& details() const { return details_; }

  Json body() const {
    Json error{{"code", code_}, {"message", what()}, {"path", path_}};
    for (const auto& [key, value] : details_.items()) error[key] = value;
    return {{"error", error}};
  }

 private:
  int status_;
  std::string code_, path_;
  Json details_;
};

// JSON as the server sends it. Text a request brought (a path, a query, a header) is not
// checked for UTF-8 as a body is, and lands in error messages: bytes that are not UTF-8 are
// sent as U+FFFD instead of making dump() throw.
inline std::string json_text(const Json& json) { return json.dump(-1, ' ', false, Json::error_handler_t::replace); }

// Parses a request body as JSON; a syntax error is a 400 that says where.
inline Json parse_body(const std::string& body, const std::string& what = "the request body") {
  auto parsed = json_parse::parse<Json>(body);
  if (parsed.value) return std::move(*parsed.value);
  // JSON whose number no double holds is well formed, but not a value the studio can take.
  if (parsed.out_of_range)
    throw ApiError(422, "number_out_of_range", what + ": " + parsed.described(), parsed.pointer);
  throw ApiError(400, "malformed_json", what + " is not valid JSON (at byte " + std::to_string(parsed.byte) + ")");
}

}  // namespace sms::server
