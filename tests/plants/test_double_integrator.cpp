// DoubleIntegrator (plants/double_integrator.hpp): RK4 under a held input matches the exact ZOH
// step, Euler does not (by the stated T²/2·u), a disturbance gives its closed form, and the
// Plant concept and the config check.

#include "hosm/core/concepts.hpp"
#include "hosm/plants/double_integrator.hpp"
#include "hosm/core/explicit_euler.hpp"
#include "hosm/sim/rk4.hpp"

#include <Eigen/Core>
#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

using Catch::Matchers::WithinAbs;

namespace {
struct CosineDisturbance {
  template <class S>
  S operator()(S t) const noexcept {
    return std::cos(t);
  }
};
}  // namespace

static_assert(hosm::Plant<hosm::DoubleIntegrator<double>>);
static_assert(hosm::Plant<hosm::DoubleIntegrator<float, CosineDisturbance>>);
static_assert(hosm::DoubleIntegrator<double>::relative_degree == 2);

TEMPLATE_TEST_CASE("DoubleIntegrator: RK4 under a held input is the exact ZOH step",
                   "[plants][double_integrator]", float, double) {
  using S = TestType;
  using X = typename hosm::DoubleIntegrator<S>::state_type;
  const hosm::DoubleIntegrator<S> plant(X(S(1), S(-2)));
  const S u = S(3);
  const S T = S(0.1);
  const auto rhs = [&](S t, const X& x) { return plant.derivative(t, x, u); };
  X rk4 = plant.initial_state();
  X euler = plant.initial_state();
  X exact = plant.initial_state();
  for (int k = 0; k < 20; ++k) {
    rk4 = hosm::RK4::step(rhs, S(k) * T, rk4, T);
    euler = hosm::ExplicitEuler::step(rhs, S(k) * T, euler, T);
    exact = hosm::DoubleIntegrator<S>::exact_zoh_step(exact, u, T);
  }
  // After t = 2: y = 1 − 2t + 3t²/2 = 3, ẏ = −2 + 3t = 4.
  const double tol = std::is_same_v<S, float> ? 2e-5 : 1e-13;
  CHECK_THAT(static_cast<double>(exact[0]), WithinAbs(3.0, tol));
  CHECK_THAT(static_cast<double>(exact[1]), WithinAbs(4.0, tol));
  CHECK_THAT(static_cast<double>(rk4[0]), WithinAbs(3.0, tol));
  CHECK_THAT(static_cast<double>(rk4[1]), WithinAbs(4.0, tol));
  // Euler misses the T²/2·u of every step in y (k steps of T: error k·T²/2·u = 0.3).
  CHECK_THAT(static_cast<double>(exact[0] - euler[0]), WithinAbs(20 * 0.01 / 2 * 3, 1e-4));
  CHECK(plant.output(S(0), rk4) == rk4);
  // A and B.
  CHECK(hosm::DoubleIntegrator<S>::a_matrix()(0, 1) == S(1));
  CHECK(hosm::DoubleIntegrator<S>::a_matrix().sum() == S(1));
  CHECK(hosm::DoubleIntegrator<S>::b_matrix() == X(S(0), S(1)));
}

TEST_CASE("DoubleIntegrator: the disturbance d = cos t from rest gives y = 1 - cos t",
          "[plants][double_integrator]") {
  using X = Eigen::Vector2d;
  const hosm::DoubleIntegrator<double, CosineDisturbance> plant;
  const auto rhs = [&](double t, const X& x) { return plant.derivative(t, x, 0.0); };
  X x = plant.initial_state();
  const double h = 1e-3;
  for (int k = 0; k < 3000; ++k) x = hosm::RK4::step(rhs, k * h, x, h);
  CHECK_THAT(x[0], WithinAbs(1.0 - std::cos(3.0), 1e-12));
  CHECK_THAT(x[1], WithinAbs(std::sin(3.0), 1e-12));
}

TEST_CASE("DoubleIntegrator: a non-finite x0 is rejected", "[plants][double_integrator]") {
  const Eigen::Vector2d bad(0.0, std::numeric_limits<double>::infinity());
  CHECK_THROWS_AS(hosm::DoubleIntegrator<double>(bad), std::invalid_argument);
  const hosm::ConfigStatus s = hosm::DoubleIntegrator<double>::check(bad);
  CHECK(std::string(s.parameter) == "x0");
}
