// Demonstrations at moments: the file formats, validation with located errors, the positions a
// run keeps at the demonstrated ticks, and the features Demonstration-Cho compares.
#include <doctest/doctest.h>

#include "core/arena/moments.hpp"
#include "core/arena/presets.hpp"
#include "core/arena/validation.hpp"
#include "core/design/demo_cho_features.hpp"
#include "core/design/reward_map.hpp"
#include "core/exec/controller_text.hpp"
#include "core/exec/simulation_target.hpp"
#include "core/formats/arena_argos.hpp"
#include "core/formats/arena_json.hpp"
#include "core/missions/objective.hpp"
#include "test_support.hpp"

using namespace sms;
using doctest::Approx;
using sms::test::all;
using sms::test::has_problem_at;

namespace {

constexpr design::FeatureKind kFinal = design::FeatureKind::PatchesObstaclesNeighbours;

// Shift with a demonstration of no moment added at the end: three position blocks.
Arena shift_with_untimed_demo() {
  Arena arena = *make_preset("shift");
  Demonstration untimed = arena.demonstrations[2];
  untimed.id = 0;
  untimed.moment.reset();
  add_demonstration(arena, untimed);
  return arena;
}

}  // namespace

TEST_CASE("moments round-trip through JSON and .argos, and only an arena with one is written as version 2") {
  Arena arena = *make_preset("aac");
  CHECK(write_arena_json(arena).find("\"version\": 1") != std::string::npos);
  arena.demonstrations[0].moment = Moment{30, 30};
  arena.demonstrations[1].moment = Moment{60, 90.5};
  const std::string text = write_arena_json(arena);
  CHECK(text.find("\"version\": 2") != std::string::npos);
  CHECK(text.find("\"at_s\": 30") != std::string::npos);
  const auto back = read_arena_json(text);
  REQUIRE_MESSAGE(back.arena, all(back.problems));
  CHECK(*back.arena == arena);
  const std::string argos = write_arena_argos(arena);
  CHECK(argos.find("moment=\"60,90.5\"") != std::string::npos);
  const auto imported = read_arena_argos(argos);
  REQUIRE_MESSAGE(imported.arena, all(imported.problems));
  CHECK(imported.arena->demonstrations == arena.demonstrations);
  const auto shift = read_arena_json(write_arena_json(*make_preset("shift")));
  REQUIRE(shift.arena);
  CHECK(*shift.arena == *make_preset("shift"));
}

TEST_CASE("a malformed moment names where it is and what is wrong") {
  const auto read = [](const std::string& moment) {
    return read_arena_json(R"({"format": "swarm-mission-studio/arena", "version": 2, "demonstrations": [{"robots": [], "moment": )" + moment + "}]}").problems;
  };
  CHECK(has_problem_at(read(R"("soon")"), "/demonstrations/0/moment"));
  CHECK(has_problem_at(read(R"({})"), "/demonstrations/0/moment"));
  CHECK(has_problem_at(read(R"({"at_s": "ten"})"), "/demonstrations/0/moment/at_s"));
  CHECK(has_problem_at(read(R"({"from_s": 1})"), "/demonstrations/0/moment/to_s"));
  CHECK(has_problem_at(read(R"({"at_s": 1, "to_s": 2})"), "/demonstrations/0/moment/to_s"));
  const auto argos = read_arena_argos(R"(<argos-configuration><loop_functions><demonstration name="d" moment="later"/></loop_functions></argos-configuration>)");
  CHECK(all(argos.problems).find("attribute 'moment' of <demonstration> must be seconds") != std::string::npos);
}

TEST_CASE("validation places each moment problem: outside the run, a window backwards, a moment with no robots") {
  Arena arena = *make_preset("shift");
  CHECK_MESSAGE(validate(arena).empty(), all(validate(arena)));
  auto with_moment = [&](Moment m) {
    Arena a = arena;
    a.demonstrations[0].moment = m;
    return validate(a);
  };
  CHECK(with_moment({120, 120}).empty());
  CHECK(with_moment({0, 0}).empty());
  const Problems late = with_moment({100, 130});
  CHECK(has_problem_at(late, "/demonstrations/0/moment"));
  CHECK(all(late).find("the window 100 - 130 s is outside the run, which lasts 120 s") != std::string::npos);
  CHECK(has_problem_at(with_moment({-1, -1}), "/demonstrations/0/moment"));
  CHECK(has_problem_at(with_moment({60, 30}), "/demonstrations/0/moment/to_s"));
  Arena flows = *make_preset("foraging");
  flows.demonstrations[0].moment = Moment{10, 10};
  CHECK(all(validate(flows)).find("this demonstration places none") != std::string::npos);
}

