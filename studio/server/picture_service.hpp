#pragma once
// The server's pictures as PNG: an arena snapshot, a job's t-plot (or score curve), its best
// PFSM and reward map, an experiment job's box plots, all drawn on the one render thread.
#include <cstdint>
#include <string>

#include "studio/render/render_thread.hpp"
#include "studio/server/arena_service.hpp"
#include "studio/server/job_manager.hpp"

namespace sms::server {

struct PictureSize {
  int width = 800, height = 800;
};

class PictureService {
 public:
  PictureService(ArenaService& arenas, JobManager& jobs, render::RenderThread& renders) : arenas_(arenas), jobs_(jobs), renders_(renders) {}

  // demo: 1-based demonstration (0: the hand-placed robots); revision 0: the current one.
  std::string arena_snapshot(std::int64_t id, std::int64_t revision, const PictureSize& size, int demo, bool ids);
  // by_simulations: x is the runs the design had used by each point, not the iteration. An
  // experiment's: one curve per Demonstration-Cho design, as render-tplot draws its experiment.json.
  std::string job_tplot(std::int64_t id, const PictureSize& size, bool by_simulations = false);
  // An experiment job's notched box plots of its designs' scores per method (render-boxplot's).
  std::string job_boxplot(std::int64_t id, const PictureSize& size);
  // simplify: the PFSM as studio simplify leaves it for the job's arena; usage_runs > 0: filled
  // by how that many runs there use its states and transitions (render-fsm --usage).
  std::string job_fsm(std::int64_t id, const PictureSize& size, bool simplify = false, int usage_runs = 0);
  // A Demonstration-Cho job's learned reward after `iteration` (-1: its best design's) over the
  // floor, with demonstration `demo`'s robots (1-based).
  std::string job_reward(std::int64_t id, const PictureSize& size, int iteration, int demo);

 private:
  std::string png(const PictureSize& size, render::DrawFunction draw);

  ArenaService& arenas_;
  JobManager& jobs_;
  render::RenderThread& renders_;
};

}  // namespace sms::server
