#include "core/formats/run_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/formats/number_text.hpp"
#include "core/geometry/vec2.hpp"

namespace sms {

namespace {

using nlohmann::ordered_json;

// Tenths of a millimetre and tenths of a degree are all a trace needs, and keep the files
// small. Dividing by the power of ten (not multiplying by its inverse) gives the double that
// prints as the short decimal; headings are wrapped to (-180, 180].
ordered_json pose_triple(const sim::Pose& p) {
  const auto rounded = [](double v, double scale) { return std::round(v * scale) / scale; };
  double heading = std::remainder(radians_to_degrees(p.heading), 360.0);
  if (heading <= -180.0) heading += 360.0;
  return ordered_json::array({rounded(p.position.x(), 1e4), rounded(p.position.y(), 1e4), rounded(heading, 10)});
}

ordered_json poses(const std::vector<sim::Pose>& list) {
  ordered_json out = ordered_json::array();
  for (const sim::Pose& p : list) out.push_back(pose_triple(p));
  return out;
}

ordered_json settings_json(const sim::RunSettings& s) {
  return {{"robots", s.robots}, {"ticks", s.ticks}, {"ticks_per_second", s.ticks_per_second}, {"physics_substeps", s.physics_substeps}};
}

}  // namespace

std::string write_runs_json(const std::string& arena_name, const std::string& objective, const sim::RunSettings& settings,
                            const std::vector<SeededRun>& runs) {
  ordered_json out{{"arena", arena_name}, {"objective", objective}, {"settings", settings_json(settings)}};
  ordered_json list = ordered_json::array();
  double sum = 0, sum_sq = 0;
  for (const SeededRun& r : runs) {
    ordered_json item{{"seed", r.seed}};
    if (r.result.score) {
      item["score"] = r.result.score->score;
      ordered_json details = ordered_json::object();
      for (const auto& [name, value] : r.result.score->details) details[name] = value;
      item["details"] = details;
      sum += r.result.score->score;
      sum_sq += r.result.score->score * r.result.score->score;
    }
    item["final"] = poses(r.result.final);
    if (!r.result.trips.empty()) item["trips"] = r.result.trips;
    list.push_back(item);
  }
  out["runs"] = list;
  const double n = static_cast<double>(runs.size());
  if (n > 0) {
    const double mean = sum / n;
    const double variance = n > 1 ? std::max(0.0, (sum_sq - n * mean * mean) / (n - 1)) : 0.0;
    out["summary"] = {{"runs", runs.size()}, {"mean", mean}, {"sd", std::sqrt(variance)}};
  }
  return out.dump(1) + "\n";
}

std::string write_trace_json(const SeededRun& run, const sim::RunSettings& settings) {
  ordered_json out{{"format", "swarm-mission-studio/trace"}, {"version", 1}, {"seed", run.seed},
                   {"ticks_per_second", settings.ticks_per_second}, {"robots", settings.robots},
                   {"start", poses(run.result.start)}};
  ordered_json ticks = ordered_json::array();
  for (const sim::TraceTick& t : run.result.trace) ticks.push_back({{"poses", poses(t.robots)}, {"states", t.states}});
  out["ticks"] = ticks;
  return out.dump() + "\n";
}

}  // namespace sms
