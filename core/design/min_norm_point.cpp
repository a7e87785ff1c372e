#include "core/design/min_norm_point.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sms::design {

namespace {

// Affine minimum-norm combination of the corral's points: min ||P a|| subject to sum a = 1,
// from the bordered normal equations. A rank-deficient corral (duplicates, collinear points)
// is solved in the least-squares sense.
Eigen::VectorXd affine_minimiser(const Eigen::MatrixXd& corral) {
  const Eigen::Index m = corral.cols();
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(m + 1, m + 1);
  system.topLeftCorner(m, m) = corral.transpose() * corral;
  system.topRightCorner(m, 1).setOnes();
  system.bottomLeftCorner(1, m).setOnes();
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m + 1);
  rhs(m) = 1;
  const Eigen::VectorXd solution = system.completeOrthogonalDecomposition().solve(rhs);
  return solution.head(m);
}

}  // namespace

MinNormPoint min_norm_point(const Eigen::MatrixXd& points) {
  if (points.cols() == 0) throw std::invalid_argument("min_norm_point needs at least one point");
  const Eigen::Index n = points.cols();
  const double scale = points.colwise().squaredNorm().maxCoeff();
  const double tolerance = 1e-12 * std::max(scale, 1e-300);
  std::vector<Eigen::Index> corral;
  Eigen::VectorXd lambda;
  Eigen::Index first;
  points.colwise().squaredNorm().minCoeff(&first);
  corral.push_back(first);
  lambda = Eigen::VectorXd::Ones(1);
  Eigen::VectorXd x = points.col(first);
  MinNormPoint result;
  for (int major = 0; major < 10 * static_cast<int>(n) + 100; ++major) {
    ++result.iterations;
    Eigen::Index entering;
    (points.transpose() * x).minCoeff(&entering);
    // Optimal when no point lies further below the supporting hyperplane through x.
    if (x.dot(x) - x.dot(points.col(entering)) <= tolerance * 10 + 1e-12 * x.squaredNorm()) break;
    if (std::find(corral.begin(), corral.end(), entering) != corral.end()) break;  // numerical stall
    corral.push_back(entering);
    lambda.conservativeResize(static_cast<Eigen::Index>(corral.size()));
    lambda(lambda.size() - 1) = 0;
    for (int minor = 0; minor < static_cast<int>(n) + 10; ++minor) {
      Eigen::MatrixXd p(points.rows(), static_cast<Eigen::Index>(corral.size()));
      for (std::size_t k = 0; k < corral.size(); ++k) p.col(static_cast<Eigen::Index>(k)) = points.col(corral[k]);
      const Eigen::VectorXd alpha = affine_minimiser(p);
      if ((alpha.array() > 1e-12).all()) {
        lambda = alpha;
        break;
      }
      // Move from lambda toward alpha until a weight reaches zero, and drop that point.
      double theta = 1;
      for (Eigen::Index k = 0; k < alpha.size(); ++k)
        if (alpha(k) <= 1e-12) theta = std::min(theta, lambda(k) / (lambda(k) - alpha(k)));
      lambda = theta * alpha + (1 - theta) * lambda;
      std::vector<Eigen::Index> kept;
      std::vector<double> kept_lambda;
      for (Eigen::Index k = 0; k < lambda.size(); ++k)
        if (lambda(k) > 1e-12) {
          kept.push_back(corral[static_cast<std::size_t>(k)]);
          kept_lambda.push_back(lambda(k));
        }
      corral = kept;
      lambda = Eigen::Map<Eigen::VectorXd>(kept_lambda.data(), static_cast<Eigen::Index>(kept_lambda.size()));
      lambda /= lambda.sum();
    }
    x = Eigen::VectorXd::Zero(points.rows());
    for (std::size_t k = 0; k < corral.size(); ++k) x += lambda(static_cast<Eigen::Index>(k)) * points.col(corral[k]);
  }
  result.point = x;
  result.weights = Eigen::VectorXd::Zero(n);
  for (std::size_t k = 0; k < corral.size(); ++k) result.weights(corral[k]) += lambda(static_cast<Eigen::Index>(k));
  return result;
}

MaxMargin max_margin(const Eigen::VectorXd& expert, const std::vector<Eigen::VectorXd>& generated, double tolerance) {
  if (generated.empty()) throw std::invalid_argument("max_margin needs at least one generated feature vector");
  Eigen::MatrixXd differences(expert.size(), static_cast<Eigen::Index>(generated.size()));
  for (std::size_t j = 0; j < generated.size(); ++j) {
    if (generated[j].size() != expert.size()) throw std::invalid_argument("feature vectors of different sizes");
    differences.col(static_cast<Eigen::Index>(j)) = expert - generated[j];
  }
  const MinNormPoint m = min_norm_point(differences);
  MaxMargin result;
  result.t = m.point.norm();
  if (result.t <= tolerance) {
    result.t = 0;
    result.w = Eigen::VectorXd::Zero(expert.size());
  } else {
    result.w = m.point / result.t;
  }
  return result;
}

}  // namespace sms::design
