#include "core/design/assignment.hpp"

#include <limits>
#include <stdexcept>

namespace sms::design {

// Shortest augmenting paths with row and column potentials: each row is added in turn and
// matched along the cheapest alternating path in the reduced costs, which stay non-negative.
std::vector<int> min_cost_assignment(const std::vector<std::vector<double>>& cost) {
  const int n = static_cast<int>(cost.size());
  for (const auto& row : cost)
    if (static_cast<int>(row.size()) != n) throw std::invalid_argument("the assignment's cost matrix must be square");
  const double infinity = std::numeric_limits<double>::infinity();
  // 1-based with a virtual column 0, which holds the row being added.
  std::vector<double> row_potential(static_cast<std::size_t>(n) + 1, 0), column_potential(static_cast<std::size_t>(n) + 1, 0);
  std::vector<int> row_of_column(static_cast<std::size_t>(n) + 1, 0), previous(static_cast<std::size_t>(n) + 1, 0);
  for (int row = 1; row <= n; ++row) {
    row_of_column[0] = row;
    int column = 0;
    std::vector<double> slack(static_cast<std::size_t>(n) + 1, infinity);
    std::vector<bool> used(static_cast<std::size_t>(n) + 1, false);
    do {
      used[static_cast<std::size_t>(column)] = true;
      const int r = row_of_column[static_cast<std::size_t>(column)];
      double delta = infinity;
      int next = 0;
      for (int c = 1; c <= n; ++c) {
        if (used[static_cast<std::size_t>(c)]) continue;
        const double reduced = cost[static_cast<std::size_t>(r - 1)][static_cast<std::size_t>(c - 1)] -
                               row_potential[static_cast<std::size_t>(r)] - column_potential[static_cast<std::size_t>(c)];
        if (reduced < slack[static_cast<std::size_t>(c)]) {
          slack[static_cast<std::size_t>(c)] = reduced;
          previous[static_cast<std::size_t>(c)] = column;
        }
        if (slack[static_cast<std::size_t>(c)] < delta) {
          delta = slack[static_cast<std::size_t>(c)];
          next = c;
        }
      }
      for (int c = 0; c <= n; ++c) {
        if (used[static_cast<std::size_t>(c)]) {
          row_potential[static_cast<std::size_t>(row_of_column[static_cast<std::size_t>(c)])] += delta;
          column_potential[static_cast<std::size_t>(c)] -= delta;
        } else {
          slack[static_cast<std::size_t>(c)] -= delta;
        }
      }
      column = next;
    } while (row_of_column[static_cast<std::size_t>(column)] != 0);
    do {  // flip the augmenting path
      const int back = previous[static_cast<std::size_t>(column)];
      row_of_column[static_cast<std::size_t>(column)] = row_of_column[static_cast<std::size_t>(back)];
      column = back;
    } while (column != 0);
  }
  std::vector<int> assignment(static_cast<std::size_t>(n), -1);
  for (int c = 1; c <= n; ++c) assignment[static_cast<std::size_t>(row_of_column[static_cast<std::size_t>(c)] - 1)] = c - 1;
  return assignment;
}

}  // namespace sms::design
