#pragma once
// Reading the studio's own JSON files field by field, with errors that name the field (a JSON
// pointer) and what it should have held. Only for the formats' sources: it brings nlohmann-json.
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <type_traits>
#include <string>
#include <string_view>
#include <vector>

#include "core/formats/json_parse.hpp"

namespace sms::json_fields {

using nlohmann::json;

// Whether a JSON number is an integer that T can hold: nlohmann's get<int>() of 3000000000
// wraps to a negative count without a word, and of 1e300 is undefined behaviour.
template <typename T>
bool fits_integer(const json& value) {
  static_assert(std::is_integral_v<T>);
  using Limits = std::numeric_limits<T>;
  if (value.is_number_unsigned()) return value.get<std::uint64_t>() <= static_cast<std::uint64_t>(Limits::max());
  if (value.is_number_integer()) {
    const auto v = value.get<std::int64_t>();
    if (v < 0) return std::is_signed_v<T> && v >= static_cast<std::int64_t>(Limits::min());
    return static_cast<std::uint64_t>(v) <= static_cast<std::uint64_t>(Limits::max());
  }
  return false;
}

// For an error about an integer T cannot hold: " (at most MAX)", or " (at least MIN)" when
// `value` is below T's range.
template <typename T>
std::string integer_bound(const json& value) {
  if (value.is_number_integer() && !value.is_number_unsigned() && value.get<std::int64_t>() < 0)
    return " (at least " + std::to_string(std::numeric_limits<T>::min()) + ")";
  return " (at most " + std::to_string(std::numeric_limits<T>::max()) + ")";
}

// Reads doc[key] as T when it has json type `is` (and, for an integer T, a value T holds); else
// sets error naming the key.
template <typename T>
bool field(const json& doc, const std::string& where, const char* key, bool (json::*is)() const noexcept, const char* what, T& out,
           std::string& error) {
  const auto it = doc.find(key);
  if (it == doc.end() || !((*it).*is)()) {
    error = where + "/" + key + ": expected " + what;
    return false;
  }
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    if (!fits_integer<T>(*it)) {
      error = where + "/" + key + ": expected " + what + integer_bound<T>(*it);
      return false;
    }
  }
  out = it->get<T>();
  return true;
}

// doc[key] when doc is an object and that is a string, else `fallback`: where a field absent or
// of another type only means "not this" (nlohmann's value() throws for another type).
template <typename Json>
std::string string_or(const Json& doc, const char* key, const std::string& fallback = "") {
  if (!doc.is_object()) return fallback;
  const auto it = doc.find(key);
  return it != doc.end() && it->is_string() ? it->template get<std::string>() : fallback;
}

// doc[key] when doc is an object that has it, else null. On a const json, nlohmann's
// operator[] with a key that is not there is undefined behaviour (it reads past the object).
inline const json& member(const json& doc, const char* key) {
  static const json null_value;
  if (!doc.is_object()) return null_value;
  const auto it = doc.find(key);
  return it != doc.end() ? *it : null_value;
}

// doc[key] when doc is an object and that is an integer, else `fallback`.
template <typename Json>
long long integer_or(const Json& doc, const char* key, long long fallback) {
  if (!doc.is_object()) return fallback;
  const auto it = doc.find(key);
  return it != doc.end() && it->is_number_integer() ? it->template get<long long>() : fallback;
}

// doc[key], a number in [low, high]; else false with `error` naming the key and the range.
inline bool bounded_number(const json& doc, const char* key, double low, double high, double& out, std::string& error) {
  const auto it = doc.find(key);
  if (it == doc.end() || !it->is_number() || !(it->get<double>() >= low && it->get<double>() <= high)) {
    error = "/" + std::string(key) + ": expected a number from " + json(low).dump() + " to " + json(high).dump();
    return false;
  }
  out = it->get<double>();
  return true;
}

// A setting stored by name that older files lack: `fallback` when absent, else a string that
// `named` knows; false with `error` set otherwise.
template <typename T, typename Lookup>
bool named_setting(const json& doc, const char* key, const std::string& fallback, Lookup named, const std::string& what, T& out,
                   std::string& error) {
  std::string name = fallback;
  if (doc.contains(key) && !field(doc, "", key, &json::is_string, "a string", name, error)) return false;
  const auto value = named(name);
  if (!value) {
    error = "/" + std::string(key) + ": '" + name + "' is not " + what;
    return false;
  }
  out = *value;
  return true;
}

// The text as a JSON object, or nullopt with `error` saying it is none.
inline std::optional<json> parse_object(std::string_view text, std::string& error) {
  auto parsed = json_parse::parse(text);
  if (!parsed.value) {
    error = parsed.described();
    return std::nullopt;
  }
  if (!parsed.value->is_object()) {
    error = "not a JSON object";
    return std::nullopt;
  }
  return std::move(parsed.value);
}

// doc[key], an array, each item read by `read(item, its pointer, T&, error)`; `where` is doc's pointer.
template <typename T, typename Read>
bool array_field(const json& doc, const char* key, Read read, std::vector<T>& out, std::string& error, const std::string& where = "") {
  const std::string pointer = where + "/" + key;
  const auto items = doc.find(key);
  if (items == doc.end() || !items->is_array()) {
    error = pointer + ": expected an array";
    return false;
  }
  for (std::size_t k = 0; k < items->size(); ++k) {
    T item;
    if (!read((*items)[k], pointer + "/" + std::to_string(k), item, error)) return false;
    out.push_back(std::move(item));
  }
  return true;
}

}  // namespace sms::json_fields
