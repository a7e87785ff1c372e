// The PFSM picture's layout at the sizes the studio shows it: nothing cut off, no label on
// another label, a diamond, a state or a state's header, names inside their circles.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "core/control/fsm_config.hpp"
#include "core/design/chocolate_grammar.hpp"
#include "core/design/parameter_space.hpp"
#include "core/random/rng.hpp"
#include "studio/render/charts/pfsm_layout.hpp"
#include "studio/render/fonts.hpp"

using namespace sms;
using namespace sms::render;

namespace {

struct FontsForTest {
  FontsForTest() : context(ImGui::CreateContext()), fonts(load_fonts(ImGui::GetIO())) {
    unsigned char* pixels = nullptr;
    int width = 0, height = 0;
    ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  }
  ~FontsForTest() { ImGui::DestroyContext(context); }
  ImGuiContext* context;
  Fonts fonts;
};

float width_of(ImFont* font, const std::string& text) { return font->CalcTextSizeA(font->FontSize, 1e9f, 0, text.c_str()).x; }

LayoutBox circle_box(const StateLayout& s) { return {{s.centre.x - s.radius, s.centre.y - s.radius}, {s.centre.x + s.radius, s.centre.y + s.radius}}; }

// Every rule of the layout, for one PFSM at one size.
void check_layout(const FontsForTest& f, const control::PfsmDescription& pfsm, float width, float height, const control::PfsmUsage* usage) {
  const std::string title = "Best design of job 12, simplified for its arena (1 state and 3 transitions fewer), as 10 runs use it";
  const PfsmLayout l = layout_pfsm(f.fonts, width, height, pfsm, title, usage, {});
  const ImVec2 lo(0, 0), hi(width, height);
  for (const std::string& line : l.title_lines) CHECK(width_of(f.fonts.title, line) <= width - 24);
  for (const std::string& line : l.footer_lines) CHECK(width_of(f.fonts.small, line) <= width - 24);
  const float drawing_bottom = l.footer_top;
  std::vector<LayoutBox> solid;
  for (const StateLayout& s : l.states) {
    CHECK(circle_box(s).inside(lo, ImVec2(width, drawing_bottom)));
    CHECK(s.header_box.inside(lo, ImVec2(width, drawing_bottom)));
    for (const std::string& part : s.name) CHECK(width_of(s.name_font, part) <= 2 * s.radius);
    solid.push_back(circle_box(s));
    solid.push_back(s.header_box);
  }
  for (std::size_t a = 0; a < l.states.size(); ++a)
    for (std::size_t b = a + 1; b < l.states.size(); ++b) {
      CHECK_FALSE(circle_box(l.states[a]).overlaps(circle_box(l.states[b])));
      CHECK_FALSE(l.states[a].header_box.overlaps(l.states[b].header_box));
    }
  const float d = l.diamond;
  for (const TransitionLayout& t : l.transitions) solid.push_back({{t.diamond.x - d, t.diamond.y - d}, {t.diamond.x + d, t.diamond.y + d}});
  std::vector<LayoutBox> labels;
  for (const TransitionLayout& t : l.transitions) {
    if (t.note > 0) continue;  // its text is under the picture
    CHECK(t.label_box.inside(lo, ImVec2(width, drawing_bottom)));
    for (const LayoutBox& s : solid) CHECK_FALSE(t.label_box.overlaps(s));
    for (const LayoutBox& other : labels) CHECK_FALSE(t.label_box.overlaps(other));
    labels.push_back(t.label_box);
  }
}

}  // namespace

TEST_CASE("PFSM pictures at the panel's sizes and the command line's keep every label clear and nothing cut off") {
  const FontsForTest fonts;
  Rng rng(2026);
  int checked = 0;
  for (int k = 0; k < 40; ++k) {
    const std::string text = design::to_fsm_config(design::uniform_configuration(design::chocolate_space(), rng));
    const auto parsed = parse_fsm_config(text);
    REQUIRE(parsed.pfsm);
    control::PfsmUsage usage(*parsed.pfsm);
    usage.runs = 10;
    for (std::size_t s = 0; s < parsed.pfsm->states.size(); ++s)
      for (int tick = 0; tick < 100; ++tick) usage.add_tick(static_cast<int>(s), tick % 3 == 0 && !parsed.pfsm->states[s].transitions.empty() ? 0 : -1);
    for (const auto& [w, h] : {std::pair{520.0f, 520.0f}, {800.0f, 600.0f}, {1040.0f, 1040.0f}}) {
      INFO(text, " at ", w, " x ", h);
      check_layout(fonts, *parsed.pfsm, w, h, &usage);
      check_layout(fonts, *parsed.pfsm, w, h, nullptr);
      ++checked;
    }
  }
  CHECK(checked == 120);
}

TEST_CASE("a long title wraps onto a second line instead of being cut, and a state keeps the number it has in runs") {
  const FontsForTest fonts;
  const auto parsed = parse_fsm_config("--nstates 2 --s0 3 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0.5 --s1 0 --rwm1 50");
  REQUIRE(parsed.pfsm);
  const PfsmLayout l = layout_pfsm(fonts.fonts, 520, 520, *parsed.pfsm, "Best design of job 12, simplified for its arena (1 state and 3 transitions fewer)",
                                   nullptr, {0, 2});
  REQUIRE(l.title_lines.size() == 2);
  CHECK(l.title_lines[1].find("...") == std::string::npos);
  CHECK(l.states[1].header == "S2");
  // "anti-phototaxis" breaks after its hyphen where it would not fit on one line.
  CHECK((l.states[0].name.size() == 1 || l.states[0].name == std::vector<std::string>{"anti-", "phototaxis"}));
}
