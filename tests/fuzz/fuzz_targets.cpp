#include "tests/fuzz/fuzz_targets.hpp"

#include <algorithm>

#include "core/arena/validation.hpp"
#include "core/control/evostick.hpp"
#include "core/formats/arena_argos.hpp"
#include "core/formats/arena_json.hpp"
#include "core/formats/chart_data.hpp"
#include "core/formats/design_json.hpp"
#include "core/formats/experiment_files.hpp"
#include "core/control/fsm_config.hpp"

namespace sms::fuzz {

namespace {

void require_same(const std::string& first, const std::string& again, const char* what) {
  if (first != again) throw InvariantBroken(std::string(what) + ": written, read and written again, the text differs");
}

void arena_json(std::string_view input) {
  const ArenaReadResult read = read_arena_json(input);
  if (!read.arena) return;
  validate(*read.arena);
  const std::string text = write_arena_json(*read.arena);
  const ArenaReadResult again = read_arena_json(text);
  if (!again.arena) throw InvariantBroken("arena JSON: the studio's own writing of an arena it read is refused");
  require_same(text, write_arena_json(*again.arena), "arena JSON");
}

void argos(std::string_view input) {
  const ArgosReadResult read = read_arena_argos(input);
  if (!read.arena) return;
  validate(*read.arena);
  const std::string text = write_arena_argos(*read.arena);
  const ArgosReadResult again = read_arena_argos(text);
  if (!again.arena) throw InvariantBroken(".argos: the studio's own export of an arena it imported is refused");
  require_same(text, write_arena_argos(*again.arena), ".argos");
}

void fsm_config(std::string_view input) {
  const FsmConfigParse parse = parse_fsm_config(input);
  if (!parse.pfsm) {
    if (parse.error) describe(*parse.error);
    return;
  }
  const std::string text = write_fsm_config(*parse.pfsm);
  const FsmConfigParse again = parse_fsm_config(text);
  if (!again.pfsm) throw InvariantBroken("fsm-config: the studio's own writing of a PFSM it read is refused");
  require_same(text, write_fsm_config(*again.pfsm), "fsm-config");
}

void weights(std::string_view input) {
  const control::EvostickParse parse = control::parse_evostick_weights(std::string(input));
  if (!parse.weights) return;
  const std::string text = control::write_evostick_weights(*parse.weights);
  const control::EvostickParse again = control::parse_evostick_weights(text);
  if (!again.weights) throw InvariantBroken("EvoStick weights: the studio's own writing of weights it read is refused");
  require_same(text, control::write_evostick_weights(*again.weights), "EvoStick weights");
}

void demo_cho_result(std::string_view input) {
  std::string error;
  const auto file = read_demo_cho_json(input, error);
  if (!file) return;
  const std::string text = write_demo_cho_json(file->result, file->settings, file->context);
  const auto again = read_demo_cho_json(text, error);
  if (!again) throw InvariantBroken("design result: the studio's own writing of a result it read is refused: " + error);
  require_same(text, write_demo_cho_json(again->result, again->settings, again->context), "design result");
}

void experiment(std::string_view input) {
  std::string error;
  const auto file = read_experiment_json(input, error);
  if (!file) return;
  write_experiment_scores_csv(file->result);
  write_experiment_summary_csv(file->result);
  write_experiment_t_curves_csv(file->result);
  const std::string text = write_experiment_json(file->result, file->settings, file->header);
  const auto again = read_experiment_json(text, error);
  if (!again) throw InvariantBroken("experiment: the studio's own writing of an experiment it read is refused: " + error);
  require_same(text, write_experiment_json(again->result, again->settings, again->header), "experiment");
}

void charts(std::string_view input) {
  read_t_curves(input, TPlotAxis::Iterations);
  read_t_curves(input, TPlotAxis::Simulations);
  read_method_scores(input);
  std::string error;
  read_trace_json(input, error);
}

}  // namespace

const std::vector<Target>& targets() {
  static const std::vector<Target> all = {{"arena_json", arena_json}, {"argos", argos},           {"fsm_config", fsm_config},
                                          {"weights", weights},       {"demo_cho_result", demo_cho_result},
                                          {"experiment", experiment}, {"charts", charts}};
  return all;
}

const Target* target_named(std::string_view name) {
  const auto& all = targets();
  const auto it = std::find_if(all.begin(), all.end(), [&](const Target& t) { return name == t.name; });
  return it == all.end() ? nullptr : &*it;
}

}  // namespace sms::fuzz