TEST_CASE("a moment stands for the tick nearest to it, a window for five ticks from its start to its end") {
  CHECK(moment_ticks({30, 30}, 10, 1200) == std::vector<int>{300});
  CHECK(moment_ticks({0, 0}, 10, 1200) == std::vector<int>{0});
  CHECK(moment_ticks({0, 60}, 10, 1200) == std::vector<int>{0, 150, 300, 450, 600});
  CHECK(moment_ticks({1, 1.2}, 10, 1200) == std::vector<int>{10, 11, 12});  // shorter than five ticks
  CHECK(moment_ticks({100, 200}, 10, 1200) == std::vector<int>{1000, 1050, 1100, 1150, 1200});  // clamped to the run
  const Arena shift = *make_preset("shift");
  CHECK(demonstrated_moments(shift) == std::vector<Moment>{{0, 60}, {60, 120}});
  CHECK(demonstrated_moment_ticks(shift, 10, 1200) == std::vector<int>{0, 150, 300, 450, 600, 750, 900, 1050, 1200});
  CHECK(demonstrated_moment_ticks(*make_preset("aac"), 10, 1800).empty());
  CHECK(describe_moment({0, 60}) == "0 - 60 s");
  CHECK(describe_moment({12.5, 12.5}) == "at 12.5 s");
  // A builder's field.
  CHECK(parse_moment_text(" 60 ").moment == Moment{60, 60});
  CHECK(parse_moment_text("0 - 60 s").moment == Moment{0, 60});
  CHECK(parse_moment_text("-5").moment == Moment{-5, -5});  // validation refuses it, naming the run
  CHECK_FALSE(parse_moment_text("").moment);
  CHECK(parse_moment_text("").error.empty());
  CHECK(parse_moment_text("soon").error == "'soon' is not a moment: write seconds (60) or a window (0 - 60)");
  CHECK(moment_field_text({0, 60}) == "0 - 60");
  CHECK(moment_field_text({90, 90}) == "90");
}

TEST_CASE("a run keeps the swarm's positions at the demonstrated ticks: its start, then after each tick") {
  const Arena arena = *make_preset("shift");
  sim::RunSettings settings = sim::settings_for(arena);
  settings.record_trace = true;
  const sim::CompiledArena compiled(arena);
  const auto parsed = exec::parse_controller(exec::ControllerKind::Pfsm, "--nstates 1 --s0 0 --rwm0 50");
  REQUIRE(parsed.factory);
  const sim::RunResult r = sim::run(compiled, *parsed.factory, nullptr, 7, settings);
  const std::vector<int> ticks = demonstrated_moment_ticks(arena, settings.ticks_per_second, settings.ticks);
  REQUIRE(r.moment_samples.size() == ticks.size());
  // Tick 0 is the swarm as the physics holds it after placement (single precision).
  for (std::size_t i = 0; i < r.start.size(); ++i) CHECK((r.moment_samples[0][i] - r.start[i].position).norm() < 1e-6);
  for (std::size_t k = 1; k < ticks.size(); ++k) {
    CAPTURE(ticks[k]);
    const sim::TraceTick& after = r.trace[static_cast<std::size_t>(ticks[k] - 1)];
    for (std::size_t i = 0; i < after.robots.size(); ++i) CHECK(r.moment_samples[k][i] == after.robots[i].position);
  }
  // The target hands them on, robots x ticks, and its run scope counts them.
  exec::TargetWorker worker({arena, "Shift", sim::settings_for(arena)});
  const exec::Outcome o = worker.run({exec::ControllerKind::Pfsm, "--nstates 1 --s0 0 --rwm0 50", 7});
  CHECK(o.moment_positions.size() == 20 * ticks.size());
  CHECK(exec::run_scope(arena, "d", 1).moment_samples == static_cast<int>(ticks.size()));
  CHECK(exec::run_scope(*make_preset("aac"), "d", 1).moment_samples == 0);
}

