// The mission objectives of missions.md on hand-made final states.
#include <doctest/doctest.h>

#include "core/arena/presets.hpp"
#include "core/missions/network_objective.hpp"
#include "core/missions/objective.hpp"

using namespace sms;
using namespace sms::missions;
using doctest::Approx;

namespace {

std::unique_ptr<Objective> objective(const char* preset, const char* name) {
  auto made = make_objective(name, *make_preset(preset));
  REQUIRE(made.objective);
  return std::move(made.objective);
}

}  // namespace

TEST_CASE("AAC sums, tick by tick, the robots on the black disc") {
  auto aac = objective("aac", "AAC");
  aac->reset();
  aac->observe_tick({{0, 0.6}, {0.29, 0.6}, {0, -0.6}});
  aac->observe_tick({{0, 0.6}, {0.31, 0.6}, {0, 0.89}});
  CHECK(aac->finish({}).score == 4);
  aac->reset();
  CHECK(aac->finish({}).score == 0);
}

TEST_CASE("Homing counts the robots home at the end and reports the fraction") {
  auto homing = objective("homing", "Homing");
  const auto s = homing->finish({{0, -0.7}, {0.1, -0.8}, {0, 0.8}, {1, 0}});
  CHECK(s.score == 2);
  REQUIRE(s.details.size() == 1);
  CHECK(s.details[0].first == "fraction");
  CHECK(s.details[0].second == Approx(0.5));
}

TEST_CASE("SCA counts robots strictly inside the shelter") {
  auto sca = objective("sca", "SCA");
  sca->observe_tick({{0, 0}, {0.3, 0}, {0.29, 0.07}, {0, 0.2}});
  CHECK(sca->finish({}).score == 2);
}

TEST_CASE("CFA: 2.5 m and a score of 0 when every robot is on a forbidden disc, more when they spread") {
  auto cfa = objective("cfa", "CFA");
  const auto forbidden = cfa->finish({{0.5, 0.5}, {-0.5, 0}});
  CHECK(forbidden.score == 0);
  CHECK(forbidden.details[0].second == 2.5);
  const auto one = cfa->finish({{0, 0}});
  CHECK(one.details[0].second == Approx(0.78).epsilon(0.05));  // mean distance to the centre of the dodecagon
  std::vector<Vec2> grid;
  for (double x = -1.0; x <= 1.0; x += 0.5)
    for (double y = -1.0; y <= 1.0; y += 0.5) grid.push_back({x, y + 0.01});
  CHECK(cfa->finish(grid).score > one.score);
}

TEST_CASE("SPC: the defaults without robots, less when robots cover the square and the circle") {
  auto spc = objective("spc", "SPC");
  CHECK(spc->finish({}).score == Approx(0.85 / 0.08 + 0.6 / 0.06));
  const auto covered = spc->finish({{-0.6, 0}, {-0.75, 0.15}, {-0.45, -0.15}, {0.9, 0}, {0.3, 0}, {0.6, 0.3}, {0.6, -0.3}});
  CHECK(covered.score < 10);
}

TEST_CASE("LCN: the covered area of the largest connected group") {
  auto lcn = objective("lcn", "LCN");
  CHECK(lcn->finish({}).score == 0);
  CHECK(lcn->finish({{0, 0}}).score == Approx(kPi * 0.0625).epsilon(0.01));
  const double pair = lcn->finish({{0, 0}, {0.3, 0}}).score;
  CHECK(pair > kPi * 0.0625 * 1.4);
  CHECK(lcn->finish({{0, 0}, {0.3, 0}, {1, 0}}).score == Approx(pair));
  const auto group = largest_network({{0, 0}, {1, 0}, {1.3, 0}, {1.6, 0}, {0.2, 0}}, 0.35);
  CHECK(group == std::vector<std::size_t>{1, 2, 3});
}

TEST_CASE("an objective that cannot be measured is a clear error") {
  CHECK(make_objective("nope", *make_preset("aac")).error == "unknown objective 'nope'");
  CHECK(make_objective("AAC", *make_preset("lcn")).error == "the AAC objective needs a black disc patch in the arena");
  CHECK(make_objective("", *make_preset("lcn")).error.find("names no objective") != std::string::npos);
  for (const char* name : {"AAC", "Homing", "SAC", "SCA", "CFA", "SPC", "LCN"}) {
    const char* preset = std::string(name) == "Homing" ? "homing" : nullptr;
    if (!preset) {
      static std::string lower;
      lower = name;
      for (char& c : lower) c = static_cast<char>(std::tolower(c));
      preset = lower.c_str();
    }
    CHECK(make_objective(name, *make_preset(preset)).objective != nullptr);
  }
}

TEST_CASE("Foraging counts items carried from either source into the nest, one per trip, robot by robot") {
  auto foraging = objective("foraging", "Foraging");
  foraging->reset();
  // Robot 0 goes source -> open floor -> nest; robot 1 enters the nest empty-handed; robot 2
  // visits both sources before the nest (one item, not two).
  foraging->observe_tick({{0.75, 0}, {0, 0}, {-0.75, 0.1}});
  foraging->observe_tick({{0.3, -0.3}, {0, -0.7}, {0.75, -0.1}});
  foraging->observe_tick({{0.2, -0.61}, {0, -0.8}, {0.5, -0.65}});
  CHECK(foraging->finish({}).score == 2);
  // Staying in the nest delivers nothing more; a second trip delivers again.
  foraging->observe_tick({{0.2, -0.7}, {0, -0.8}, {0.5, -0.7}});
  foraging->observe_tick({{-0.7, 0}, {0, -0.8}, {0.5, -0.7}});
  foraging->observe_tick({{-0.1, -0.9}, {0, -0.8}, {0.5, -0.7}});
  CHECK(foraging->finish({}).score == 3);
  foraging->reset();
  CHECK(foraging->finish({}).score == 0);
  // Without a source or a nest there is nothing to measure, and the error says what is missing.
  Arena bare = *make_preset("lcn");
  const auto made = make_objective("Foraging", bare);
  CHECK_FALSE(made.objective);
  CHECK(made.error.find("a black patch (a source) and a white patch (the nest)") != std::string::npos);
}
