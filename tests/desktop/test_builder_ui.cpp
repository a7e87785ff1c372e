// The desktop builder's UI driven headless: ImGui frames rendered off-screen with synthetic
// mouse and key input, checked against the Arena it edits.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "core/arena/flows.hpp"
#include "core/arena/presets.hpp"
#include "core/control/fsm_config.hpp"
#include "core/control/pfsm.hpp"
#include "core/exec/pfsm_usage_runs.hpp"
#include "core/formats/arena_argos.hpp"
#include "core/sim/assessment.hpp"
#include "studio/desktop/builder_ui.hpp"
#include "studio/render/offscreen_renderer.hpp"
#include "studio/render/png_codec.hpp"

using namespace sms;
using desktop::BuilderUi;
using desktop::Selection;
using desktop::Tool;

namespace {

// Frames of the builder at 1280 x 800 with a scripted mouse and keyboard.
class Driver {
 public:
  explicit Driver(Arena arena) : ui(std::move(arena)) { frame(); }

  render::Image frame(const render::InputFunction& input = {}) {
    return renderer.render(1280, 800, [&](render::Canvas& c) { ui.frame(c.fonts, ImVec2(c.width, c.height)); },
                           [&](ImGuiIO& io) {
                             io.MousePos = mouse;
                             io.MouseDown[0] = down;
                             for (bool& k : io.KeysDown) k = false;
                             io.KeyCtrl = io.KeyShift = false;
                             if (input) input(io);
                           });
  }
  ImVec2 screen(double x, double y) const { return ui.view().to_screen(Vec2(x, y)); }
  void click(double x, double y) {
    mouse = screen(x, y);
    frame();
    down = true;
    frame();
    down = false;
    frame();
  }
  void drag(Vec2 from, Vec2 to) {
    mouse = screen(from.x(), from.y());
    frame();
    down = true;
    frame();
    for (int k = 1; k <= 5; ++k) {
      const Vec2 p = from + (to - from) * (k / 5.0);
      mouse = screen(p.x(), p.y());
      frame();
    }
    down = false;
    frame();
  }
  void press(ImGuiKey key, bool ctrl = false, bool shift = false) {
    frame([&](ImGuiIO& io) {
      io.KeysDown[key] = true;
      io.KeyCtrl = ctrl;
      io.KeyShift = shift;
    });
    frame();
  }

  render::OffscreenRenderer renderer;
  BuilderUi ui;
  ImVec2 mouse{-1, -1};
  bool down = false;
};

Arena empty_arena() {
  Arena a;
  a.shape = standard_dodecagon();
  return a;
}

}  // namespace

TEST_CASE("clicks place elements where the arena is clicked, and a drag moves one") {
  Driver d(empty_arena());
  d.ui.set_tool(Tool::Disk);
  d.click(0.0, 0.6);
  REQUIRE(d.ui.arena().patches.size() == 1);
  const Disk disk = std::get<Disk>(d.ui.arena().patches[0].area);
  CHECK(disk.center.x() == doctest::Approx(0.0).epsilon(0.02));
  CHECK(disk.center.y() == doctest::Approx(0.6).epsilon(0.02));
  d.ui.set_tool(Tool::Light);
  d.click(0.0, -1.0);
  d.ui.set_tool(Tool::Obstacle);
  d.click(0.5, 0.0);
  CHECK(d.ui.arena().lights.size() == 1);
  CHECK(d.ui.arena().obstacles.size() == 1);

  d.ui.set_tool(Tool::Select);
  d.drag(Vec2(0.0, 0.6), Vec2(-0.4, 0.3));
  const Disk moved = std::get<Disk>(d.ui.arena().patches[0].area);
  CHECK(moved.center.x() == doctest::Approx(-0.4).epsilon(0.03));
  CHECK(moved.center.y() == doctest::Approx(0.3).epsilon(0.03));
}

TEST_CASE("Delete removes the selection, Ctrl+Z and Ctrl+Shift+Z undo and redo it") {
  Driver d(*make_preset("aac"));
  d.ui.set_tool(Tool::Select);
  d.click(0.0, 0.6);  // the black disc
  REQUIRE(d.ui.selection());
  CHECK(d.ui.selection()->kind == Selection::Kind::Patch);
  d.press(ImGuiKey_Delete);
  CHECK(d.ui.arena().patches.size() == 1);
  d.press(ImGuiKey_Z, true);
  CHECK(d.ui.arena().patches.size() == 2);
  d.press(ImGuiKey_Z, true, true);
  CHECK(d.ui.arena().patches.size() == 1);
  d.press(ImGuiKey_Escape);
  CHECK(d.ui.tool() == Tool::Select);
}

