#include "studio/render/charts/plot_frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "studio/render/palette.hpp"
#include "studio/render/text_fit.hpp"

namespace sms::render {

namespace {

double nice_step(double span, int target) {
  const double raw = span / std::max(1, target);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * decade >= raw) return m * decade;
  return 10 * decade;
}

ImVec2 text_size(ImFont* font, const std::string& text) { return font->CalcTextSizeA(font->FontSize, 1e9f, 0, text.c_str()); }

}  // namespace

std::vector<double> nice_ticks(double min, double max, int target) {
  if (!(max > min) || !std::isfinite(min) || !std::isfinite(max)) return {min};
  const double step = nice_step(max - min, target);
  std::vector<double> ticks;
  for (double v = std::ceil(min / step - 1e-9) * step; v <= max + step * 1e-9; v += step) ticks.push_back(std::abs(v) < step * 1e-9 ? 0 : v);
  return ticks;
}

Axis rounded_axis(double min, double max, std::string label) {
  if (!std::isfinite(min) || !std::isfinite(max)) min = 0, max = 1;
  if (max <= min) {
    const double pad = std::max(1.0, std::abs(min) * 0.1);
    min -= pad;
    max += pad;
  }
  const double step = nice_step(max - min, 6);
  return {std::floor(min / step) * step, std::ceil(max / step) * step, std::move(label)};
}

std::string tick_text(double value) {
  char text[32];
  if (std::abs(value) >= 10000) std::snprintf(text, sizeof text, "%.0f", value);
  else std::snprintf(text, sizeof text, "%g", std::abs(value) < 1e-12 ? 0.0 : value);
  return text;
}

ImVec2 PlotFrame::to_screen(double vx, double vy) const {
  const double fx = (vx - x.min) / (x.max - x.min), fy = (vy - y.min) / (y.max - y.min);
  return {min.x + static_cast<float>(fx) * (max.x - min.x), max.y - static_cast<float>(fy) * (max.y - min.y)};
}

namespace {

// Lines of a label of at most `width`, broken greedily after spaces and hyphens; a piece wider
// than a line is cut as fit_text cuts it.
std::vector<std::string> wrapped_label(ImFont* font, const std::string& label, float width) {
  std::vector<std::string> pieces;  // each ends where a line may break
  for (std::size_t start = 0; start < label.size();) {
    std::size_t end = label.find_first_of(" -", start);
    end = end == std::string::npos ? label.size() : end + 1;
    pieces.push_back(label.substr(start, end - start));
    start = end;
  }
  std::vector<std::string> lines;
  std::string line;
  const auto trimmed = [](std::string text) {
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text;
  };
  for (const std::string& piece : pieces) {
    if (!line.empty() && text_size(font, trimmed(line + piece)).x > width) {
      lines.push_back(fit_text(font, trimmed(line), width));
      line.clear();
    }
    line += piece;
  }
  if (!line.empty()) lines.push_back(fit_text(font, trimmed(line), width));
  return lines;
}

}  // namespace

std::vector<std::string> label_lines(ImFont* font, const std::string& label, float width) {
  if (text_size(font, label).x <= width) return {label};
  std::size_t best = std::string::npos;
  for (std::size_t at = label.find(' '); at != std::string::npos; at = label.find(' ', at + 1))
    if (best == std::string::npos || std::abs(static_cast<double>(at) - label.size() / 2.0) < std::abs(static_cast<double>(best) - label.size() / 2.0))
      best = at;
  if (best != std::string::npos) {
    std::vector<std::string> halves{label.substr(0, best), label.substr(best + 1)};
    if (text_size(font, halves[0]).x <= width && text_size(font, halves[1]).x <= width) return halves;
  }
  return wrapped_label(font, label, width);
}

AxisLabels axis_labels(const Fonts& fonts, const std::vector<std::string>& labels, float width) {
  for (ImFont* font : {fonts.body, fonts.small}) {
    AxisLabels out{font, {}};
    bool cut = false;
    for (const std::string& label : labels) {
      out.lines.push_back(label_lines(font, label, width));
      // Nothing was cut when the lines joined again (at the spaces the breaks took) are the label.
      std::string joined;
      for (const std::string& line : out.lines.back()) joined += joined.empty() || joined.back() == '-' ? line : " " + line;
      cut = cut || joined != label;
    }
    if (!cut || font == fonts.small) return out;
  }
  return {};
}

