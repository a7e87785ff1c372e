#include "studio/cli/experiment_assessment.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <thread>

#include <unistd.h>

#include "core/exec/controller_text.hpp"
#include "core/formats/chart_data.hpp"
#include "core/formats/experiment_assessment_json.hpp"
#include "core/formats/number_text.hpp"
#include "core/formats/reality_model_json.hpp"
#include "core/formats/text_digest.hpp"
#include "core/sim/compiled_arena.hpp"
#include "core/stats/summary.hpp"
#include "studio/cli/arena_files.hpp"
#include "studio/cli/commands.hpp"
#include "studio/cli/reality_model_file.hpp"
#include "studio/render/offscreen_renderer.hpp"
#include "studio/render/pictures.hpp"
#include "studio/render/png_codec.hpp"

namespace sms::cli {

namespace fs = std::filesystem;

namespace {

// Per method: the medians of its designs' pooled runs in the design model and in pseudo-reality.
void print_table(const ExperimentAssessment& e) {
  std::vector<std::string> order;
  std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> pooled;
  for (const DesignAssessment& d : e.designs) {
    if (!pooled.count(d.method)) order.push_back(d.method);
    auto& [design_model, pseudo] = pooled[d.method];
    design_model.insert(design_model.end(), d.assessment.design.begin(), d.assessment.design.end());
    const auto all = d.assessment.pseudo_pooled();
    pseudo.insert(pseudo.end(), all.begin(), all.end());
  }
  std::cout << "method\tdesigns\tdesign model median\tpseudo-reality median\tdrop\n";
  for (const std::string& method : order) {
    const auto& [design_model, pseudo] = pooled[method];
    const double dm = stats::summarise(design_model).median, pm = stats::summarise(pseudo).median;
    const auto designs = std::count_if(e.designs.begin(), e.designs.end(), [&](const DesignAssessment& d) { return d.method == method; });
    std::cout << design::method_title(method) << "\t" << designs << "\t" << format_rounded(dm, 2) << "\t" << format_rounded(pm, 2) << "\t"
              << format_rounded(dm - pm, 2) << (dm != 0 ? " (" + format_rounded(100 * (dm - pm) / std::abs(dm), 1) + "%)" : std::string())
              << "\n";
  }
}

bool draw(const std::string& assessment_json, const fs::path& png, int& exit_code) {
  const SeriesRead read = read_method_scores(assessment_json);
  try {
    render::OffscreenRenderer renderer;
    const std::string bytes = render::encode_png(renderer.render(
        960, 540, render::box_picture(read.series, "Design scores: " + read.title, "score on the objective")));
    return write_or_report(png.string(), bytes, exit_code);
  } catch (const render::RenderError& e) {
    std::cerr << "studio: " << png.string() << ": " << e.what() << "\n";
    exit_code = kExitFailure;
    return false;
  }
}

}  // namespace

bool assess_experiment(const ExperimentAssessOptions& o, const Arena& arena, const design::ExperimentResult& result,
                       const std::string& dir, int& exit_code) {
  const auto model = load_reality_model_or_report(o.reality_model, arena, exit_code);
  if (!model) return false;
  ExperimentAssessment e{arena.mission.name, arena.mission.objective, o.realities, o.runs, o.seed,
                         text_digest(write_reality_model_json(*model)), {}};
  const sim::CompiledArena compiled(arena);
  const sim::AssessmentSettings settings{o.realities, o.runs, o.seed,
                                         o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))};
  const bool on_terminal = isatty(STDERR_FILENO) != 0;
  for (std::size_t k = 0; k < result.designs.size(); ++k) {
    const design::DesignOutcome& d = result.designs[k];
    if (on_terminal)
      std::cerr << "\rassessing design " << k + 1 << " of " << result.designs.size() << " in " << o.realities << " pseudo-realities"
                << std::flush;
    const auto parsed = exec::parse_controller(d.method == "evostick" ? exec::ControllerKind::Evostick : exec::ControllerKind::Pfsm, d.controller);
    if (!parsed.factory) {
      std::cerr << "\nstudio: " << dir << ": " << d.method << " design " << d.design << ": " << parsed.error << "\n";
      exit_code = kExitBadInput;
      return false;
    }
    try {
      e.designs.push_back({d.method, d.design, sim::assess(compiled, *parsed.factory, *model, sim::settings_for(arena), settings)});
    } catch (const sim::PlacementError& error) {
      std::cerr << "\nstudio: " << arena.mission.name << ": " << error.what() << "\n";
      exit_code = kExitBadInput;
      return false;
    }
  }
  if (on_terminal) std::cerr << "\n";
  const std::string text = write_experiment_assessment_json(e);
  const fs::path folder(dir);
  if (!write_or_report((folder / "assessment.json").string(), text, exit_code) || !draw(text, folder / "boxplot-reality.png", exit_code))
    return false;
  print_table(e);
  std::cout << "wrote assessment.json and boxplot-reality.png to " << dir << " (" << o.realities << " pseudo-realities x " << o.runs
            << " runs, and " << o.runs << " in the design model, seeds " << o.seed << " on)\n";
  return true;
}

}  // namespace sms::cli
