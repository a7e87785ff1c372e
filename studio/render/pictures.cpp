#include "studio/render/pictures.hpp"

#include <algorithm>
#include <cmath>

#include "core/design/experiment.hpp"

#include "studio/render/charts/box_chart.hpp"
#include "studio/render/charts/band_chart.hpp"
#include "studio/render/charts/curve_chart.hpp"
#include "studio/render/charts/pfsm_diagram.hpp"
#include "studio/render/scene/arena_drawing.hpp"

namespace sms::render {

DrawFunction arena_snapshot(const Arena& arena, const SnapshotOptions& options) {
  ArenaPicture picture;
  picture.robot_ids = options.robot_ids;
  picture.caption = arena.mission.name;
  if (options.demo > 0) {
    if (static_cast<std::size_t>(options.demo) > arena.demonstrations.size())
      throw RenderError("the arena has " + std::to_string(arena.demonstrations.size()) + " demonstration(s); there is no demonstration " +
                        std::to_string(options.demo));
    const Demonstration& d = arena.demonstrations[static_cast<std::size_t>(options.demo - 1)];
    picture.robots = d.robots;
    for (const Flow& f : d.flows) picture.flows.push_back({f, flow_rate_text(f)});
    picture.caption += " -- demonstration " + std::to_string(options.demo) + (d.name.empty() ? "" : ": " + d.name);
  } else if (options.trace) {
    const TraceFile& t = *options.trace;
    picture.robots = t.ticks.empty() ? t.start : t.ticks.back();
    picture.trajectories.resize(t.start.size());
    for (std::size_t r = 0; r < t.start.size(); ++r) {
      picture.trajectories[r].push_back(t.start[r].position);
      for (const auto& tick : t.ticks)
        if (r < tick.size()) picture.trajectories[r].push_back(tick[r].position);
    }
    const double seconds = static_cast<double>(t.ticks.size()) / std::max(1, t.ticks_per_second);
    picture.caption += " -- a run of " + std::to_string(static_cast<int>(seconds + 0.5)) + " s";
  } else {
    picture.robots = arena.placed_robots;
  }
  return [arena, picture](Canvas& canvas) { draw_arena_picture(canvas, arena, picture); };
}

DrawFunction curve_picture(const std::vector<NamedSeries>& curves, const std::string& title, const std::string& y_label,
                           const std::string& x_label) {
  CurveChart chart;
  chart.title = title;
  chart.y_label = y_label;
  chart.x_label = x_label;
  for (const NamedSeries& s : curves)
    if (!s.values.empty()) chart.curves.push_back({s.label, s.values, s.x, s.group.empty() ? "" : design::method_title(s.group)});
  if (chart.curves.empty()) throw RenderError("there is no curve to draw: no iteration has been recorded yet");
  return [chart](Canvas& canvas) { draw_curve_chart(canvas, chart); };
}

DrawFunction box_picture(const std::vector<NamedSeries>& groups, const std::string& title, const std::string& y_label) {
  BoxChart chart;
  chart.title = title;
  chart.y_label = y_label;
  bool any = false;
  // Series of one group (a method in the design model and in pseudo-reality) share a colour.
  std::vector<std::string> colour_groups;
  for (const NamedSeries& g : groups) {
    std::optional<std::size_t> colour;
    if (!g.group.empty()) {
      auto at = std::find(colour_groups.begin(), colour_groups.end(), g.group);
      if (at == colour_groups.end()) at = colour_groups.insert(colour_groups.end(), g.group);
      colour = static_cast<std::size_t>(at - colour_groups.begin());
    }
    chart.groups.push_back({design::method_title(g.label), g.values, colour});
    any = any || !g.values.empty();
  }
  if (!any) throw RenderError("there are no scores to draw");
  return [chart](Canvas& canvas) { draw_box_chart(canvas, chart); };
}

DrawFunction pfsm_picture(const control::PfsmDescription& pfsm, const std::string& title, std::optional<control::PfsmUsage> usage,
                          std::vector<int> state_numbers) {
  if (pfsm.states.empty()) throw RenderError("the PFSM has no state");
  return [pfsm, title, usage, state_numbers](Canvas& canvas) { draw_pfsm_diagram(canvas, pfsm, title, usage ? &*usage : nullptr, state_numbers); };
}

namespace {

Band band_of(const std::vector<stats::TwoSampleComparison>& seconds, bool reference) {
  Band band;
  for (const stats::TwoSampleComparison& c : seconds) {
    const stats::Summary& s = reference ? c.a : c.b;
    band.mean.push_back(s.mean);
    band.half_width.push_back(s.n > 1 ? 1.96 * s.sd / std::sqrt(static_cast<double>(s.n)) : 0);
  }
  return band;
}

}  // namespace

SizedPicture track_curves_picture(const sim::TrackCalibration& calibration, const std::string& title) {
  if (calibration.curves.empty()) throw RenderError("there is no curve to draw: no mission and controller of the table was run");
  BandChart chart;
  chart.title = title;
  chart.x_label = "time (s)";
  chart.y_label = "robots";
  chart.first_label = "reference (95% band)";
  chart.second_label = "studio (95% band)";
  chart.marked_label = "more than 3 standard errors apart";
  // A row per mission and region, a column per controller, in the table's order.
  std::vector<std::string> rows, columns;
  for (const sim::RegionCurve& c : calibration.curves) {
    if (std::find(rows.begin(), rows.end(), c.mission + "|" + c.region) == rows.end()) rows.push_back(c.mission + "|" + c.region);
    if (std::find(columns.begin(), columns.end(), c.fsm) == columns.end()) columns.push_back(c.fsm);
  }
  chart.columns = static_cast<int>(columns.size());
  chart.panels.resize(rows.size() * columns.size());
  for (const sim::RegionCurve& c : calibration.curves) {
    const auto row = static_cast<std::size_t>(std::find(rows.begin(), rows.end(), c.mission + "|" + c.region) - rows.begin());
    const auto column = static_cast<std::size_t>(std::find(columns.begin(), columns.end(), c.fsm) - columns.begin());
    BandPanel& panel = chart.panels[row * columns.size() + column];
    panel.title = c.mission + " " + c.fsm + ": " + c.region;
    panel.first = band_of(c.seconds, true);
    panel.second = band_of(c.seconds, false);
    for (std::size_t t : c.checked())
      if (!c.within_at(t)) panel.marked.push_back(t);
  }
  SizedPicture picture;
  picture.width = static_cast<int>(kBandPanelWidth * static_cast<float>(columns.size()));
  picture.height = static_cast<int>(kBandChartHeader + kBandPanelHeight * static_cast<float>(rows.size()));
  if (picture.height > kMaxImageSide) throw RenderError("too many curves for one picture: pick a mission with --mission");
  picture.draw = [chart](Canvas& canvas) { draw_band_chart(canvas, chart); };
  return picture;
}

}  // namespace sms::render
