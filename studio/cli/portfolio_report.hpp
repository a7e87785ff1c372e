#pragma once
// A Demonstration-Cho design's portfolio as studio portfolio and design --portfolio report it:
// a line per design (iteration, t, distance, and on an arena with an objective its medians in
// the design model and in pseudo-reality), then the best in pseudo-reality and the least drop.
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "core/arena/arena.hpp"
#include "core/design/demo_cho_result.hpp"
#include "core/formats/design_json.hpp"

namespace sms::cli {

struct PortfolioSettings {
  int size = 3, realities = 10, runs = 10;
  std::uint64_t seed = 1;
};

// The designs, printed to `out`; nullopt after saying why on stderr (`what`: the file or arena
// named in messages) and setting exit_code.
std::optional<std::vector<PortfolioEntry>> report_portfolio(const design::DemoChoResult& result, const Arena& arena,
                                                            const PortfolioSettings& settings, const std::string& what,
                                                            std::ostream& out, int& exit_code);

}  // namespace sms::cli
