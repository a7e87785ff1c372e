// The off-screen renderer: pixels at known geometry, golden images, bad input, the 16-bit
// index limit, the render thread.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <filesystem>

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/arena/epuck.hpp"
#include "core/arena/presets.hpp"
#include "core/formats/chart_data.hpp"
#include "core/control/fsm_config.hpp"
#include "studio/render/charts/pfsm_diagram.hpp"
#include "studio/render/charts/plot_frame.hpp"
#include "studio/render/charts/pfsm_layout.hpp"
#include "studio/render/offscreen_renderer.hpp"
#include "studio/render/palette.hpp"
#include "studio/render/pictures.hpp"
#include "studio/render/png_codec.hpp"
#include "studio/render/render_thread.hpp"
#include "tests/support/test_paths.hpp"
#include "studio/render/scene/arena_drawing.hpp"
#include "studio/render/fonts.hpp"
#include "studio/render/text_fit.hpp"

using namespace sms;
using namespace sms::render;

namespace {

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Rgba colour_of(ImU32 c) {
  return {static_cast<std::uint8_t>(c & 0xff), static_cast<std::uint8_t>((c >> 8) & 0xff), static_cast<std::uint8_t>((c >> 16) & 0xff), 255};
}

bool close_to(Rgba a, Rgba b, int tolerance = 12) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance && std::abs(a.b - b.b) <= tolerance;
}

// The pixel where draw_arena_picture puts a world point.
Rgba pixel_at(const Image& image, const ViewTransform& view, const Vec2& p) {
  const ImVec2 s = view.to_screen(p);
  return image.at(static_cast<int>(s.x), static_cast<int>(s.y));
}

}  // namespace

TEST_CASE("an AAC snapshot has the image size, patch colours, the wall ring and robots where the geometry says") {
  Arena arena = *make_preset("aac");
  arena.placed_robots = {{Vec2(0.5, -0.2), 90}, {Vec2(-0.7, 0.1), 0}};
  OffscreenRenderer renderer;
  ViewTransform view;
  const Image image = renderer.render(800, 800, [&](Canvas& canvas) {
    view = arena_picture_view(arena, canvas.width, canvas.height, canvas.fonts, true);
    draw_arena_picture(canvas, arena, {arena.mission.name, arena.placed_robots, {}, {}, false});
  });
  REQUIRE(image.width == 800);
  REQUIRE(image.height == 800);
  REQUIRE(image.pixels.size() == 800u * 800u * 4u);
  // The black disc is north (0, 0.6), the white one south (0, -0.6): to scale.
  CHECK(close_to(pixel_at(image, view, Vec2(0, 0.6)), colour_of(palette::kFloorBlack)));
  CHECK(close_to(pixel_at(image, view, Vec2(0.25, 0.6)), colour_of(palette::kFloorBlack)));
  CHECK(close_to(pixel_at(image, view, Vec2(0, -0.6)), colour_of(palette::kFloorWhite)));
  CHECK(close_to(pixel_at(image, view, Vec2(0.4, 0.6)), colour_of(palette::kFloorGray)));  // just outside the 0.3-m radius
  CHECK(close_to(pixel_at(image, view, Vec2(0.8, 0.0)), colour_of(palette::kFloorGray)));
  // The wall ring: the wall centred on +x at the apothem 1.231 m; outside it, the background.
  CHECK(close_to(pixel_at(image, view, Vec2(1.236, 0.0)), colour_of(palette::kWall), 30));
  CHECK(close_to(pixel_at(image, view, Vec2(1.3, 0.0)), colour_of(palette::kBackground)));
  // Robots: their fill colour half-way out on the side away from the heading mark.
  CHECK(close_to(pixel_at(image, view, Vec2(0.5, -0.2 - epuck::kRadius / 2)), colour_of(palette::kRobot), 20));
  CHECK(close_to(pixel_at(image, view, Vec2(-0.7 - epuck::kRadius / 2, 0.1 + 0.01)), colour_of(palette::kRobot), 20));
  // The light south of the arena, at (0, -1.5).
  CHECK(close_to(pixel_at(image, view, Vec2(0, -1.5)), colour_of(palette::kLight), 20));
  // A PNG round trip keeps every pixel.
  std::string error;
  const auto back = decode_png(encode_png(image), error);
  REQUIRE(back);
  CHECK(back->pixels == image.pixels);
}

