#pragma once
// The files `studio experiment -o DIR` writes (docs/design.md): the scores of every design and
// the t-curves of the Demonstration-Cho designs, as CSV, and everything as one JSON document.
#include <optional>
#include <string>
#include <string_view>

#include "core/design/experiment.hpp"
#include "core/design/retired_settings.hpp"

namespace sms {

// method,design,seed,score,controller
std::string write_experiment_scores_csv(const design::ExperimentResult& result);
// method,designs,median,notch_low,notch_high,lower_hinge,upper_hinge,min,max,mean,median_runs:
// per method, the numbers of its notched box plot (R's boxplot.stats: two medians differ at
// about 95% confidence when their notches do not overlap), and the median simulations a design used.
std::string write_experiment_summary_csv(const design::ExperimentResult& result);
// method,design,iteration,t,best_t,simulations (the simulations run by the end of the iteration)
std::string write_experiment_t_curves_csv(const design::ExperimentResult& result);

// What experiment.json says about the experiment beside its designs.
struct ExperimentHeader {
  std::string arena;         // the mission's name
  std::string objective;
  std::string arena_digest;  // text_digest of the arena's JSON as the experiment ran it (empty: not recorded)
};

std::string write_experiment_json(const design::ExperimentResult& result, const design::ExperimentSettings& settings,
                                  const ExperimentHeader& header);

struct ExperimentFile {
  ExperimentHeader header;
  design::ExperimentSettings settings;
  design::ExperimentResult result;
  // Settings this studio no longer runs that the experiment was made with: it opens, renders
  // and rescores (but with final-inside features, `settings.features` is not what it used), and
  // cannot be resumed here.
  std::vector<design::RetiredSetting> retired;
};
// Reads back what write_experiment_json wrote; nullopt with `error` saying what and where.
std::optional<ExperimentFile> read_experiment_json(std::string_view json, std::string& error);

// One design as experiment.json's "designs" holds it (what an experiment job's event says).
std::string write_design_outcome_json(const design::DesignOutcome& design);
std::optional<design::DesignOutcome> read_design_outcome_json(std::string_view json, std::string& error);

}  // namespace sms
