#pragma once
// Settings the command line, the REST API and the files name with words: the table of an
// enum's names, read both ways.
#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>

namespace sms::design {

template <typename E, std::size_t N>
std::string_view name_in(const std::pair<E, std::string_view> (&table)[N], E value) {
  for (const auto& [v, name] : table)
    if (v == value) return name;
  return table[0].second;
}

template <typename E, std::size_t N>
std::optional<E> value_named(const std::pair<E, std::string_view> (&table)[N], std::string_view name) {
  for (const auto& [v, n] : table)
    if (n == name) return v;
  return std::nullopt;
}

}  // namespace sms::design
