#include "studio/server/portfolio_view.hpp"

#include "core/control/pfsm_simplify.hpp"
#include "core/design/portfolio.hpp"

namespace sms::server {

Json portfolio_view(const JobManager::DemoChoView& view, std::size_t size) {
  Json designs = Json::array();
  for (const design::PortfolioPick& pick : design::diverse_designs(view.events, size)) {
    const design::DemoChoEvent& e = view.events[pick.event];
    Json d{{"iteration", e.iteration}, {"t", e.t}, {"distance", pick.distance}, {"fsm_config", e.design}};
    if (const auto simplified = control::simplified_fsm_config(e.design, view.arena)) d["simplified_fsm_config"] = *simplified;
    designs.push_back(std::move(d));
  }
  if (designs.empty())
    throw ApiError(409, "no_features", "the job's iterations record no features to tell its designs apart by (a job older than their record)");
  return {{"size", size}, {"designs", designs}};
}

}  // namespace sms::server
