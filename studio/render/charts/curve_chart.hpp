#pragma once
// Curves over design iterations (or simulations): the t-plot of Demonstration-Cho (thesis
// figures 8.2, 8.5, 8.8, 8.11: one curve per design run) or the best estimated score of an
// objective design.
#include <string>
#include <vector>

#include "studio/render/canvas.hpp"

namespace sms::render {

struct Curve {
  std::string label;
  std::vector<double> values;  // value at iteration 0, 1, ...
  std::vector<double> x;       // or at these x values (as many)
  std::string group;           // curves of one group share a colour and one legend entry, named by the group
};

struct CurveChart {
  std::string title;
  std::string y_label = "t";
  std::string x_label = "iteration";
  std::vector<Curve> curves;
  bool y_from_zero = true;
};

void draw_curve_chart(Canvas& canvas, const CurveChart& chart);

}  // namespace sms::render
