#include "studio/render/charts/curve_chart.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "studio/render/charts/plot_frame.hpp"
#include "studio/render/palette.hpp"

namespace sms::render {

namespace {

double x_of(const Curve& c, std::size_t i) { return c.x.size() == c.values.size() ? c.x[i] : static_cast<double>(i); }

// The colour of each curve, and the legend: one entry per curve, or per group when they have groups.
std::vector<ImU32> colours(const CurveChart& chart, std::vector<std::pair<std::string, ImU32>>& legend) {
  std::vector<std::string> groups;
  std::vector<ImU32> out;
  for (std::size_t k = 0; k < chart.curves.size(); ++k) {
    const Curve& c = chart.curves[k];
    if (c.group.empty()) {
      out.push_back(palette::series(k));
      legend.emplace_back(c.label, out.back());
      continue;
    }
    auto it = std::find(groups.begin(), groups.end(), c.group);
    if (it == groups.end()) {
      it = groups.insert(groups.end(), c.group);
      legend.emplace_back(c.group, palette::series(groups.size() - 1));
    }
    out.push_back(palette::series(static_cast<std::size_t>(it - groups.begin())));
  }
  return out;
}

}  // namespace

void draw_curve_chart(Canvas& canvas, const CurveChart& chart) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, right = 1;
  bool by_x = false;
  for (const Curve& c : chart.curves) {
    by_x = by_x || c.x.size() == c.values.size();
    for (std::size_t i = 0; i < c.values.size(); ++i) {
      if (std::isfinite(c.values[i])) lo = std::min(lo, c.values[i]), hi = std::max(hi, c.values[i]);
      right = std::max(right, x_of(c, i));
    }
  }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (chart.y_from_zero) lo = std::min(lo, 0.0);
  Axis x{0, right, chart.x_label, true};
  if (by_x) x = rounded_axis(0, right, chart.x_label);
  const Axis y = rounded_axis(lo, hi + 0.04 * (hi - lo), chart.y_label);
  const PlotFrame frame = draw_plot_frame(canvas, chart.title, x, y);

  std::vector<std::pair<std::string, ImU32>> legend;
  const std::vector<ImU32> colour_of = colours(chart, legend);
  canvas.draw.PushClipRect(frame.min, frame.max, true);
  for (std::size_t k = 0; k < chart.curves.size(); ++k) {
    const Curve& c = chart.curves[k];
    std::vector<ImVec2> points;
    for (std::size_t i = 0; i < c.values.size(); ++i)
      if (std::isfinite(c.values[i])) points.push_back(frame.to_screen(x_of(c, i), c.values[i]));
    if (points.size() >= 2) canvas.draw.AddPolyline(points.data(), static_cast<int>(points.size()), colour_of[k], ImDrawFlags_None, 2.0f);
    if (points.size() <= 60)
      for (const ImVec2& p : points) canvas.draw.AddCircleFilled(p, 3.5f, colour_of[k], 12);
  }
  canvas.draw.PopClipRect();
  if (legend.size() <= 12) draw_legend(canvas, frame, legend);
}

}  // namespace sms::render
