#include "studio/cli/simplify_command.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "core/control/fsm_config.hpp"
#include "core/control/pfsm_simplify.hpp"
#include "core/formats/number_text.hpp"
#include "core/formats/simplified_pfsm_json.hpp"
#include "core/stats/two_sample.hpp"
#include "studio/cli/arena_files.hpp"
#include "studio/cli/commands.hpp"
#include "studio/cli/evaluator_choice.hpp"

namespace sms::cli {

namespace {

struct SimplifyOptions {
  std::string arena, fsm_config;
  int check_runs = 0;
  std::uint64_t seed = 1;
  bool json = false;
  EvaluatorOptions evaluator;
};

// The scores of both controllers on seeds seed .. seed + runs - 1.
stats::TwoSampleComparison check(const Arena& arena, const std::string& original, const std::string& simplified, const SimplifyOptions& o) {
  const exec::SimulationTarget target{arena, arena.mission.objective, sim::settings_for(arena)};
  const auto evaluator = make_evaluator(target, o.evaluator);
  std::vector<exec::Experiment> batch;
  for (const std::string* controller : {&original, &simplified})
    for (int k = 0; k < o.check_runs; ++k) batch.push_back({exec::ControllerKind::Pfsm, *controller, o.seed + static_cast<std::uint64_t>(k)});
  const auto outcomes = evaluator->evaluate(batch);
  std::vector<double> a, b;
  for (std::size_t k = 0; k < outcomes.size(); ++k) (k < static_cast<std::size_t>(o.check_runs) ? a : b).push_back(outcomes[k].score);
  return stats::compare_samples(a, b);
}

void print_text(const control::PfsmDescription& before, const control::SimplifiedPfsm& s, const std::optional<stats::TwoSampleComparison>& c) {
  std::cout << write_fsm_config(s.pfsm) << "\n";
  std::cout << "states " << before.states.size() << " -> " << s.pfsm.states.size() << ", transitions " << transition_count(before) << " -> "
            << transition_count(s.pfsm) << "\n";
  for (const control::PfsmRemoval& r : s.removed) {
    std::cout << "removed state " << r.state;
    if (r.transition >= 0) std::cout << " transition " << r.transition;
    std::cout << ": " << r.reason << "\n";
  }
  std::cout << (s.same_random_draws ? "runs: bit for bit the original's (the same random draws)\n"
                                    : "runs: alike in distribution, not seed by seed (the removed parts drew random numbers)\n");
  if (!c) return;
  std::cout << "check over " << c->a.n << " seeds: original mean " << format_rounded(c->a.mean, 2) << ", simplified mean "
            << format_rounded(c->b.mean, 2) << ", difference " << format_rounded(c->difference, 2) << " (standard error "
            << format_rounded(c->standard_error, 2) << "), rank-sum p = " << format_rounded(c->rank_sum_p, 3) << ": "
            << (c->identical ? "identical" : c->alike() ? "alike" : "NOT alike") << "\n";
}

void simplify_command(const SimplifyOptions& o, int& exit_code) {
  const FsmConfigParse parsed = parse_fsm_config(o.fsm_config);
  if (!parsed.pfsm) {
    std::cerr << "studio: --fsm-config: " << describe(*parsed.error) << "\n";
    exit_code = kExitBadInput;
    return;
  }
  auto arena = load_or_report(o.arena, exit_code);
  if (!arena || !valid_or_report(o.arena, *arena, exit_code)) return;
  const control::SimplifiedPfsm simplified = control::simplify(*parsed.pfsm, *arena);
  std::optional<stats::TwoSampleComparison> comparison;
  if (o.check_runs > 0) {
    if (arena->mission.objective.empty()) {
      std::cerr << "studio: " << o.arena << ": the arena has no objective to compare the two controllers' scores on\n";
      exit_code = kExitBadInput;
      return;
    }
    try {
      comparison = check(*arena, write_fsm_config(*parsed.pfsm), write_fsm_config(simplified.pfsm), o);
    } catch (const std::exception& e) {
      std::cerr << "studio: " << o.arena << ": " << e.what() << "\n";
      exit_code = kExitBadInput;
      return;
    }
  }
  if (o.json) std::cout << write_simplified_pfsm_json(*parsed.pfsm, simplified, comparison);
  else print_text(*parsed.pfsm, simplified, comparison);
  if (comparison && !comparison->alike()) exit_code = kExitFailure;
}

}  // namespace

void add_simplify(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("simplify", "Remove what a PFSM cannot use in an arena (unreachable states, transitions that cannot fire) and say why");
  auto o = std::make_shared<SimplifyOptions>();
  cmd->add_option("ARENA", o->arena, "The arena (.json or .argos)")->required();
  cmd->add_option("--fsm-config", o->fsm_config, "The AutoMoDe PFSM to simplify")->required();
  cmd->add_option("--check", o->check_runs, "Also run both controllers on N seeds and compare their scores (exit 4 when they differ)")
      ->check(CLI::Range(2, 100000));
  cmd->add_option("--seed", o->seed, "The first seed of --check")->capture_default_str();
  cmd->add_flag("--json", o->json, "Print the result as JSON");
  add_evaluator_options(*cmd, o->evaluator);
  cmd->callback([o, &exit_code] { simplify_command(*o, exit_code); });
}

}  // namespace sms::cli
