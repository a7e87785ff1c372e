// The desktop builder's Design panel (builder_ui.hpp): a design started on a worker thread,
// its live t-curve, the best PFSM as designed, simplified or as runs use it, and the learned
// reward over the floor.
#include "studio/desktop/builder_ui.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/control/fsm_config.hpp"
#include "core/control/pfsm_simplify.hpp"
#include "studio/render/charts/pfsm_diagram.hpp"
#include "studio/render/palette.hpp"
#include "studio/render/scene/arena_drawing.hpp"
#include "studio/render/scene/reward_drawing.hpp"

namespace sms::desktop {

bool BuilderUi::start_design(const DesignRequest& request) {
  std::string error;
  if (!design_.start(arena_, request, error)) {
    message_ = "design not started: " + error;
    return false;
  }
  message_ = "design started";
  return true;
}

void BuilderUi::design_panel() {
  if (!ImGui::CollapsingHeader("Design", ImGuiTreeNodeFlags_DefaultOpen)) return;
  static const char* const methods[] = {"demo-cho", "chocolate", "evostick"};
  static const char* const titles[] = {"Demonstration-Cho", "Objective-Cho", "Objective-Evo"};
  int method = 0;
  for (int k = 0; k < 3; ++k) if (request_.method == methods[k]) method = k;
  if (ImGui::Combo("method", &method, titles, 3)) request_.method = methods[method];
  ImGui::InputInt("budget", &request_.budget, 100, 1000);
  request_.budget = std::clamp(request_.budget, 10, 10'000'000);
  if (request_.method == "demo-cho") {
    ImGui::InputInt("iterations", &request_.iterations);
    request_.iterations = std::clamp(request_.iterations, 1, 10000);
    static const char* const protocols[] = {"incremental", "thesis"};
    int protocol = request_.protocol == design::DemoChoProtocol::Thesis ? 1 : 0;
    if (ImGui::Combo("protocol", &protocol, protocols, 2))
      request_.protocol = protocol == 1 ? design::DemoChoProtocol::Thesis : design::DemoChoProtocol::Incremental;
  }
  if (request_.method != "evostick") {
    static const char* const tests[] = {"F-race (Friedman)", "t-test", "t-test, Bonferroni", "t-test, Holm"};
    static const design::RaceTest kinds[] = {design::RaceTest::Friedman, design::RaceTest::TTest, design::RaceTest::TTestBonferroni,
                                             design::RaceTest::TTestHolm};
    int test = 0;
    for (int k = 0; k < 4; ++k) if (request_.race_test == kinds[k]) test = k;
    if (ImGui::Combo("race test", &test, tests, 4)) request_.race_test = kinds[test];
  }
  int seed = static_cast<int>(request_.seed);
  if (ImGui::InputInt("seed", &seed)) request_.seed = static_cast<std::uint64_t>(std::max(0, seed));
  ImGui::Checkbox("robust to the reality gap", &request_.robust);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("every run of the design in a pseudo-reality (docs/reality.md)");
  const DesignRunner::Snapshot state = design_.snapshot();
  if (state.running) {
    if (ImGui::Button("Cancel")) design_.cancel();
  } else if (ImGui::Button("Start")) {
    start_design(request_);
  }
  ImGui::SameLine();
  const float done = state.status == "finished" ? 1.0f : state.planned ? static_cast<float>(state.used) / static_cast<float>(state.planned) : 0.0f;
  ImGui::ProgressBar(done, ImVec2(-1, 0),
                     state.status.empty() ? "no design yet" : state.status.c_str());
  if (!state.curve.empty()) design_curve(state);
  if (state.best.empty()) return;
  ImGui::TextWrapped("best: %s", state.best.c_str());
  if (!fonts_) return;
  std::string title;
  std::vector<int> numbers;
  const auto pfsm = shown_pfsm(state, &title, &numbers);
  if (!pfsm) return;
  const DesignViews::Snapshot views = views_.snapshot();
  const control::PfsmUsage* usage = views.usage && views.usage_of == write_fsm_config(*pfsm) ? &*views.usage : nullptr;
  if (usage) title += ", as " + std::to_string(usage->runs) + " runs used it";
  // The PFSM diagram of the picture renderer, drawn into this window.
  const float width = ImGui::GetContentRegionAvail().x;
  draw_here(ImGui::GetCursorScreenPos(), width, width * 0.75f,
            [&](render::Canvas& canvas) { render::draw_pfsm_diagram(canvas, *pfsm, title, usage, numbers); });
  if (!state.running) design_views(state, views);
}

// The best PFSM as the panel shows it: simplified for the arena it was designed in (what can
// play a part there) unless the design as raced is asked for; nullopt for EvoStick weights.
std::optional<control::PfsmDescription> BuilderUi::shown_pfsm(const DesignRunner::Snapshot& state, std::string* title, std::vector<int>* numbers) {
  const auto parsed = parse_fsm_config(state.best);
  if (!parsed.pfsm) return std::nullopt;
  control::PfsmDescription pfsm = *parsed.pfsm;
  if (title) *title = "best design";
  const control::SimplifiedPfsm simplified = control::simplify(pfsm, state.arena ? *state.arena : arena_);
  if (simplified.removed.empty()) return pfsm;
  if (title) ImGui::Checkbox("as designed (not simplified for the arena)", &show_designed_pfsm_);
  if (show_designed_pfsm_) return pfsm;
  if (numbers) *numbers = simplified.original_states;
  if (title)
    *title += ", simplified for the arena (" + std::to_string(pfsm.states.size() - simplified.pfsm.states.size()) + " states and " +
              std::to_string(control::transition_count(pfsm) - control::transition_count(simplified.pfsm)) + " transitions fewer)";
  return simplified.pfsm;
}

// The views that take seconds: how runs use the PFSM shown, and Demonstration-Cho's reward map.
void BuilderUi::design_views(const DesignRunner::Snapshot& state, const DesignViews::Snapshot& views) {
  ImGui::SetNextItemWidth(120);
  ImGui::InputInt("runs##usage", &usage_runs_);
  usage_runs_ = std::clamp(usage_runs_, 1, 1000);
  ImGui::SameLine();
  if (ImGui::Button("Measure state usage")) measure_usage(usage_runs_);
  ImGui::SameLine();
  if (ImGui::Button("Assess robustness")) assess_robustness();
  if (!views.robustness.empty() && views.robustness_of == state.best) ImGui::TextWrapped("%s", views.robustness.c_str());
  if (!state.events.empty()) {
    ImGui::Checkbox("the best design's iteration", &reward_at_best_);
    if (!reward_at_best_) {
      reward_iteration_ = std::clamp(reward_iteration_, 0, static_cast<int>(state.events.size()) - 1);
      ImGui::SliderInt("iteration##reward", &reward_iteration_, 0, static_cast<int>(state.events.size()) - 1);
    }
    const int demos = state.arena ? static_cast<int>(state.arena->demonstrations.size()) : 1;
    if (demos > 1) ImGui::SliderInt("demonstration##reward", &reward_demo_, 1, demos);
    reward_demo_ = std::clamp(reward_demo_, 1, std::max(1, demos));
    if (ImGui::Button("Draw reward map")) show_reward_map(reward_at_best_ ? std::nullopt : std::optional<std::size_t>(reward_iteration_), reward_demo_);
  }
  if (!views.message.empty()) ImGui::TextWrapped("%s%s", views.message.c_str(), views.running ? " ..." : "");
  if (!views.reward || !views.reward_arena) return;
  ImGui::Checkbox("over the arena", &reward_on_arena_);
  if (reward_on_arena_ && !(*views.reward_arena == arena_)) ImGui::TextWrapped("(not drawn there: the arena has changed since the design)");
  const float width = ImGui::GetContentRegionAvail().x;
  draw_here(ImGui::GetCursorScreenPos(), width, width * 0.75f,
            [&](render::Canvas& canvas) { render::draw_reward_picture(canvas, *views.reward_arena, *views.reward); });
}

// The reward map over the arena being edited, while it is still the arena the design learned in.
void BuilderUi::reward_overlay(ImDrawList& draw) {
  if (!reward_on_arena_ || !fonts_) return;
  const DesignViews::Snapshot views = views_.snapshot();
  if (views.reward && views.reward_arena && *views.reward_arena == arena_) render::draw_reward_overlay(draw, *fonts_, arena_, *views.reward, view_);
}

bool BuilderUi::measure_usage(int runs) {
  const DesignRunner::Snapshot state = design_.snapshot();
  const auto pfsm = state.running || !state.arena ? std::nullopt : shown_pfsm(state, nullptr);
  if (!pfsm) {
    message_ = "no finished PFSM design to measure";
    return false;
  }
  if (!views_.start_usage({state.arena, *pfsm, write_fsm_config(*pfsm), runs, 1})) {
    message_ = "a view is being computed: wait for it";
    return false;
  }
  return true;
}

bool BuilderUi::assess_robustness() {
  const DesignRunner::Snapshot state = design_.snapshot();
  if (state.running || !state.arena || state.best.empty()) {
    message_ = "no finished design to assess";
    return false;
  }
  const bool weights = state.best.rfind("--", 0) != 0;  // a PFSM's text starts with --nstates
  if (!views_.start_robustness({state.arena, state.best, weights})) {
    message_ = "a view is being computed: wait for it";
    return false;
  }
  return true;
}

bool BuilderUi::show_reward_map(std::optional<std::size_t> iteration, int demo) {
  const DesignRunner::Snapshot state = design_.snapshot();
  if (state.running || state.events.empty() || !state.arena) {
    message_ = "no finished Demonstration-Cho design to draw the reward of";
    return false;
  }
  const std::size_t at = iteration.value_or(design::best_iteration(state.events, state.best));
  if (at >= state.events.size()) {
    message_ = "the design has iterations 0 to " + std::to_string(state.events.size() - 1);
    return false;
  }
  if (!views_.start_reward({state.arena, state.features, state.events, at, demo})) {
    message_ = "a view is being computed: wait for it";
    return false;
  }
  return true;
}

// The t-plot (or the best score) as it grows, over iterations or over simulations: there as a
// step curve sampled evenly between 0 and the runs used, since t changes only when an
// iteration ends.
void BuilderUi::design_curve(const DesignRunner::Snapshot& state) {
  static const char* const axes[] = {"iterations", "simulations"};
  ImGui::Combo("t-plot over", &curve_axis_, axes, 2);
  if (state.evaluations > 0 && state.cache_hits > 0)
    ImGui::Text("%d of %d evaluations from the run cache", state.cache_hits, state.evaluations);
  std::vector<float> values = state.curve;
  std::string label = request_.method == "demo-cho" ? "t per iteration" : "best estimated score";
  if (curve_axis_ == 1 && state.simulations.size() == state.curve.size() && state.simulations.back() > 0) {
    const double last = state.simulations.back();
    values.assign(200, state.curve.front());
    std::size_t j = 0;
    for (std::size_t k = 0; k < values.size(); ++k) {
      const double x = last * static_cast<double>(k) / static_cast<double>(values.size() - 1);
      while (j + 1 < state.simulations.size() && state.simulations[j + 1] <= x) ++j;
      values[k] = state.curve[j];
    }
    label = (request_.method == "demo-cho" ? "t over 0 .. " : "score over 0 .. ") + std::to_string(static_cast<long long>(last)) + " runs";
  }
  // From zero, so that a flat curve still shows as a line.
  const float top = *std::max_element(values.begin(), values.end());
  ImGui::PlotLines("##curve", values.data(), static_cast<int>(values.size()), 0, label.c_str(), std::min(0.0f, top),
                   top > 0 ? top * 1.1f : 1.0f, ImVec2(ImGui::GetContentRegionAvail().x, 90));
}

// Draws with the picture renderer (which draws from (0, 0)) at `at` in this window, and keeps the place.
void BuilderUi::draw_here(ImVec2 at, float width, float height, const std::function<void(render::Canvas&)>& draw_picture) {
  ImDrawList& draw = *ImGui::GetWindowDrawList();
  const int first = draw.VtxBuffer.Size;
  render::Canvas canvas{draw, *fonts_, width, height};
  draw_picture(canvas);
  for (int k = first; k < draw.VtxBuffer.Size; ++k) draw.VtxBuffer[k].pos = ImVec2(draw.VtxBuffer[k].pos.x + at.x, draw.VtxBuffer[k].pos.y + at.y);
  ImGui::Dummy(ImVec2(width, height));
}

}  // namespace sms::desktop
