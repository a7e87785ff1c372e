#pragma once
// Notched box plots of design scores per method (thesis figure 8.1): hinges, whiskers at
// 1.5 IQR, outliers, and the notch, about a 95% confidence interval of the median.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "studio/render/canvas.hpp"

namespace sms::render {

struct BoxGroup {
  std::string label;
  std::vector<double> values;
  std::optional<std::size_t> colour{};  // the palette's series colour; none: the group's place
};

struct BoxChart {
  std::string title;
  std::string y_label = "score";
  std::vector<BoxGroup> groups;
};

void draw_box_chart(Canvas& canvas, const BoxChart& chart);

}  // namespace sms::render
