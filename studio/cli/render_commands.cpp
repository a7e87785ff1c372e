#include "studio/cli/render_commands.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include "core/design/demonstration_cho.hpp"
#include "core/design/reward_map.hpp"
#include "core/formats/chart_data.hpp"
#include "core/formats/design_json.hpp"
#include "core/formats/number_text.hpp"
#include "core/control/fsm_config.hpp"
#include "core/control/pfsm_simplify.hpp"
#include "core/exec/pfsm_usage_runs.hpp"
#include "core/sim/placement.hpp"
#include "core/formats/simplified_pfsm_json.hpp"
#include "studio/cli/arena_files.hpp"
#include "studio/cli/commands.hpp"
#include "studio/desktop/builder_ui.hpp"
#include "studio/render/offscreen_renderer.hpp"
#include "studio/render/pictures.hpp"
#include "studio/render/png_codec.hpp"
#include "studio/render/scene/reward_drawing.hpp"

namespace sms::cli {

namespace {

namespace fs = std::filesystem;

struct Size {
  int width = 800, height = 600;
};

void add_size(CLI::App* cmd, Size& size) {
  const auto range = CLI::Range(render::kMinImageSide, render::kMaxImageSide);
  cmd->add_option("--width", size.width, "Image width in pixels")->check(range)->capture_default_str();
  cmd->add_option("--height", size.height, "Image height in pixels")->check(range)->capture_default_str();
}

// Renders and writes the PNG atomically; reports failures as "studio: ...".
void render_to(const fs::path& output, const Size& size, const render::DrawFunction& draw, int& exit_code) {
  std::string png;
  try {
    render::OffscreenRenderer renderer;
    png = render::encode_png(renderer.render(size.width, size.height, draw));
  } catch (const render::RenderError& e) {
    std::cerr << "studio: " << e.what() << "\n";
    exit_code = kExitBadInput;
    return;
  }
  if (write_or_report(output, png, exit_code)) std::cout << "wrote " << output.string() << " (" << size.width << " x " << size.height << ")\n";
}

// A file, or for a directory the experiment.json in it.
std::optional<std::string> read_result(fs::path input, int& exit_code) {
  if (fs::is_directory(input)) input /= "experiment.json";
  std::string error;
  auto text = read_text_file(input, error);
  if (!text) {
    std::cerr << "studio: " << error << "\n";
    exit_code = kExitIo;
  }
  return text;
}

struct ArenaRenderOptions {
  std::string arena, output, trace;
  Size size{800, 800};
  int demo = 0;
  bool ids = false;
};

void render_arena(const ArenaRenderOptions& o, int& exit_code) {
  auto arena = load_or_report(o.arena, exit_code);
  if (!arena) return;
  render::SnapshotOptions options;
  options.demo = o.demo;
  options.robot_ids = o.ids;
  if (!o.trace.empty()) {
    std::string error;
    const auto text = read_text_file(o.trace, error);
    if (!text) {
      std::cerr << "studio: " << error << "\n";
      exit_code = kExitIo;
      return;
    }
    options.trace = read_trace_json(*text, error);
    if (!options.trace) {
      std::cerr << "studio: " << o.trace << ": " << error << "\n";
      exit_code = kExitBadInput;
      return;
    }
  }
  try {
    render_to(o.output, o.size, render::arena_snapshot(*arena, options), exit_code);
  } catch (const render::RenderError& e) {
    std::cerr << "studio: " << o.arena << ": " << e.what() << "\n";
    exit_code = kExitBadInput;
  }
}

struct ChartOptions {
  std::string input, output, fsm_config, title;
  std::string arena;  // render-fsm: simplify the PFSM for this arena first
  std::string usage_arena;  // render-fsm: count the states' and transitions' use in runs there
  int usage_runs = 10;
  std::uint64_t usage_seed = 1;
  bool usage_json = false;
  std::vector<std::string> more;  // render-tplot: further results drawn on the same axes
  std::string x_axis = "iterations";  // render-tplot: iterations or simulations
  Size size;
};

void render_chart(const ChartOptions& o, bool box, int& exit_code) {
  const bool by_simulations = o.x_axis == "simulations";
  SeriesRead read;
  std::vector<std::string> inputs{o.input};
  inputs.insert(inputs.end(), o.more.begin(), o.more.end());
  for (const std::string& input : inputs) {
    const auto text = read_result(input, exit_code);
    if (!text) return;
    SeriesRead one = box ? read_method_scores(*text) : read_t_curves(*text, by_simulations ? TPlotAxis::Simulations : TPlotAxis::Iterations);
    if (!one.error.empty()) {
      std::cerr << "studio: " << input << ": " << one.error << "\n";
      exit_code = kExitBadInput;
      return;
    }
    // Several results on one chart: each curve named by its file (the legend names the protocols).
    if (inputs.size() > 1)
      for (NamedSeries& s : one.series) s.label = fs::path(input).stem().string() + (one.series.size() > 1 ? " " + s.label : "");
    if (read.title.empty()) read.title = one.title;
    read.series.insert(read.series.end(), one.series.begin(), one.series.end());
  }
  try {
    const std::string title = o.title.empty() ? (box ? "Design scores" : "Demonstration-Cho t-plot") + std::string(read.title.empty() ? "" : ": " + read.title)
                                              : o.title;
    render_to(o.output, o.size,
              box ? render::box_picture(read.series, title, "score on the objective")
                  : render::curve_picture(read.series, title, "t (margin)", by_simulations ? "simulations" : "iteration"),
              exit_code);
  } catch (const render::RenderError& e) {
    std::cerr << "studio: " << o.input << ": " << e.what() << "\n";
    exit_code = kExitBadInput;
  }
}

// Without --fsm-config, the best PFSM of a design result given as --usage or --arena.
void take_result_pfsm(ChartOptions& o) {
  for (const std::string& path : {o.usage_arena, o.arena}) {
    if (!o.fsm_config.empty() || path.empty() || path == "-") continue;
    std::string error;
    const auto text = read_text_file(path, error);
    const auto best = text ? best_controller_of(*text) : std::nullopt;
    if (best && best->kind == exec::ControllerKind::Pfsm) o.fsm_config = best->text;
  }
}

void render_fsm(ChartOptions o, int& exit_code) {
  take_result_pfsm(o);
  if (o.fsm_config.empty()) {
    std::cerr << "studio render-fsm: give --fsm-config (or a Demonstration-Cho or Chocolate result as --usage or --arena)\n";
    exit_code = kExitUsage;
    return;
  }
  const auto parsed = parse_fsm_config(o.fsm_config);
  if (parsed.error) {
    std::cerr << "studio: --fsm-config: " << describe(*parsed.error) << "\n";
    exit_code = kExitBadInput;
    return;
  }
  control::PfsmDescription pfsm = *parsed.pfsm;
  std::string title = o.title.empty() ? "PFSM" : o.title;
  std::vector<int> numbers;
  if (!o.arena.empty()) {
    auto arena = load_or_report(o.arena, exit_code);
    if (!arena) return;
    const control::SimplifiedPfsm simplified = control::simplify(pfsm, *arena);
    if (!simplified.removed.empty()) {
      const auto count = [](std::size_t n, const char* what) { return std::to_string(n) + " " + what + (n == 1 ? "" : "s"); };
      title += " (simplified for " + arena->mission.name + ": " + count(pfsm.states.size() - simplified.pfsm.states.size(), "state") + " and " +
               count(static_cast<std::size_t>(transition_count(pfsm) - transition_count(simplified.pfsm)), "transition") + " removed)";
      pfsm = simplified.pfsm;
      numbers = simplified.original_states;
    }
  }
  std::optional<control::PfsmUsage> usage;
  if (!o.usage_arena.empty()) {
    auto arena = load_or_report(o.usage_arena, exit_code);
    if (!arena || !valid_or_report(o.usage_arena, *arena, exit_code)) return;
    try {
      usage = exec::measure_pfsm_usage(*arena, pfsm, o.usage_runs, o.usage_seed);
    } catch (const sim::PlacementError& e) {
      std::cerr << "studio: " << o.usage_arena << ": " << e.what() << "\n";
      exit_code = kExitBadInput;
      return;
    }
    if (o.usage_json) std::cout << write_pfsm_usage_json(pfsm, *usage);
    if (o.title.empty()) title += ", as " + std::to_string(o.usage_runs) + " runs in " + arena->mission.name + " use it";
  }
  if (o.output.empty()) return;
  render_to(o.output, o.size, render::pfsm_picture(pfsm, title, usage, numbers), exit_code);
}

struct RewardOptions {
  std::string input, output, arena;
  int iteration = -1;  // -1: the best design's
  int demo = 1;
  double cell = 0.02;
  Size size{900, 700};
};

// The arena a result ran on: --arena, the one it records, or (a result of version 1) the
// preset of its name when the result's digest is that preset's; nullopt after saying why there
// is none.
std::optional<Arena> result_arena(const RewardOptions& o, const DemoChoFile& file, int& exit_code) {
  if (!o.arena.empty()) return load_or_report(o.arena, exit_code);
  if (file.designed_arena) return file.designed_arena;
  if (auto preset = preset_as_recorded(file.context.arena, file.context.arena_digest)) return preset;
  std::cerr << "studio: " << o.input << ": it ran on the arena '" << file.context.arena
            << "', which is no preset as it was then: give the arena file with --arena\n";
  exit_code = kExitBadInput;
  return std::nullopt;
}

void render_reward(const RewardOptions& o, int& exit_code) {
  const auto text = read_result(o.input, exit_code);
  if (!text) return;
  std::string error;
  const auto file = read_demo_cho_json(*text, error);
  if (!file) {
    std::cerr << "studio: " << o.input << ": " << error << "\n";
    exit_code = kExitBadInput;
    return;
  }
  if (std::any_of(file->retired.begin(), file->retired.end(), [](const design::RetiredSetting& r) { return r.option == "--features"; })) {
    std::cerr << "studio: " << o.input << ": it was made with " << design::describe(file->retired)
              << ", features this studio no longer computes (the studio at commit " << design::kRetiredSettingsCommit << " draws its reward)\n";
    exit_code = kExitBadInput;
    return;
  }
  auto arena = result_arena(o, *file, exit_code);
  if (!arena) return;
  if (o.demo > static_cast<int>(arena->demonstrations.size())) {
    std::cerr << "studio: the arena has " << arena->demonstrations.size() << " demonstration(s); there is no demonstration " << o.demo << "\n";
    exit_code = kExitBadInput;
    return;
  }
  const std::size_t iteration = o.iteration < 0 ? design::best_iteration(file->result.events, file->result.best_design) : static_cast<std::size_t>(o.iteration);
  try {
    const render::RewardPicture picture =
        render::reward_picture(*arena, file->settings.features, file->result.events, iteration, o.demo, arena->mission.name, o.cell);
    const Arena shown = *arena;
    render_to(o.output, o.size, [shown, picture](render::Canvas& canvas) { render::draw_reward_picture(canvas, shown, picture); }, exit_code);
  } catch (const std::invalid_argument& e) {
    std::cerr << "studio: " << o.input << ": " << e.what() << "\n";
    exit_code = kExitBadInput;
  }
}

struct UiOptions {
  std::string arena, output;
  Size size{1280, 800};
  std::string tool = "Select";
};

// The builder's whole window, drawn off-screen: two frames, so that ImGui has laid it out.
void render_ui(const UiOptions& o, int& exit_code) {
  auto arena = load_or_report(o.arena, exit_code);
  if (!arena) return;
  desktop::BuilderUi ui(*arena);
  for (desktop::Tool t : {desktop::Tool::Select, desktop::Tool::Disk, desktop::Tool::Quad, desktop::Tool::SpawnDisk, desktop::Tool::SpawnQuad,
                          desktop::Tool::Obstacle, desktop::Tool::Light, desktop::Tool::Epuck})
    if (o.tool == desktop::tool_name(t)) ui.set_tool(t);
  std::string png;
  try {
    render::OffscreenRenderer renderer;
    const render::DrawFunction draw = [&](render::Canvas& canvas) { ui.frame(canvas.fonts, ImVec2(canvas.width, canvas.height)); };
    renderer.render(o.size.width, o.size.height, draw);
    png = render::encode_png(renderer.render(o.size.width, o.size.height, draw));
  } catch (const render::RenderError& e) {
    std::cerr << "studio: " << e.what() << "\n";
    exit_code = kExitBadInput;
    return;
  }
  if (write_or_report(o.output, png, exit_code)) std::cout << "wrote " << o.output << " (" << o.size.width << " x " << o.size.height << ")\n";
}

}  // namespace

void add_render_commands(CLI::App& app, int& exit_code) {
  auto* ui = app.add_subcommand("render-ui", "Draw the desktop builder's window (Dear ImGui) off-screen as a PNG, with the arena open");
  auto u = std::make_shared<UiOptions>();
  ui->add_option("ARENA", u->arena, "The arena (.json or .argos)")->required();
  ui->add_option("-o,--output", u->output, "The PNG file to write")->required();
  ui->add_option("--tool", u->tool, "The palette tool shown as chosen")
      ->check(CLI::IsMember({"Select", "Disk", "Quad", "SpawnDisk", "SpawnQuad", "Obstacle", "Light", "E-puck"}))
      ->capture_default_str();
  add_size(ui, u->size);
  ui->callback([u, &exit_code] { render_ui(*u, exit_code); });

  auto* arena = app.add_subcommand("render", "Draw an arena (with a demonstration or a run's trace) as a PNG, to scale");
  auto a = std::make_shared<ArenaRenderOptions>();
  arena->add_option("ARENA", a->arena, "The arena (.json or .argos)")->required();
  arena->add_option("-o,--output", a->output, "The PNG file to write")->required();
  add_size(arena, a->size);
  arena->add_option("--demo", a->demo, "Show demonstration K (1 = the first)")->check(CLI::PositiveNumber);
  arena->add_option("--trace", a->trace, "Show a run's trajectories and final poses (a studio simulate --trace file)");
  arena->add_flag("--ids", a->ids, "Number the robots (when they are drawn large enough to read)");
  arena->callback([a, &exit_code] { render_arena(*a, exit_code); });

  auto* tplot = app.add_subcommand("render-tplot", "Draw the t-plot of a Demonstration-Cho result or of an experiment (one curve per design)");
  auto t = std::make_shared<ChartOptions>();
  tplot->add_option("RESULT", t->input, "A design result (studio design -o), an experiment.json or its directory")->required();
  tplot->add_option("MORE", t->more, "More results to draw on the same axes (say --x simulations to compare protocols)");
  tplot->add_option("-o,--output", t->output, "The PNG file to write")->required();
  tplot->add_option("--title", t->title, "The chart's title");
  tplot->add_option("--x", t->x_axis,
                    "What the x axis counts: iterations, or simulations (the runs each iteration had cost by its end: "
                    "protocols compare on one axis)")
      ->check(CLI::IsMember({"iterations", "simulations"}))
      ->capture_default_str();
  add_size(tplot, t->size);
  tplot->callback([t, &exit_code] { render_chart(*t, false, exit_code); });

  auto* box = app.add_subcommand("render-boxplot", "Draw notched box plots of an experiment's design scores per method");
  auto b = std::make_shared<ChartOptions>();
  box->add_option("EXPERIMENT", b->input, "The directory studio experiment wrote (or its experiment.json)")->required();
  box->add_option("-o,--output", b->output, "The PNG file to write")->required();
  box->add_option("--title", b->title, "The chart's title");
  add_size(box, b->size);
  box->callback([b, &exit_code] { render_chart(*b, true, exit_code); });

  auto* reward = app.add_subcommand("render-reward",
                                    "Draw where a Demonstration-Cho iteration's learned reward wants one more robot: over the floor, the mean "
                                    "reward change of moving each demonstration robot there, with the weights per feature group");
  auto r = std::make_shared<RewardOptions>();
  reward->add_option("RESULT", r->input, "A Demonstration-Cho result (studio design --method demo-cho -o)")->required();
  reward->add_option("-o,--output", r->output, "The PNG file to write")->required();
  reward->add_option("--arena", r->arena, "The arena the design ran on (default: the one the result records; for a result of version 1, the preset of its name when it is the same arena)");
  reward->add_option("--iteration", r->iteration, "The iteration whose reward w_i to draw (default: the best design's)")->check(CLI::NonNegativeNumber);
  reward->add_option("--demo", r->demo, "The demonstration whose robots are drawn (1 = the first); a sequence draws the map of its moment")->check(CLI::PositiveNumber)->capture_default_str();
  reward->add_option("--cell", r->cell, "The grid's cell width in metres")->check(CLI::Range(0.005, 0.5))->capture_default_str();
  add_size(reward, r->size);
  reward->callback([r, &exit_code] { render_reward(*r, exit_code); });

  auto* fsm = app.add_subcommand("render-fsm", "Draw an AutoMoDe PFSM: behaviours as circles, conditions as diamonds");
  auto f = std::make_shared<ChartOptions>();
  fsm->add_option("--fsm-config", f->fsm_config,
                  "The PFSM, e.g. \"--nstates 2 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1\" (default: the best "
                  "design of a result given as --usage or --arena)");
  fsm->add_option("-o,--output", f->output, "The PNG file to write (required unless --json)");
  fsm->add_option("--title", f->title, "The picture's title");
  fsm->add_option("--arena", f->arena,
                  "Draw the PFSM simplified for this arena (studio simplify): without the states and transitions that cannot play a part there "
                  "(a design result stands for the arena it records)");
  fsm->add_option("--usage", f->usage_arena,
                  "Run the PFSM in this arena and draw how it is used: a state's fill by its share of the robot-ticks, a transition's width by its firings "
                  "(a design result stands for the arena it records)");
  fsm->add_option("--runs", f->usage_runs, "--usage: runs on seeds SEED ..")->check(CLI::Range(1, 10000))->capture_default_str();
  fsm->add_option("--seed", f->usage_seed, "--usage: the first seed")->capture_default_str();
  fsm->add_flag("--json", f->usage_json, "--usage: print the figures as JSON (states' robot-ticks and shares, transitions' firings)");
  add_size(fsm, f->size);
  fsm->callback([f, &exit_code] {
    if (f->output.empty() && !(f->usage_json && !f->usage_arena.empty())) {
      std::cerr << "studio render-fsm: give -o FILE.png (or --usage ARENA --json for the figures alone)\n";
      exit_code = kExitUsage;
      return;
    }
    render_fsm(*f, exit_code);
  });
}

}  // namespace sms::cli