TEST_CASE("demonstrations of one moment are alternatives, moments sit side by side, a window is the mean of its ticks") {
  const Arena arena = shift_with_untimed_demo();
  const auto blocks = design::position_blocks(arena);
  REQUIRE(blocks.size() == 3);
  CHECK_FALSE(blocks[0].moment);  // the demonstration without a moment comes first
  CHECK(blocks[0].demonstrations == std::vector<std::size_t>{4});
  CHECK(blocks[1].moment == Moment{0, 60});
  CHECK(blocks[1].demonstrations == std::vector<std::size_t>{0, 1});
  CHECK(blocks[2].demonstrations == std::vector<std::size_t>{2, 3});
  const design::FeatureMap map = design::feature_map(arena, kFinal);
  const auto f = [&](std::size_t i) { return map.features(design::positions_of(arena.demonstrations[i])); };
  const Eigen::Index n = f(0).size();
  const auto demos = design::demonstration_features(arena, kFinal);
  REQUIRE(demos.size() == 5);
  REQUIRE(demos[0].size() == 3 * n);
  // Demonstration 1 gives the first minute's block; the others' blocks are their demonstrations' means.
  CHECK(demos[0].segment(n, n).isApprox(f(0)));
  CHECK(demos[0].head(n).isApprox(f(4)));
  CHECK(demos[0].tail(n).isApprox((f(2) + f(3)) / 2));
  const Eigen::VectorXd expert = design::mean_features(demos);
  CHECK(expert.segment(n, n).isApprox((f(0) + f(1)) / 2));
  CHECK(expert.tail(n).isApprox((f(2) + f(3)) / 2));

  // A run's blocks: its end under the timing, then each window's mean over its ticks.
  const design::RunFeatures of_run(arena, kFinal, design::FeatureTiming::End);
  exec::Outcome o;
  const std::vector<int> ticks = demonstrated_moment_ticks(arena, 10, 1200);
  std::vector<std::vector<Vec2>> at(ticks.size());
  for (std::size_t k = 0; k < ticks.size(); ++k) {
    for (int i = 0; i < 20; ++i) at[k].push_back({0.05 * i - 0.5, -0.9 + 0.2 * static_cast<double>(k)});
    o.moment_positions.insert(o.moment_positions.end(), at[k].begin(), at[k].end());
  }
  o.final_positions = at.back();
  const Eigen::VectorXd run = of_run(o);
  REQUIRE(run.size() == 3 * n);
  CHECK(run.head(n).isApprox(map.features(o.final_positions)));
  Eigen::VectorXd first = Eigen::VectorXd::Zero(n), second = Eigen::VectorXd::Zero(n);
  for (std::size_t k = 0; k < 5; ++k) first += map.features(at[k]) / 5;
  for (std::size_t k = 4; k < 9; ++k) second += map.features(at[k]) / 5;
  CHECK(run.segment(n, n).isApprox(first));
  CHECK(run.tail(n).isApprox(second));
  o.moment_positions.pop_back();
  CHECK_THROWS_AS(of_run(o), std::logic_error);  // a run that kept other ticks is refused, never misread
}

TEST_CASE("the reward map of a moment uses its demonstrations and its weights, and the weight groups are named by moment") {
  const Arena arena = *make_preset("shift");
  const Eigen::Index n = design::feature_map(arena, kFinal).features(design::positions_of(arena.demonstrations[0])).size();
  Eigen::VectorXd w = Eigen::VectorXd::Zero(2 * n);
  w.head(n).setConstant(1);  // only the first minute is rewarded
  const design::RewardMap first = design::reward_map(arena, kFinal, w, 0.1, 0);
  const design::RewardMap second = design::reward_map(arena, kFinal, w, 0.1, 1);
  CHECK(first.largest > 0);
  CHECK(second.largest == 0);
  CHECK_THROWS_AS(design::reward_map(arena, kFinal, w, 0.1, 2), std::invalid_argument);
  const auto groups = design::weight_groups(arena, kFinal, w);
  REQUIRE(groups.size() == 6);  // two patches and the neighbours, per moment
  CHECK(groups[0].label == "0 - 60 s: patch 1 (black)");
  CHECK(groups[3].label == "60 - 120 s: patch 1 (black)");
  CHECK(groups[3].sum == 0);
}

TEST_CASE("the Shift objective counts the white disc in the run's first half and the black one in its second") {
  const Arena arena = *make_preset("shift");
  auto made = missions::make_objective("Shift", arena);
  REQUIRE(made.objective);
  auto& shift = *made.objective;
  shift.reset();
  const std::vector<Vec2> on_white(3, Vec2{0, -0.6}), on_black(2, Vec2{0, 0.6});
  std::vector<Vec2> both = on_white;
  both.insert(both.end(), on_black.begin(), on_black.end());
  for (int t = 0; t < 1200; ++t) shift.observe_tick(both);
  CHECK(shift.finish(both).score == 600 * 3 + 600 * 2);
  CHECK_FALSE(missions::make_objective("Shift", *make_preset("homing")).objective);
}
