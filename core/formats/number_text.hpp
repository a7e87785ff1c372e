#pragma once
// Numbers as text, exactly: the shortest decimal that reads back to the same double, and
// strict parsing (the whole text must be a number, no locale).
#include <optional>
#include <string>
#include <string_view>

namespace sms {

std::string format_number(double value);
// Rounded to `decimals` places first, without a trailing ".0" or "-0".
std::string format_rounded(double value, int decimals);
// Cut (not rounded) to `decimals` places, so the value moves toward zero.
std::string format_truncated(double value, int decimals);
std::optional<double> parse_number(std::string_view text);
std::optional<long long> parse_integer(std::string_view text);

}  // namespace sms
