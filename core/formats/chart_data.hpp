#pragma once
// What the charts read from the studio's own result files (docs/formats.md): the t-curves of
// a Demonstration-Cho design or of an experiment, an experiment's scores per method, and the
// poses of a run's trace.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/arena/elements.hpp"

namespace sms {

struct NamedSeries {
  std::string label;
  std::vector<double> values;
  std::vector<double> x;  // where each value is on the x axis; empty: 0, 1, 2, ...
  std::string group;      // series of one group share a colour and a legend entry (an experiment's method)
};

// What a t-plot puts on its x axis: the iteration, or the simulations run by its end (so that
// designs of two protocols compare on what they cost).
enum class TPlotAxis { Iterations, Simulations };

struct SeriesRead {
  std::vector<NamedSeries> series;
  std::string title;  // the arena or objective the file is about
  std::string error;  // set when the file cannot give what was asked; series is then empty
};

// A design result of method demo-cho (one curve, its group the protocol's method: demo-cho or
// demo-cho-thesis) or an experiment (one curve per Demonstration-Cho design, grouped by method).
SeriesRead read_t_curves(std::string_view json, TPlotAxis axis = TPlotAxis::Iterations);
// An experiment's designs' scores, one series per method, in the order the methods appear.
SeriesRead read_method_scores(std::string_view json);

struct TraceFile {
  int ticks_per_second = 10;
  std::vector<RobotPose> start;
  std::vector<std::vector<RobotPose>> ticks;
};
// A `studio simulate --trace` file; nullopt with `error` set for anything else.
std::optional<TraceFile> read_trace_json(std::string_view json, std::string& error);

}  // namespace sms
