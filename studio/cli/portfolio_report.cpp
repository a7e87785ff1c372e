#include "studio/cli/portfolio_report.hpp"

#include <algorithm>
#include <iostream>
#include <thread>

#include "core/arena/moments.hpp"
#include "core/control/fsm_config.hpp"
#include "core/control/pfsm.hpp"
#include "core/design/portfolio.hpp"
#include "core/formats/number_text.hpp"
#include "core/formats/reality_model_json.hpp"
#include "core/missions/objective.hpp"
#include "core/sim/assessment.hpp"
#include "studio/cli/commands.hpp"

namespace sms::cli {

std::optional<std::vector<PortfolioEntry>> report_portfolio(const design::DemoChoResult& result, const Arena& designed,
                                                            const PortfolioSettings& o, const std::string& what, std::ostream& out,
                                                            int& exit_code) {
  const auto picks = design::diverse_designs(result.events, static_cast<std::size_t>(o.size));
  if (picks.empty()) {
    std::cerr << "studio: " << what << ": no iteration records its features (a result older than the features' record)\n";
    exit_code = kExitBadInput;
    return std::nullopt;
  }
  Arena arena = designed;
  drop_moments(arena);
  const sim::CompiledArena compiled(arena);
  const sim::RealityModel model = reality_model_of(arena);
  const bool scored = missions::make_objective(arena.mission.objective, compiled.arena()).objective != nullptr;
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  out << "design\titeration\tt\tdistance\t" << (scored ? "design_model_median\tpseudo_reality_median\tdrop\t" : "") << "controller\n";
  // Two different bests: a design that scores nothing loses nothing, so the least drop alone
  // would name it; the best in pseudo-reality is the one to take to real robots.
  double least_drop = 0, best_pseudo = 0;
  std::size_t least_dropping = 0, best_in_pseudo = 0;
  std::vector<PortfolioEntry> entries;
  for (std::size_t k = 0; k < picks.size(); ++k) {
    const design::DemoChoEvent& e = result.events[picks[k].event];
    PortfolioEntry entry{e.iteration, e.t, picks[k].distance, e.design};
    out << k + 1 << "\t" << e.iteration << "\t" << format_rounded(e.t, 4) << "\t" << format_rounded(picks[k].distance, 4) << "\t";
    if (scored) {
      const control::PfsmFactory controllers(*parse_fsm_config(e.design).pfsm);
      try {
        const sim::Assessment a = sim::assess(compiled, controllers, model, sim::settings_for(compiled.arena()),
                                              {o.realities, o.runs, o.seed, threads});
        out << format_rounded(a.design_median(), 2) << "\t" << format_rounded(a.pseudo_median(), 2) << "\t" << format_rounded(a.drop(), 2) << "\t";
        entry.design_model_median = a.design_median();
        entry.pseudo_reality_median = a.pseudo_median();
        if (k == 0 || a.drop() < least_drop) least_drop = a.drop(), least_dropping = k;
        if (k == 0 || a.pseudo_median() > best_pseudo) best_pseudo = a.pseudo_median(), best_in_pseudo = k;
      } catch (const sim::PlacementError& p) {
        std::cerr << "studio: " << what << ": " << p.what() << "\n";
        exit_code = kExitBadInput;
        return std::nullopt;
      }
    }
    out << e.design << std::endl;
    entries.push_back(std::move(entry));
  }
  if (scored)
    out << "the best in pseudo-reality: design " << best_in_pseudo + 1 << " (median " << format_rounded(best_pseudo, 2)
        << "); the least drop: design " << least_dropping + 1 << " (" << format_rounded(least_drop, 2) << "); " << o.realities
        << " pseudo-realities x " << o.runs << " runs, "
        << (arena.reality_model_json.empty() ? "the default reality model" : "the arena's reality model") << "\n";
  return entries;
}

}  // namespace sms::cli
