#pragma once
// Axes for the charts: a title, a plot area with a light grid, round tick values with labels,
// axis titles, and a legend, readable at 800 x 600.
#include <string>
#include <utility>
#include <vector>

#include "studio/render/canvas.hpp"

namespace sms::render {

struct Axis {
  double min = 0, max = 1;
  std::string label;
  bool integer = false;  // ticks at whole numbers only (iterations)
};

// Round values (1, 2, 5 times a power of ten) covering [min, max], about `target` of them.
std::vector<double> nice_ticks(double min, double max, int target);
// The axis widened to round values at both ends.
Axis rounded_axis(double min, double max, std::string label);

struct PlotFrame {
  ImVec2 min, max;  // the plot area in pixels
  Axis x, y;
  ImVec2 to_screen(double vx, double vy) const;
};

// Background, title, grid, ticks and axis labels; x_labels (when given) name the ticks 1, 2, ...
PlotFrame draw_plot_frame(Canvas& canvas, const std::string& title, const Axis& x, const Axis& y,
                          const std::vector<std::string>& x_labels = {});
void draw_legend(Canvas& canvas, const PlotFrame& frame, const std::vector<std::pair<std::string, ImU32>>& entries);
std::string tick_text(double value);
// The lines a label under the plot takes in a slot `width` wide: one when it fits, two broken at
// the space nearest its middle when both fit, else as many as it needs, broken after spaces and
// hyphens (a piece wider than the slot cut as fit_text cuts).
std::vector<std::string> label_lines(ImFont* font, const std::string& label, float width);
// The labels under a plot, each in a slot `width` wide: in the body font, or in the small one
// when the body font would cut a word.
struct AxisLabels {
  ImFont* font = nullptr;
  std::vector<std::vector<std::string>> lines;  // per label
};
AxisLabels axis_labels(const Fonts& fonts, const std::vector<std::string>& labels, float width);

}  // namespace sms::render
