#include "studio/render/charts/curve_chart.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "studio/render/charts/plot_frame.hpp"
#include "studio/render/palette.hpp"

namespace sms::render {

void draw_curve_chart(Canvas& canvas, const CurveChart& chart) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::size_t longest = 1;
  for (const Curve& c : chart.curves) {
    longest = std::max(longest, c.values.size());
    for (double v : c.values)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (chart.y_from_zero) lo = std::min(lo, 0.0);
  const Axis x{0, static_cast<double>(std::max<std::size_t>(longest - 1, 1)), chart.x_label, true};
  const Axis y = rounded_axis(lo, hi + 0.04 * (hi - lo), chart.y_label);
  const PlotFrame frame = draw_plot_frame(canvas, chart.title, x, y);

  std::vector<std::pair<std::string, ImU32>> legend;
  canvas.draw.PushClipRect(frame.min, frame.max, true);
  for (std::size_t k = 0; k < chart.curves.size(); ++k) {
    const Curve& c = chart.curves[k];
    const ImU32 colour = palette::series(k);
    std::vector<ImVec2> points;
    for (std::size_t i = 0; i < c.values.size(); ++i)
      if (std::isfinite(c.values[i])) points.push_back(frame.to_screen(static_cast<double>(i), c.values[i]));
    if (points.size() >= 2) canvas.draw.AddPolyline(points.data(), static_cast<int>(points.size()), colour, ImDrawFlags_None, 2.0f);
    if (points.size() <= 60)
      for (const ImVec2& p : points) canvas.draw.AddCircleFilled(p, 3.5f, colour, 12);
    legend.emplace_back(c.label, colour);
  }
  canvas.draw.PopClipRect();
  if (legend.size() <= 12) draw_legend(canvas, frame, legend);
}

}  // namespace sms::render
