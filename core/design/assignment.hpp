#pragma once
// Minimum-cost perfect assignment on a square cost matrix (the Hungarian method, O(n^3)), for
// the Hungarian distance features of thesis eq. 6.1.
#include <vector>

namespace sms::design {

// cost[i][j]: cost of giving row i column j. Returns, for every row, its column.
std::vector<int> min_cost_assignment(const std::vector<std::vector<double>>& cost);

}  // namespace sms::design
