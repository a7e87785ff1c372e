#include "studio/server/picture_service.hpp"

#include "core/design/experiment.hpp"
#include "core/formats/arena_json.hpp"
#include "core/formats/chart_data.hpp"
#include "core/control/fsm_config.hpp"
#include "core/control/pfsm_simplify.hpp"
#include "core/exec/pfsm_usage_runs.hpp"
#include "core/sim/placement.hpp"
#include "core/design/reward_map.hpp"
#include "core/formats/number_text.hpp"
#include "studio/render/pictures.hpp"
#include "studio/render/png_codec.hpp"
#include "studio/render/scene/reward_drawing.hpp"

namespace sms::server {

std::string PictureService::png(const PictureSize& size, render::DrawFunction draw) {
  try {
    return render::encode_png(renders_.render(size.width, size.height, std::move(draw)));
  } catch (const render::RenderError& e) {
    throw ApiError(422, "invalid_picture", e.what());
  }
}

std::string PictureService::arena_snapshot(std::int64_t id, std::int64_t revision, const PictureSize& size, int demo, bool ids) {
  const Json view = revision > 0 ? arenas_.get_at(id, revision) : arenas_.get(id);
  const ArenaReadResult read = read_arena_json(view["arena"].dump());
  if (!read.arena) throw ApiError(422, "invalid_arena", "the stored arena does not read");
  render::SnapshotOptions options;
  options.demo = demo;
  options.robot_ids = ids;
  try {
    return png(size, render::arena_snapshot(*read.arena, options));
  } catch (const render::RenderError& e) {
    throw ApiError(422, "invalid_picture", e.what(), "/demo");
  }
}

namespace {

// Pictures from an experiment's chart data, titled as studio render-tplot and render-boxplot title them.
std::string chart_title(const std::string& what, const SeriesRead& read) { return what + (read.title.empty() ? "" : ": " + read.title); }

}  // namespace

std::string PictureService::job_boxplot(std::int64_t id, const PictureSize& size) {
  const SeriesRead read = read_method_scores(jobs_.experiment_json(id));
  if (!read.error.empty()) throw ApiError(409, "no_design", "job " + std::to_string(id) + ": " + read.error);
  return png(size, render::box_picture(read.series, chart_title("Design scores", read) + " (job " + std::to_string(id) + ")", "score on the objective"));
}

std::string PictureService::job_tplot(std::int64_t id, const PictureSize& size, bool by_simulations) {
  const Json job = jobs_.get(id);
  if (job["method"] == "experiment") {
    const SeriesRead read = read_t_curves(jobs_.experiment_json(id), by_simulations ? TPlotAxis::Simulations : TPlotAxis::Iterations);
    if (!read.error.empty()) throw ApiError(409, "no_events", "job " + std::to_string(id) + ": " + read.error);
    return png(size, render::curve_picture(read.series, chart_title("Demonstration-Cho t-plot", read) + " (job " + std::to_string(id) + ")",
                                           "t (margin)", by_simulations ? "simulations" : "iteration"));
  }
  const Json& events = job["events"];
  if (events.empty())
    throw ApiError(409, "no_events", "job " + std::to_string(id) + " has no finished iteration yet: its t-plot starts with the first");
  const bool demo_cho = job["method"] == "demo-cho";
  NamedSeries curve{demo_cho ? "t" : "best estimated score", {}, {}, {}};
  for (const Json& e : events) {
    const Json& event = e["event"];
    if (!demo_cho && event["elites"].empty()) continue;
    curve.values.push_back(demo_cho ? event["t"].get<double>() : event["elites"][0]["mean_score"].get<double>());
    // A Demonstration-Cho event counts every run so far; an objective design's, its budget used.
    if (by_simulations) curve.x.push_back(event.value(demo_cho ? "runs_used" : "budget_used", 0));
  }
  const std::vector<NamedSeries> curves{curve};
  const std::string title = design::method_title(job["method"].get<std::string>()) + ", job " + std::to_string(id) +
                            (demo_cho ? ": t-plot" : ": best score per iteration");
  try {
    return png(size, render::curve_picture(curves, title, demo_cho ? "t (margin)" : "estimated score", by_simulations ? "simulations" : "iteration"));
  } catch (const render::RenderError& e) {
    throw ApiError(409, "no_events", e.what());
  }
}

std::string PictureService::job_fsm(std::int64_t id, const PictureSize& size, bool simplify, int usage_runs) {
  const auto parsed = parse_fsm_config(jobs_.best_pfsm(id, "perceptron, which has no states to draw"));
  if (parsed.error) throw ApiError(500, "internal_error", "the job's best design does not parse");
  control::PfsmDescription pfsm = *parsed.pfsm;
  std::string title = "Best design of job " + std::to_string(id);
  if (!simplify && usage_runs == 0) return png(size, render::pfsm_picture(pfsm, title));
  const Arena arena = jobs_.arena_of(id);
  std::vector<int> numbers;
  if (simplify) {
    const control::SimplifiedPfsm simplified = control::simplify(pfsm, arena);
    if (!simplified.removed.empty()) {
      numbers = simplified.original_states;
      title += ", simplified for its arena (" + std::to_string(pfsm.states.size() - simplified.pfsm.states.size()) + " states and " +
               std::to_string(transition_count(pfsm) - transition_count(simplified.pfsm)) + " transitions fewer)";
      pfsm = simplified.pfsm;
    }
  }
  std::optional<control::PfsmUsage> usage;
  if (usage_runs > 0) {
    try {
      usage = exec::measure_pfsm_usage(arena, pfsm, usage_runs, 1);
    } catch (const sim::PlacementError& e) {
      throw ApiError(422, "invalid_arena", std::string("the job's arena cannot place its robots: ") + e.what());
    }
    title += ", as " + std::to_string(usage_runs) + " runs use it";
  }
  return png(size, render::pfsm_picture(pfsm, title, usage, numbers));
}

std::string PictureService::job_reward(std::int64_t id, const PictureSize& size, int iteration, int demo) {
  const JobManager::DemoChoView job = jobs_.demo_cho_view(id);
  if (iteration >= 0 && static_cast<std::size_t>(iteration) >= job.events.size())
    throw ApiError(422, "invalid_parameter",
                   "job " + std::to_string(id) + " has iterations 0 to " + std::to_string(job.events.size() - 1) + " so far", "/iteration");
  const std::size_t at = iteration < 0 ? design::best_iteration(job.events, job.best_design) : static_cast<std::size_t>(iteration);
  if (demo < 1 || static_cast<std::size_t>(demo) > job.arena.demonstrations.size())
    throw ApiError(422, "invalid_parameter", "the job's arena has " + std::to_string(job.arena.demonstrations.size()) + " demonstration(s)", "/demo");
  render::RewardPicture picture;
  try {
    picture = render::reward_picture(job.arena, job.features, job.events, at, demo, "Job " + std::to_string(id) + ":");
  } catch (const std::invalid_argument& e) {
    throw ApiError(422, "invalid_picture", e.what());
  }
  return png(size, [arena = job.arena, picture](render::Canvas& canvas) { render::draw_reward_picture(canvas, arena, picture); });
}

}  // namespace sms::server
