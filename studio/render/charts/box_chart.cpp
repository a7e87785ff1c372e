#include "studio/render/charts/box_chart.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/stats/box_stats.hpp"
#include "studio/render/charts/plot_frame.hpp"
#include "studio/render/palette.hpp"

namespace sms::render {

namespace {

void draw_box(ImDrawList& draw, const PlotFrame& frame, double centre, const stats::BoxStats& b, ImU32 colour) {
  const float half = 0.22f * (frame.to_screen(1, 0).x - frame.to_screen(0, 0).x);
  const float cx = frame.to_screen(centre, 0).x;
  const auto y = [&](double v) { return frame.to_screen(centre, v).y; };
  const float left = cx - half, right = cx + half, indent = half * 0.5f;
  // The notch is drawn within the hinges (R warns when it reaches past them; the picture
  // then keeps the box shape rather than folding).
  const float notch_lo = y(std::max(b.notch_low, b.lower_hinge)), notch_hi = y(std::min(b.notch_high, b.upper_hinge));
  const float q1 = y(b.lower_hinge), q3 = y(b.upper_hinge), med = y(b.median);
  const ImU32 fill = (colour & 0x00ffffffu) | (90u << 24);
  const ImVec2 lower[] = {{left, q1}, {right, q1}, {right, notch_lo}, {right - indent, med}, {left + indent, med}, {left, notch_lo}};
  const ImVec2 upper[] = {{left + indent, med}, {right - indent, med}, {right, notch_hi}, {right, q3}, {left, q3}, {left, notch_hi}};
  draw.AddConvexPolyFilled(lower, 6, fill);
  draw.AddConvexPolyFilled(upper, 6, fill);
  const ImVec2 outline[] = {{left, q1},          {right, q1}, {right, notch_lo}, {right - indent, med}, {right, notch_hi}, {right, q3},
                            {left, q3},          {left, notch_hi}, {left + indent, med}, {left, notch_lo}};
  draw.AddPolyline(outline, 10, colour, ImDrawFlags_Closed, 2.0f);
  draw.AddLine(ImVec2(left + indent, med), ImVec2(right - indent, med), palette::kText, 3.0f);
  // Whiskers with their caps.
  draw.AddLine(ImVec2(cx, q1), ImVec2(cx, y(b.lower_whisker)), colour, 1.5f);
  draw.AddLine(ImVec2(cx, q3), ImVec2(cx, y(b.upper_whisker)), colour, 1.5f);
  draw.AddLine(ImVec2(cx - half / 2, y(b.lower_whisker)), ImVec2(cx + half / 2, y(b.lower_whisker)), colour, 1.5f);
  draw.AddLine(ImVec2(cx - half / 2, y(b.upper_whisker)), ImVec2(cx + half / 2, y(b.upper_whisker)), colour, 1.5f);
  for (double o : b.outliers) draw.AddCircle(ImVec2(cx, y(o)), 4.0f, colour, 12, 1.5f);
}

}  // namespace

void draw_box_chart(Canvas& canvas, const BoxChart& chart) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::vector<stats::BoxStats> boxes;
  for (const BoxGroup& g : chart.groups) {
    boxes.push_back(stats::box_stats(g.values));
    for (double v : g.values) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  const double pad = 0.05 * (hi - lo);
  const Axis x{0.5, static_cast<double>(chart.groups.size()) + 0.5, ""};
  std::vector<std::string> labels;
  for (std::size_t k = 0; k < chart.groups.size(); ++k)
    labels.push_back(chart.groups[k].label + " (n=" + std::to_string(chart.groups[k].values.size()) + ")");
  const PlotFrame frame = draw_plot_frame(canvas, chart.title, x, rounded_axis(lo - pad, hi + pad, chart.y_label), labels);
  canvas.draw.PushClipRect(frame.min, frame.max, true);
  for (std::size_t k = 0; k < boxes.size(); ++k)
    if (boxes[k].n > 0) draw_box(canvas.draw, frame, static_cast<double>(k + 1), boxes[k], palette::series(chart.groups[k].colour.value_or(k)));
  canvas.draw.PopClipRect();
}

}  // namespace sms::render