TEST_CASE("e-pucks placed and saved with Demo become a demonstration, and Build hands over the arena") {
  Driver d(empty_arena());
  d.ui.set_tool(Tool::Epuck);
  for (double x : {-0.2, 0.0, 0.2}) d.click(x, 0.1);
  CHECK(d.ui.pending().size() == 3);
  d.ui.save_demonstration();
  REQUIRE(d.ui.arena().demonstrations.size() == 1);
  CHECK(d.ui.arena().demonstrations[0].robots.size() == 3);
  CHECK(d.ui.pending().empty());
  std::string built;
  d.ui.on_build = [&](const std::string& name, const Arena& arena) { built = name + ":" + write_arena_argos(arena); };
  d.ui.save_demonstration();  // nothing placed: a message, no empty demonstration
  CHECK(d.ui.arena().demonstrations.size() == 1);
  CHECK(d.ui.message().find("place e-pucks first") != std::string::npos);
  // The Build button, clicked where the panel draws it.
  d.mouse = ImVec2(1230, 61);
  d.frame();
  d.down = true;
  d.frame();
  d.down = false;
  d.frame();
  REQUIRE(built.rfind("arena:", 0) == 0);
  CHECK(built.find("<demonstration") != std::string::npos);
}

TEST_CASE("a demonstration saved with a moment keeps it, and a moment outside the run, or text that is none, is refused and changes nothing") {
  Driver d(empty_arena());
  d.ui.set_tool(Tool::Epuck);
  d.click(0.0, 0.1);
  d.ui.set_demonstration_moment("later");
  d.ui.save_demonstration();
  CHECK(d.ui.arena().demonstrations.empty());
  CHECK(d.ui.message().find("'later' is not a moment") != std::string::npos);
  CHECK(d.ui.pending().size() == 1);  // nothing placed is lost
  d.ui.set_demonstration_moment("0 - 60");
  d.ui.save_demonstration();
  REQUIRE(d.ui.arena().demonstrations.size() == 1);
  const ElementId id = d.ui.arena().demonstrations[0].id;
  CHECK(d.ui.arena().demonstrations[0].moment == Moment{0, 60});
  CHECK_FALSE(d.ui.set_moment_of(id, "500"));
  CHECK(d.ui.message().find("outside the run") != std::string::npos);
  CHECK(d.ui.arena().demonstrations[0].moment == Moment{0, 60});
  CHECK(d.ui.set_moment_of(id, "45 s"));
  CHECK(d.ui.arena().demonstrations[0].moment == Moment{45, 45});
  CHECK(d.ui.set_moment_of(id, ""));
  CHECK_FALSE(d.ui.arena().demonstrations[0].moment);
  d.frame();  // the list draws its moment fields
}

TEST_CASE("the Flow tool draws a flow between two regions, Demo saves it, and a rate the robots cannot reach is refused keeping it drawn") {
  Arena foraging = *make_preset("foraging");
  foraging.demonstrations.clear();
  Driver d(foraging);
  d.ui.set_tool(Tool::Flow);
  d.click(0.75, 0);
  d.click(0.75, 0.02);  // the same source
  CHECK(d.ui.pending_flows().empty());
  CHECK(d.ui.message().find("a flow needs two regions") != std::string::npos);
  d.ui.set_flow_by_colour(true);
  d.ui.set_flow_rate("20");
  d.click(0.75, 0);
  d.click(0, -0.9);
  REQUIRE(d.ui.pending_flows().size() == 1);
  CHECK(d.ui.pending_flows()[0].from == FlowRegion{FlowRegion::Kind::Color, 0, FloorColor::Black});
  CHECK(d.ui.pending_flows()[0].to == FlowRegion{FlowRegion::Kind::Color, 0, FloorColor::White});
  d.ui.save_demonstration();
  CHECK(d.ui.arena().demonstrations.empty());
  CHECK(d.ui.message().find("more than the robots can make") != std::string::npos);
  CHECK(d.ui.pending_flows().size() == 1);  // nothing drawn is lost
  d.ui.remove_pending_flow(0);
  d.ui.set_flow_rate("");
  d.ui.set_flow_by_colour(false);
  d.click(-0.75, 0);
  d.click(0, -0.9);
  // Selected on its arrow, its rate edited, deleted and drawn again.
  d.ui.set_tool(Tool::Select);
  const auto segments = flow_segments(d.ui.arena(), d.ui.pending_flows()[0]);
  REQUIRE(segments.size() == 1);
  const Vec2 middle = (segments[0].a + segments[0].b) / 2;
  d.click(middle.x(), middle.y());
  REQUIRE(d.ui.selection());
  CHECK(d.ui.selection()->kind == Selection::Kind::PendingFlow);
  d.frame();  // the element menu shows the flow
  CHECK_FALSE(d.ui.set_pending_flow_rate(0, "fast"));
  CHECK(d.ui.set_pending_flow_rate(0, "2"));
  CHECK(d.ui.pending_flows()[0].rate_per_minute == 2.0);
  CHECK(d.ui.set_pending_flow_rate(0, ""));
  d.ui.remove_selection();
  CHECK(d.ui.pending_flows().empty());
  d.ui.set_tool(Tool::Flow);
  d.click(-0.75, 0);
  d.click(0, -0.9);
  d.frame();  // the arrow and the pending list are drawn
  d.ui.save_demonstration();
  REQUIRE(d.ui.arena().demonstrations.size() == 1);
  const Demonstration& saved = d.ui.arena().demonstrations[0];
  CHECK(saved.robots.empty());
  REQUIRE(saved.flows.size() == 1);
  CHECK(saved.flows[0].from == FlowRegion{FlowRegion::Kind::Patch, foraging.patches[1].id});
  CHECK_FALSE(saved.flows[0].rate_per_minute);
  CHECK(d.ui.pending_flows().empty());
}

