#pragma once

namespace sms::epuck {

// Body of the e-puck as the reference model defines it (metres).
inline constexpr double kRadius = 0.035;
inline constexpr double kHeight = 0.076;

}  // namespace sms::epuck
