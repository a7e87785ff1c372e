// Wolfe's minimum-norm point against an independent Frank-Wolfe oracle, and the max-margin
// step on the cases that break naive solvers.
#include <doctest/doctest.h>

#include <Eigen/Dense>

#include "core/design/min_norm_point.hpp"
#include "core/random/rng.hpp"

using namespace sms;
using namespace sms::design;
using doctest::Approx;

namespace {

// Frank-Wolfe with exact line search: slow but simple, and independent of Wolfe's method.
Eigen::VectorXd frank_wolfe(const Eigen::MatrixXd& points, int iterations) {
  Eigen::VectorXd x = points.col(0);
  for (int k = 0; k < iterations; ++k) {
    Eigen::Index j;
    (points.transpose() * x).minCoeff(&j);
    const Eigen::VectorXd step = points.col(j) - x;
    const double denominator = step.squaredNorm();
    if (denominator == 0) break;
    const double gamma = std::clamp(-x.dot(step) / denominator, 0.0, 1.0);
    x += gamma * step;
  }
  return x;
}

Eigen::MatrixXd random_points(Rng& rng, int dimension, int count, double offset) {
  Eigen::MatrixXd p(dimension, count);
  for (int c = 0; c < count; ++c)
    for (int r = 0; r < dimension; ++r) p(r, c) = rng.normal() + (r == 0 ? offset : 0);
  return p;
}

}  // namespace

TEST_CASE("Wolfe's minimum-norm point agrees with Frank-Wolfe on random cases") {
  Rng rng(11);
  for (int trial = 0; trial < 60; ++trial) {
    const int dimension = 2 + trial % 7, count = 1 + trial % 12;
    const Eigen::MatrixXd p = random_points(rng, dimension, count, trial % 3 == 0 ? 0.0 : 3.0);
    const MinNormPoint m = min_norm_point(p);
    const Eigen::VectorXd oracle = frank_wolfe(p, 20000);
    CHECK(m.point.norm() <= oracle.norm() + 1e-9);  // never worse than the oracle
    CHECK(m.point.norm() == Approx(oracle.norm()).epsilon(1e-3).scale(1));
    CHECK(m.weights.sum() == Approx(1));
    CHECK((m.weights.array() >= -1e-12).all());
    CHECK((p * m.weights - m.point).norm() < 1e-9);
  }
}

TEST_CASE("duplicates and collinear points") {
  Eigen::MatrixXd duplicates(2, 4);
  duplicates << 1, 1, 1, 3, 2, 2, 2, 1;
  CHECK(min_norm_point(duplicates).point.norm() == Approx(frank_wolfe(duplicates, 20000).norm()).epsilon(1e-4));
  Eigen::MatrixXd collinear(2, 3);
  collinear << 1, 2, 3, 1, 2, 3;
  const auto m = min_norm_point(collinear);
  CHECK(m.point(0) == Approx(1));
  CHECK(m.point(1) == Approx(1));
  Eigen::MatrixXd segment(2, 2);
  segment << -1, 1, 1, 1;  // the hull crosses the y axis at (0, 1)
  const auto s = min_norm_point(segment);
  CHECK(s.point(0) == Approx(0).scale(1));
  CHECK(s.point(1) == Approx(1));
}

TEST_CASE("max margin: t and w, and t = 0 without a division when the expert is inside the hull") {
  const Eigen::VectorXd expert = Eigen::Vector2d(2, 2);
  const auto m = max_margin(expert, {Eigen::Vector2d(0, 2), Eigen::Vector2d(2, 0)});
  // d = (2, 0) and (0, 2): the closest point of their segment is (1, 1).
  CHECK(m.t == Approx(std::sqrt(2.0)));
  CHECK(m.w(0) == Approx(1 / std::sqrt(2.0)));
  const auto inside = max_margin(Eigen::Vector2d(1, 1), {Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 2), Eigen::Vector2d(0, 2),
                                                         Eigen::Vector2d(2, 0)});
  CHECK(inside.t == 0);
  CHECK(inside.w.norm() == 0);
  const auto same = max_margin(expert, {expert});
  CHECK(same.t == 0);
  CHECK_THROWS(max_margin(expert, {}));
  CHECK_THROWS(max_margin(expert, {Eigen::Vector3d(1, 2, 3)}));
}

TEST_CASE("max margin satisfies its constraints") {
  Rng rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd expert(6);
    for (int r = 0; r < 6; ++r) expert(r) = rng.normal() + 2;
    std::vector<Eigen::VectorXd> generated;
    for (int j = 0; j < 1 + trial % 8; ++j) {
      Eigen::VectorXd g(6);
      for (int r = 0; r < 6; ++r) g(r) = rng.normal();
      generated.push_back(g);
    }
    const auto m = max_margin(expert, generated);
    REQUIRE(m.t > 0);
    CHECK(m.w.norm() == Approx(1));
    for (const auto& g : generated) CHECK(m.w.dot(expert) >= m.w.dot(g) + m.t - 1e-9);
  }
}