PlotFrame draw_plot_frame(Canvas& canvas, const std::string& title, const Axis& x, const Axis& y, const std::vector<std::string>& x_labels) {
  ImDrawList& draw = canvas.draw;
  const Fonts& f = canvas.fonts;
  draw.AddRectFilled(ImVec2(0, 0), ImVec2(canvas.width, canvas.height), palette::kBackground);
  const std::vector<double> y_ticks = nice_ticks(y.min, y.max, 6);
  float widest = 0;
  for (double t : y_ticks) widest = std::max(widest, text_size(f.body, tick_text(t)).x);
  // The labels under the plot, each in its slot; the space below holds two lines, or as many as
  // the longest label needs.
  const float left = 24 + widest, right = canvas.width - 24.0f;
  const AxisLabels labels = axis_labels(f, x_labels, x_labels.empty() ? 0 : (right - left) / static_cast<float>(x_labels.size()) - 8);
  std::size_t rows = 2;
  for (const auto& lines : labels.lines) rows = std::max(rows, lines.size());
  const float row_height = labels.font ? labels.font->FontSize : f.body->FontSize;
  PlotFrame frame{ImVec2(left, f.title->FontSize + f.body->FontSize + 30),
                  ImVec2(right, canvas.height - std::max(2 * f.body->FontSize, static_cast<float>(rows) * row_height) - 26), x, y};
  draw.AddText(f.title, f.title->FontSize, ImVec2(frame.min.x, 8), palette::kText, fit_text(f.title, title, canvas.width - frame.min.x - 12).c_str());
  draw.AddText(f.body, f.body->FontSize, ImVec2(frame.min.x - widest - 12, frame.min.y - f.body->FontSize - 10), palette::kTextMuted, y.label.c_str());

  for (double t : y_ticks) {
    const ImVec2 p = frame.to_screen(x.min, t);
    draw.AddLine(ImVec2(frame.min.x, p.y), ImVec2(frame.max.x, p.y), palette::kGrid, 1.0f);
    const std::string label = tick_text(t);
    const ImVec2 size = text_size(f.body, label);
    draw.AddText(f.body, f.body->FontSize, ImVec2(frame.min.x - size.x - 8, p.y - size.y / 2), palette::kText, label.c_str());
  }
  if (x_labels.empty()) {
    for (double t : nice_ticks(x.min, x.max, 8)) {
      if (x.integer && std::abs(t - std::round(t)) > 1e-9) continue;
      const ImVec2 p = frame.to_screen(t, y.min);
      draw.AddLine(ImVec2(p.x, frame.min.y), ImVec2(p.x, frame.max.y), palette::kGrid, 1.0f);
      const std::string label = tick_text(t);
      const ImVec2 size = text_size(f.body, label);
      draw.AddText(f.body, f.body->FontSize, ImVec2(p.x - size.x / 2, frame.max.y + 6), palette::kText, label.c_str());
    }
  } else {
    for (std::size_t k = 0; k < x_labels.size(); ++k) {
      const ImVec2 p = frame.to_screen(static_cast<double>(k + 1), y.min);
      float top = frame.max.y + 6;
      for (const std::string& line : labels.lines[k]) {
        const ImVec2 size = text_size(labels.font, line);
        draw.AddText(labels.font, labels.font->FontSize, ImVec2(p.x - size.x / 2, top), palette::kText, line.c_str());
        top += labels.font->FontSize;
      }
    }
  }
  draw.AddRect(frame.min, frame.max, palette::kAxis, 0, 0, 1.5f);
  const ImVec2 x_size = text_size(f.body, x.label);
  draw.AddText(f.body, f.body->FontSize, ImVec2((frame.min.x + frame.max.x - x_size.x) / 2, frame.max.y + f.body->FontSize + 14), palette::kTextMuted,
               x.label.c_str());
  return frame;
}

void draw_legend(Canvas& canvas, const PlotFrame& frame, const std::vector<std::pair<std::string, ImU32>>& entries) {
  if (entries.empty()) return;
  ImFont* font = canvas.fonts.body;
  float widest = 0;
  for (const auto& [label, colour] : entries) widest = std::max(widest, text_size(font, label).x);
  const float line = font->FontSize + 6, swatch = 22;
  const ImVec2 top_right(frame.max.x - 10, frame.min.y + 10);
  const ImVec2 box_min(top_right.x - widest - swatch - 22, top_right.y);
  const ImVec2 box_max(top_right.x, top_right.y + line * static_cast<float>(entries.size()) + 8);
  canvas.draw.AddRectFilled(box_min, box_max, IM_COL32(255, 255, 255, 230));
  canvas.draw.AddRect(box_min, box_max, palette::kGrid);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const float y = box_min.y + 4 + line * static_cast<float>(k) + line / 2;
    canvas.draw.AddLine(ImVec2(box_min.x + 8, y), ImVec2(box_min.x + 8 + swatch, y), entries[k].second, 3.0f);
    canvas.draw.AddText(font, font->FontSize, ImVec2(box_min.x + 14 + swatch, y - font->FontSize / 2), palette::kText, entries[k].first.c_str());
  }
}

}  // namespace sms::render
