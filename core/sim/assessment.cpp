#include "core/sim/assessment.hpp"

#include <algorithm>
#include <cmath>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "core/missions/objective.hpp"

namespace sms::sim {

namespace {

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// Runs every (reality, run) pair on `threads` threads; each result lands in its own slot, so
// the outcome does not depend on the thread count.
void run_all(const CompiledArena& arena, const control::ControllerFactory& controllers, const RunSettings& settings,
             const std::vector<const RunReality*>& realities, const AssessmentSettings& a, std::vector<std::vector<double>>& scores) {
  const int runs = a.runs;
  const std::uint64_t seed = a.seed;
  scores.assign(realities.size(), std::vector<double>(static_cast<std::size_t>(runs)));
  const std::size_t jobs = realities.size() * static_cast<std::size_t>(runs);
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto work = [&] {
    auto objective = missions::make_objective(arena.arena().mission.objective, arena.arena());
    for (std::size_t job; (job = next++) < jobs;) {
      if (a.stop && a.stop->load()) {
        next = jobs;
        break;
      }
      const std::size_t r = job / static_cast<std::size_t>(runs), k = job % static_cast<std::size_t>(runs);
      RunSettings s = settings;
      s.reality = realities[r];
      try {
        const RunResult result = run(arena, controllers, objective.objective.get(), seed + k, s);
        scores[r][k] = result.score ? result.score->score : 0;
        const int finished = ++done;
        if (a.on_run) a.on_run(finished, static_cast<int>(jobs));
      } catch (...) {
        const std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = jobs;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, a.threads); ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (a.stop && a.stop->load()) throw AssessmentStopped();
}

}  // namespace

std::vector<double> Assessment::pseudo_pooled() const {
  std::vector<double> all;
  for (const PseudoRealityScores& p : pseudo) all.insert(all.end(), p.scores.begin(), p.scores.end());
  return all;
}

double Assessment::design_median() const { return median_of(design); }
double Assessment::pseudo_median() const { return median_of(pseudo_pooled()); }

namespace {

// 11741 -> "11,741", as the browser's panel writes counts.
std::string grouped(double v) {
  const long long n = std::llround(v);
  std::string digits = std::to_string(n < 0 ? -n : n), out;
  for (std::size_t k = 0; k < digits.size(); ++k) {
    if (k > 0 && (digits.size() - k) % 3 == 0) out += ',';
    out += digits[k];
  }
  return (n < 0 ? "-" : "") + out;
}

}  // namespace

std::string robustness_text(const Assessment& a) {
  const double design = a.design_median(), drop = a.drop();
  const std::string share = design != 0 ? " " + std::to_string(std::llround(100 * std::abs(drop) / std::abs(design))) + "%" : " " + grouped(std::abs(drop));
  const std::string verdict = drop > 0 ? "may lose" + share + " on real robots" : drop < 0 ? "gained" + share + " in pseudo-reality" : "lost nothing in pseudo-reality";
  return verdict + ": median " + grouped(a.pseudo_median()) + " in " + std::to_string(a.pseudo.size()) + " pseudo-realities against " +
         grouped(design) + " in the design model (" + std::to_string(a.design.size()) + " runs each)";
}

Assessment assess(const CompiledArena& arena, const control::ControllerFactory& controllers, const RealityModel& model,
                  const RunSettings& settings, const AssessmentSettings& a) {
  Assessment out;
  for (int k = 0; k < a.realities; ++k) out.pseudo.push_back({draw_pseudo_reality(model, a.seed, k, settings.robots), {}});
  std::vector<const RunReality*> realities{nullptr};  // the design model first
  for (const PseudoRealityScores& p : out.pseudo) realities.push_back(&p.reality);
  std::vector<std::vector<double>> scores;
  run_all(arena, controllers, settings, realities, a, scores);
  out.design = std::move(scores[0]);
  for (std::size_t r = 0; r < out.pseudo.size(); ++r) out.pseudo[r].scores = std::move(scores[r + 1]);
  return out;
}

}  // namespace sms::sim
