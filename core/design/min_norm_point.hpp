#pragma once
// The point of smallest norm in the convex hull of a set of points (Wolfe 1976), and the
// max-margin step of apprenticeship learning built on it (design-core.md section 4).
#include <vector>

#include <Eigen/Core>

namespace sms::design {

struct MinNormPoint {
  Eigen::VectorXd point;    // x*
  Eigen::VectorXd weights;  // convex weights of the input points (sum 1, >= 0)
  int iterations = 0;
};

// points: one column per point, all of the same dimension; at least one.
MinNormPoint min_norm_point(const Eigen::MatrixXd& points);

// max t over (t, w) with w . mu_E >= w . mu_j + t for every j and ||w|| <= 1: the minimum-norm
// point x* of the hull of d_j = mu_E - mu_j gives t = ||x*|| and w = x*/t. When the expert's
// point is in the hull of the others (t below `tolerance`), t = 0 and w = 0.
struct MaxMargin {
  double t = 0;
  Eigen::VectorXd w;
};
MaxMargin max_margin(const Eigen::VectorXd& expert, const std::vector<Eigen::VectorXd>& generated, double tolerance = 1e-10);

}  // namespace sms::design