TEST_CASE("Preview shows a demonstration, and a sequence's configurations one moment after the other") {
  Driver d(*make_preset("shift"));
  const auto& demos = d.ui.arena().demonstrations;
  d.ui.preview_sequence();
  CHECK(d.ui.sequence_text() == "1/2: 0 - 60 s, " + demos[0].name);
  CHECK(d.ui.shown_demonstration() == demos[0].id);
  d.frame();
  d.ui.next_sequence_step();
  CHECK(d.ui.sequence_text() == "2/2: 60 - 120 s, " + demos[2].name);
  CHECK(d.ui.shown_demonstration() == demos[2].id);
  d.ui.next_sequence_step();
  CHECK(d.ui.sequence_text().empty());
  CHECK_FALSE(d.ui.shown_demonstration());
  d.ui.show_demonstration(demos[3].id);
  d.frame();
  CHECK(d.ui.shown_demonstration() == demos[3].id);
  Driver plain(empty_arena());
  plain.ui.preview_sequence();
  CHECK(plain.ui.message().find("no demonstration has a moment") != std::string::npos);
}

TEST_CASE("an impossible placement is refused with its reason and changes nothing") {
  Driver d(empty_arena());
  d.ui.set_tool(Tool::Disk);
  d.click(1.25, 1.25);  // outside the walls
  CHECK(d.ui.arena().patches.empty());
  CHECK(d.ui.message().find("refused") == 0);
}

TEST_CASE("the design panel's robust box designs in pseudo-realities: the same seed comes to another design, the same one each time") {
  Arena aac = *make_preset("aac");
  aac.mission.length_s = 5;
  Driver d(aac);
  desktop::DesignRequest request;
  request.method = "chocolate";
  request.budget = 60;
  request.seed = 3;
  const auto design = [&](bool robust) {
    request.robust = robust;
    REQUIRE(d.ui.start_design(request));
    for (int k = 0; k < 20000 && d.ui.design_state().running; ++k) d.frame();
    const auto state = d.ui.design_state();
    CHECK(state.status == "finished");
    return state.curve;
  };
  const auto plain = design(false), robust = design(true), again = design(true);
  CHECK(robust == again);
  CHECK(robust != plain);
}

