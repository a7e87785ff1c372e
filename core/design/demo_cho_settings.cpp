// Demonstration-Cho's settings: the names of its protocols and ends, each protocol's default
// feature timing, the budget a design may spend and the epsilon it ends at.
#include "core/design/demo_cho_settings.hpp"

#include <cmath>

#include "core/design/demo_cho_features.hpp"
#include "core/design/name_table.hpp"

namespace sms::design {

namespace {

constexpr std::pair<DemoChoProtocol, std::string_view> kProtocolNames[] = {{DemoChoProtocol::Incremental, "incremental"},
                                                                           {DemoChoProtocol::Thesis, "thesis"}};
constexpr std::pair<DemoChoEnd, std::string_view> kEndNames[] = {{DemoChoEnd::Iterations, "iterations"},
                                                                  {DemoChoEnd::Matched, "matched"},
                                                                  {DemoChoEnd::Converged, "converged"},
                                                                  {DemoChoEnd::NoProgress, "no-progress"},
                                                                  {DemoChoEnd::Budget, "budget"},
                                                                  {DemoChoEnd::Stopped, "stopped"}};

}  // namespace

std::string_view demo_cho_protocol_name(DemoChoProtocol protocol) { return name_in(kProtocolNames, protocol); }
std::optional<DemoChoProtocol> demo_cho_protocol_named(std::string_view name) { return value_named(kProtocolNames, name); }
std::vector<std::string> demo_cho_protocol_names() { return names_in(kProtocolNames); }
FeatureTiming default_features_over(DemoChoProtocol protocol, DemonstrationHold hold) {
  if (protocol == DemoChoProtocol::Thesis) return FeatureTiming::End;
  return hold == DemonstrationHold::AtTheEnd ? FeatureTiming::Late : FeatureTiming::Run;
}
std::string_view demo_cho_end_name(DemoChoEnd end) { return name_in(kEndNames, end); }
std::optional<DemoChoEnd> demo_cho_end_named(std::string_view name) { return value_named(kEndNames, name); }

double demonstration_standard_error(const std::vector<Eigen::VectorXd>& demonstrations) {
  const std::size_t m = demonstrations.size();
  if (m < 2) return 0;
  const Eigen::VectorXd mean = mean_features(demonstrations);
  double squares = 0;
  for (const Eigen::VectorXd& d : demonstrations) squares += (d - mean).squaredNorm();
  return std::sqrt(squares / static_cast<double>(m * (m - 1)));
}

long demo_cho_design_budget(const DemoChoSettings& settings) {
  const int first_design = settings.feature_runs + (settings.objective_direction ? settings.evaluation_runs : 0);
  return static_cast<long>(settings.iterations) * settings.budget_per_iteration + first_design;
}

double demo_cho_epsilon(const Arena& arena, const DemoChoSettings& settings) {
  if (settings.protocol != DemoChoProtocol::Incremental) return 0;
  if (settings.epsilon) return *settings.epsilon;
  return demonstration_standard_error(demonstration_features(arena, settings.features));
}

}  // namespace sms::design
