// Demonstrations at moments (moments.hpp).
#include "core/arena/moments.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/formats/number_text.hpp"

namespace sms {

std::vector<Moment> demonstrated_moments(const Arena& arena) {
  std::vector<Moment> moments;
  for (const Demonstration& d : arena.demonstrations)
    if (d.moment && !d.robots.empty()) moments.push_back(*d.moment);
  std::sort(moments.begin(), moments.end());
  moments.erase(std::unique(moments.begin(), moments.end()), moments.end());
  return moments;
}

std::vector<int> moment_ticks(const Moment& moment, int ticks_per_second, int ticks) {
  const auto tick_at = [&](double s) { return std::clamp(static_cast<int>(std::lround(s * ticks_per_second)), 0, ticks); };
  const int first = tick_at(moment.from_s), last = tick_at(moment.to_s);
  std::vector<int> out{first};
  for (int j = 1; j < kWindowSamples && last > first; ++j) {
    const int t = first + static_cast<int>(std::lround(static_cast<double>(last - first) * j / (kWindowSamples - 1)));
    if (t > out.back()) out.push_back(t);
  }
  return out;
}

std::vector<int> demonstrated_moment_ticks(const Arena& arena, int ticks_per_second, int ticks) {
  std::vector<int> all;
  for (const Moment& m : demonstrated_moments(arena)) {
    const std::vector<int> t = moment_ticks(m, ticks_per_second, ticks);
    all.insert(all.end(), t.begin(), t.end());
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

void drop_moments(Arena& arena) {
  for (Demonstration& d : arena.demonstrations) d.moment.reset();
}

std::string moment_field_text(const Moment& m) {
  return m.is_instant() ? format_number(m.from_s) : format_number(m.from_s) + " - " + format_number(m.to_s);
}

namespace {

std::string_view trimmed(std::string_view t) {
  while (!t.empty() && std::isspace(static_cast<unsigned char>(t.front()))) t.remove_prefix(1);
  while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back()))) t.remove_suffix(1);
  return t;
}

}  // namespace

MomentText parse_moment_text(std::string_view text) {
  std::string_view t = trimmed(text);
  if (t.empty()) return {};
  if (t.back() == 's') t = trimmed(t.substr(0, t.size() - 1));
  // The dash of a window is the first '-' after a digit (a leading one is a sign).
  std::size_t dash = std::string_view::npos;
  for (std::size_t k = 1; k < t.size(); ++k)
    if (t[k] == '-' && (std::isdigit(static_cast<unsigned char>(t[k - 1])) || t[k - 1] == ' ')) {
      dash = k;
      break;
    }
  const auto from = parse_number(trimmed(t.substr(0, dash)));
  const auto to = dash == std::string_view::npos ? from : parse_number(trimmed(t.substr(dash + 1)));
  if (!from || !to) return {std::nullopt, "'" + std::string(trimmed(text)) + "' is not a moment: write seconds (60) or a window (0 - 60)"};
  return {Moment{*from, *to}, {}};
}

std::string describe_moment(const Moment& m) {
  return m.is_instant() ? "at " + format_number(m.from_s) + " s" : format_number(m.from_s) + " - " + format_number(m.to_s) + " s";
}

}  // namespace sms
