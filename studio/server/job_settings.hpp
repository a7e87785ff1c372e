#pragma once
// A design job's settings (docs/api.md, "POST /api/v1/jobs"): read from a request or from the
// store, checked, and turned into the arena the job designs on and the core's settings.
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "core/arena/arena.hpp"
#include "core/design/demonstration_cho.hpp"
#include "core/design/experiment.hpp"
#include "core/design/retired_settings.hpp"
#include "core/exec/run_cache.hpp"
#include "studio/server/api_error.hpp"

namespace sms::server {

struct JobSettings {
  std::string method;
  int budget = 1000;
  int iterations = 10;
  std::uint64_t seed = 0;
  std::string features = "final";
  std::string features_over = "end";  // a new job's: its protocol's default (parse_settings)
  std::string test_type = "F-test";  // chocolate, demo-cho: irace's race test
  double length_s = 0;  // 0: the arena's
  int evaluate = 0;     // held-out runs of the final controller (studio design --evaluate)
  std::uint64_t evaluate_seed = 100000;
  // demo-cho: the protocol, and the incremental protocol's settings (studio design has their meaning).
  std::string protocol = "incremental";
  int patience = design::DemoChoSettings{}.patience;
  int restarts = design::DemoChoSettings{}.restarts;
  std::optional<double> epsilon;
  // experiment: the designs per method (K), each final design's scoring runs, and the methods.
  int designs = 3;
  int evaluation_runs = 1;
  std::vector<std::string> methods = design::all_experiment_methods();
  // Robust design (studio design --robust): each run in the pseudo-reality its seed draws from
  // the studio's reality model; held-out scores stay the design model's.
  bool robust = false;
  // A stored job's settings that this studio no longer runs: its views work, a restart is refused.
  std::vector<design::RetiredSetting> retired;

  bool runs_demo_cho() const {
    return method == "demo-cho" || (method == "experiment" && std::any_of(methods.begin(), methods.end(), design::is_demo_cho_method));
  }

  Json to_json() const {
    Json out{{"budget", budget}, {"seed", seed}, {"length_s", length_s}};
    if (method == "experiment") {
      out["designs"] = designs;
      out["methods"] = methods;
      out["evaluation_runs"] = evaluation_runs;
      if (runs_demo_cho()) {
        out["iterations"] = iterations;
        out["features"] = features;
        out["features_over"] = features_over;
        out["patience"] = patience;
        out["restarts"] = restarts;
        out["best_by"] = std::string(design::kBestBy);
        if (epsilon) out["epsilon"] = *epsilon;
      }
    } else if (method == "demo-cho") {
      out["iterations"] = iterations;
      out["features"] = features;
      out["features_over"] = features_over;
      out["protocol"] = protocol;
      if (protocol == "incremental") {
        out["patience"] = patience;
        out["restarts"] = restarts;
        out["best_by"] = std::string(design::kBestBy);
        if (epsilon) out["epsilon"] = *epsilon;
      }
    }
    if (method != "evostick") out["test_type"] = test_type;
    if (robust) out["robust"] = true;
    if (evaluate > 0) {
      out["evaluate"] = evaluate;
      out["evaluate_seed"] = evaluate_seed;
    }
    return out;
  }
};

// A job's settings from its request, or from the store (`stored`: a Demonstration-Cho job
// stored without a protocol was made before there was another than the thesis's). Throws
// ApiError (422) naming the field that is wrong.
JobSettings parse_settings(const std::string& method, const Json& body, bool stored = false);
// The arena a job runs in, with the settings' overrides, checked for what the method needs.
Arena job_arena(const std::string& arena_json, const JobSettings& s);
design::DemoChoSettings demo_cho_settings(const Arena& arena, const JobSettings& s);
// An experiment job's settings as the core takes them (its features_over is the incremental
// protocol's; the thesis protocol takes the final state's, as `studio experiment`).
design::ExperimentSettings experiment_settings(const JobSettings& s);
// The moments of each run the job's features need (sim::RunSettings::position_samples).
int position_samples(const JobSettings& s);
// Whose runs a job's run cache holds.
exec::RunScope run_scope(const Arena& arena, const JobSettings& s);
// The reality model a robust job draws from (the arena's, else the studio's), as its result
// records it; empty for a job in the design model.
std::string robust_model_json(const JobSettings& s, const Arena& arena);

}  // namespace sms::server