TEST_CASE("the design panel runs Demonstration-Cho on a worker thread while frames go on") {
  Arena aac = *make_preset("aac");
  aac.mission.length_s = 5;
  Driver d(aac);
  desktop::DesignRequest request;
  request.method = "demo-cho";
  request.budget = 80;  // the incremental protocol keeps 20 of them for the feature runs and scoring
  request.iterations = 1;
  request.race_test = design::RaceTest::TTest;  // the panel's "race test"
  REQUIRE(d.ui.start_design(request));
  for (int k = 0; k < 20000 && d.ui.design_state().running; ++k) d.frame();
  const auto state = d.ui.design_state();
  CHECK(state.status == "finished");
  REQUIRE(state.curve.size() == 2);  // PFSM_0 and one iteration
  CHECK(state.curve[0] > 0);
  CHECK(state.curve[1] > 0);
  MESSAGE("t: " << state.curve[0] << ", " << state.curve[1]);
  CHECK(state.best.rfind("--nstates", 0) == 0);
  // Where each point of the curve is on a simulations axis: the runs used by then.
  REQUIRE(state.simulations.size() == 2);
  CHECK(state.simulations[0] > 0);
  CHECK(state.simulations[1] > state.simulations[0]);
  CHECK(state.evaluations >= static_cast<int>(state.simulations[1]));
  // The panel with its curve and PFSM diagram, kept for a look (a test artifact).
  const render::Image shown = d.frame();
  std::ofstream(std::filesystem::temp_directory_path() / "sms-desktop-design.png", std::ios::binary) << render::encode_png(shown);
  // The views of the finished design: how runs use the PFSM shown, and the reward map, each
  // computed on a worker thread while frames go on, and each what the CLI and REST draw.
  REQUIRE(d.ui.measure_usage(4));
  for (int k = 0; k < 20000 && d.ui.views_state().running; ++k) d.frame();
  d.ui.wait_for_views();
  auto views = d.ui.views_state();
  CHECK(views.message.empty());
  REQUIRE(views.usage);
  const auto parsed = parse_fsm_config(views.usage_of);
  REQUIRE(parsed.pfsm);
  CHECK(parsed.pfsm->states.size() <= parse_fsm_config(state.best).pfsm->states.size());  // the simplified PFSM
  REQUIRE(state.arena);
  const control::PfsmUsage direct = exec::measure_pfsm_usage(*state.arena, *parsed.pfsm, 4, 1);
  CHECK(views.usage->runs == 4);
  CHECK(views.usage->ticks_in_state == direct.ticks_in_state);
  CHECK(views.usage->firings == direct.firings);
  REQUIRE(d.ui.show_reward_map(std::nullopt, 2));
  CHECK_FALSE(d.ui.measure_usage(4));  // one view at a time
  d.ui.wait_for_views();
  views = d.ui.views_state();
  CHECK(views.message.empty());
  REQUIRE(views.reward);
  const std::size_t best = design::best_iteration(state.events, state.best);
  CHECK(views.reward_iteration == best);
  CHECK(views.reward_demo == 2);
  const render::RewardPicture reward = render::reward_picture(*state.arena, state.features, state.events, best, 2, "AAC");
  CHECK(views.reward->caption == reward.caption);
  CHECK(views.reward->map.values.size() == reward.map.values.size());
  CHECK(views.reward->map.largest == reward.map.largest);
  CHECK(views.reward->robots.size() == aac.demonstrations[1].robots.size());
  // Its robustness: 10 pseudo-realities x 10 runs, what studio assess and the browser say.
  REQUIRE(d.ui.assess_robustness());
  for (int k = 0; k < 20000 && d.ui.views_state().running; ++k) d.frame();
  d.ui.wait_for_views();
  views = d.ui.views_state();
  CHECK(views.message.empty());
  CHECK(views.robustness_of == state.best);
  const sim::CompiledArena compiled(*state.arena);
  const control::PfsmFactory best_pfsm(*parse_fsm_config(state.best).pfsm);
  const sim::Assessment direct_assessment =
      sim::assess(compiled, best_pfsm, sim::default_reality_model(), sim::settings_for(compiled.arena()), {10, 10, 1, 2});
  CHECK(views.robustness == sim::robustness_text(direct_assessment));
  MESSAGE(views.robustness);
  CHECK_FALSE(d.ui.show_reward_map(state.events.size(), 1));
  CHECK(d.ui.message().find("has iterations 0 to 1") != std::string::npos);
  // A view that cannot be made says why, in the panel.
  REQUIRE(d.ui.show_reward_map(0, 7));
  d.ui.wait_for_views();
  CHECK(d.ui.views_state().message.find("there is no demonstration 7") != std::string::npos);
  d.frame();
  // Tall enough that the side panel shows the views below the diagram without scrolling.
  const auto tall = [&](render::Canvas& c) { d.ui.frame(c.fonts, ImVec2(c.width, c.height)); };
  d.renderer.render(1280, 2300, tall);
  const render::Image with_views = d.renderer.render(1280, 2300, tall);
  std::ofstream(std::filesystem::temp_directory_path() / "sms-desktop-design-views.png", std::ios::binary) << render::encode_png(with_views);
  // The thesis's protocol, from the panel's "protocol": it keeps no run cache, so no hits.
  request.protocol = design::DemoChoProtocol::Thesis;
  REQUIRE(d.ui.start_design(request));
  for (int k = 0; k < 20000 && d.ui.design_state().running; ++k) d.frame();
  CHECK(d.ui.design_state().status == "finished");
  CHECK(d.ui.design_state().cache_hits == 0);
  CHECK(d.ui.design_state().curve.size() == 2);
  // A method that needs an objective, on an arena without one: refused, said why.
  Arena plain;
  plain.shape = standard_dodecagon();
  Driver e(plain);
  request.method = "chocolate";
  CHECK(!e.ui.start_design(request));
  CHECK(e.ui.message().find("names none") != std::string::npos);
}