TEST_CASE("the pictures match their golden images (regenerate with scripts/update-golden.sh)") {
  const std::string root = sms::test::source_dir().string();
  const std::string dir = "/tmp/sms-render-" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  std::ifstream cases(root + "/tests/render/golden_cases.txt");
  std::string line;
  int compared = 0;
  while (std::getline(cases, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto bar = line.find('|');
    const std::string name = line.substr(0, bar), args = line.substr(bar + 1);
    const std::string out = dir + "/" + name + ".png";
    const std::string command = "cd '" + root + "' && '" + sms::test::studio_binary().string() + "' " + args + " -o '" + out + "' > /dev/null";
    INFO(command);
    REQUIRE(std::system(command.c_str()) == 0);
    std::string error;
    const auto made = decode_png(file_text(out), error);
    const auto golden = decode_png(file_text(root + "/tests/data/golden/" + name + ".png"), error);
    REQUIRE_MESSAGE(made, error);
    REQUIRE_MESSAGE(golden, name << ": " << error);
    REQUIRE(made->width == golden->width);
    REQUIRE(made->height == golden->height);
    // llvmpipe is deterministic; the tolerance covers another Mesa's anti-aliasing.
    std::size_t differing = 0;
    for (int y = 0; y < made->height; ++y)
      for (int x = 0; x < made->width; ++x)
        if (!close_to(made->at(x, y), golden->at(x, y), 48)) ++differing;
    const double share = static_cast<double>(differing) / (static_cast<double>(made->width) * made->height);
    INFO(name << ": " << differing << " pixels differ");
    CHECK(share < 0.005);
    ++compared;
  }
  CHECK(compared == 9);
  std::filesystem::remove_all(dir);
}

TEST_CASE("bad input is a clear error, not a crash") {
  OffscreenRenderer renderer;
  const DrawFunction nothing = [](Canvas&) {};
  CHECK_THROWS_WITH_AS(renderer.render(0, 600, nothing), doctest::Contains("16 to 4096"), RenderError);
  CHECK_THROWS_WITH_AS(renderer.render(800, 100000, nothing), doctest::Contains("16 to 4096"), RenderError);
  const Arena aac = *make_preset("aac");
  SnapshotOptions options;
  options.demo = 6;
  CHECK_THROWS_WITH_AS(arena_snapshot(aac, options), doctest::Contains("no demonstration 6"), RenderError);
  CHECK_THROWS_AS(curve_picture({}, "t", "t"), RenderError);
  CHECK_THROWS_AS(curve_picture({{"design 1", {}, {}, {}}}, "t", "t"), RenderError);
  CHECK_THROWS_AS(box_picture({{"demo-cho", {}, {}, {}}}, "scores", "score"), RenderError);
  CHECK_THROWS_AS(pfsm_picture({}, "empty"), RenderError);

  CHECK(read_t_curves("{").error.rfind("not valid JSON: ", 0) == 0);
  CHECK(read_t_curves(R"({"format": "swarm-mission-studio/design", "method": "chocolate"})").error.find("no t-curve") != std::string::npos);
  CHECK(read_t_curves(R"({"format": "swarm-mission-studio/experiment", "designs": []})").error.find("no Demonstration-Cho") != std::string::npos);
  CHECK(read_method_scores(R"({"format": "swarm-mission-studio/experiment", "designs": [{"method": "x"}]})").error == "/designs/0: needs a string \"method\" and a number \"score\"");
  std::string error;
  CHECK(!read_trace_json(R"({"format": "swarm-mission-studio/trace", "start": [[0, 0]], "ticks": []})", error));
  CHECK(error == "/start/0: must be [x, y, heading_deg]");
  // The renderer survives all of this.
  CHECK(renderer.render(32, 32, nothing).width == 32);
}

TEST_CASE("a draw list of more than 65,535 vertices renders (16-bit indices with vertex offsets)") {
  OffscreenRenderer renderer;
  std::size_t vertices = 0;
  const Image image = renderer.render(400, 400, [&](Canvas& canvas) {
    for (int k = 0; k < 6000; ++k) canvas.draw.AddCircleFilled(ImVec2(200, 200), 150.0f - static_cast<float>(k) * 0.02f, IM_COL32(0, 0, 255, 255), 24);
    vertices = static_cast<std::size_t>(canvas.draw.VtxBuffer.Size);
  });
  CHECK(vertices > 65535);
  CHECK(close_to(image.at(200, 200), {0, 0, 255, 255}));
  CHECK(close_to(image.at(5, 5), {255, 255, 255, 255}));
}

TEST_CASE("the render thread serves callers on many threads, each getting its own picture") {
  RenderThread thread;
  const Arena aac = *make_preset("aac");
  std::vector<std::thread> callers;
  std::vector<Image> images(6);
  for (int k = 0; k < 6; ++k)
    callers.emplace_back([&, k] {
      SnapshotOptions options;
      options.demo = k % 2 + 1;
      images[static_cast<std::size_t>(k)] = thread.render(300 + k % 2 * 100, 300, arena_snapshot(aac, options));
    });
  for (auto& c : callers) c.join();
  for (int k = 0; k < 6; ++k) CHECK(images[static_cast<std::size_t>(k)].width == 300 + k % 2 * 100);
  CHECK(images[0].pixels == images[2].pixels);
  CHECK(images[1].pixels == images[3].pixels);
  CHECK(images[0].pixels != images[1].pixels);
  CHECK_THROWS_AS(thread.render(1, 1, [](Canvas&) {}), RenderError);
}

TEST_CASE("PFSM pictures name every state's behaviour and every transition's condition") {
  const auto parsed = parse_fsm_config("--nstates 2 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1");
  REQUIRE(parsed.pfsm);
  CHECK(behaviour_name(parsed.pfsm->states[0].behaviour) == "exploration");
  CHECK(behaviour_parameter(parsed.pfsm->states[0]) == "rwm 50");
  CHECK(condition_name(parsed.pfsm->states[0].transitions[0].condition) == "black floor");
  CHECK(condition_parameters(parsed.pfsm->states[0].transitions[0]) == "p 1");
  OffscreenRenderer renderer;
  const Image image = renderer.render(800, 600, pfsm_picture(*parsed.pfsm, "two states", std::nullopt, {1, 3}));
  // Each state ringed in the colour a playback gives its robots (state K: series(K), web/studio.css).
  ImGuiContext* context = ImGui::CreateContext();
  const Fonts fonts = load_fonts(ImGui::GetIO());
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  const PfsmLayout layout = layout_pfsm(fonts, 800, 600, *parsed.pfsm, "two states", nullptr, {1, 3});
  ImGui::DestroyContext(context);
  REQUIRE(layout.states.size() == 2);
  for (const auto& [state, colour] : {std::pair{0, palette::series(1)}, {1, palette::series(3)}}) {
    const StateLayout& s = layout.states[static_cast<std::size_t>(state)];
    CHECK(close_to(image.at(static_cast<int>(s.centre.x), static_cast<int>(s.centre.y - s.radius + 1.5f)), colour_of(colour), 30));
  }
}

TEST_CASE("a title too long for the picture ends in ... at a character boundary, a short one is kept") {
  ImGuiContext* context = ImGui::CreateContext();
  const Fonts fonts = load_fonts(ImGui::GetIO());
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  const auto width_of = [&](const std::string& s) { return fonts.title->CalcTextSizeA(fonts.title->FontSize, 1e9f, 0, s.c_str()).x; };
  CHECK(fit_text(fonts.title, "AAC", 300) == "AAC");
  const std::string long_name = "AAC -- demonstration 1: tight cluster on the black disc, all twenty robots";
  const std::string cut = fit_text(fonts.title, long_name, 380);
  CHECK(cut.size() < long_name.size());
  CHECK(cut.substr(cut.size() - 3) == "...");
  CHECK(long_name.rfind(cut.substr(0, cut.size() - 3), 0) == 0);
  CHECK(width_of(cut) <= 380);
  std::string accents;
  for (int i = 0; i < 40; ++i) accents += "\xc3\xa9";  // e acute, two bytes each
  const std::string cut_accents = fit_text(fonts.title, accents, 100);
  CHECK((cut_accents.size() - 3) % 2 == 0);  // whole characters only
  CHECK(fit_text(fonts.title, long_name, 1) == "...");
  ImGui::DestroyContext(context);
}

TEST_CASE("a box plot's method names at the panel's width take the lines they need, none cut and none wider than its slot") {
  ImGuiContext* context = ImGui::CreateContext();
  const Fonts fonts = load_fonts(ImGui::GetIO());
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  const auto width_of = [&](const std::string& s) { return fonts.body->CalcTextSizeA(fonts.body->FontSize, 1e9f, 0, s.c_str()).x; };
  // Four methods on a 520-px picture: slots of about 100 px.
  const float slot = 100;
  const std::vector<std::string> methods{"Demonstration-Cho (n=10)", "Demonstration-Cho (thesis) (n=10)", "Objective-Cho (n=10)", "Objective-Evo (n=10)"};
  const AxisLabels labels = axis_labels(fonts, methods, slot);
  CHECK(labels.font == fonts.small);  // the body font would cut "Demonstration-"
  REQUIRE(labels.lines.size() == 4);
  CHECK(labels.lines[1].size() >= 3);
  for (std::size_t k = 0; k < methods.size(); ++k) {
    std::string joined;
    for (const std::string& line : labels.lines[k]) {
      CHECK(labels.font->CalcTextSizeA(labels.font->FontSize, 1e9f, 0, line.c_str()).x <= slot);
      joined += joined.empty() || joined.back() == '-' ? line : " " + line;
    }
    CHECK(joined == methods[k]);
  }
  CHECK(axis_labels(fonts, methods, 400).font == fonts.body);
  // What fitted before is drawn as before: one line, or two at the middle space.
  CHECK(label_lines(fonts.body, "Objective-Cho (n=10)", 400) == std::vector<std::string>{"Objective-Cho (n=10)"});
  CHECK(label_lines(fonts.body, "Objective-Cho (n=10)", width_of("Objective-Cho") + 1) == std::vector<std::string>{"Objective-Cho", "(n=10)"});
  ImGui::DestroyContext(context);
}
