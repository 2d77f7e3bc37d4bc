// Tests of include/hosm/core/explicit_euler.hpp: the explicit Euler tag, as the plant sub-step
// (paper, Section VII) and as the flags of its two other roles (a law's discretization, the
// differentiator's sampling; their numerics are tested with those components).

#include <hosm/core/concepts.hpp>
#include <hosm/core/explicit_euler.hpp>
#include <hosm/sim/joint_state.hpp>

#include "../support/approx.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstring>

namespace {

using hosm::test::close_to;

/// dx/dt = −x + sin t, x(0) = x0: x(t) = (sin t − cos t)/2 + (x0 + ½)·e^{−t}.
struct Forced {
  template <class S>
  S operator()(S t, S x) const {
    return -x + std::sin(t);
  }
  static double exact(double t, double x0) {
    return (std::sin(t) - std::cos(t)) / 2.0 + (x0 + 0.5) * std::exp(-t);
  }
};

/// |x_N − x(1)| after N Euler steps of h = 1/N, with t_k = k·h.
template <class S>
double error_at_one(int n, S x0) {
  const S h = S(1) / static_cast<S>(n);
  S x = x0;
  for (int k = 0; k < n; ++k) x = hosm::ExplicitEuler::step(Forced{}, static_cast<S>(k) * h, x, h);
  return std::fabs(static_cast<double>(x) - Forced::exact(1.0, static_cast<double>(x0)));
}

}  // namespace

TEST_CASE("ExplicitEuler models Integrator and reports order 1", "[core][explicit_euler]") {
  STATIC_REQUIRE(hosm::Integrator<hosm::ExplicitEuler>);
  STATIC_REQUIRE(hosm::ExplicitEuler::order == 1);
  CHECK(std::strcmp(hosm::ExplicitEuler::name, "euler") == 0);
}

TEST_CASE("ExplicitEuler as a discretization solves nothing and as a sampling adds no Taylor terms",
          "[core][explicit_euler]") {
  STATIC_REQUIRE_FALSE(hosm::ExplicitEuler::implicit);
  STATIC_REQUIRE_FALSE(hosm::ExplicitEuler::estimates_disturbance);
  STATIC_REQUIRE_FALSE(hosm::ExplicitEuler::taylor_terms);
}

TEMPLATE_TEST_CASE("one Euler step is x + h·rhs(t, x), with one evaluation at (t, x)",
                   "[core][explicit_euler]", float, double) {
  using S = TestType;
  int calls = 0;
  S seen_t = S(-1);
  S seen_x = S(-1);
  const auto rhs = [&](S t, S x) {
    ++calls;
    seen_t = t;
    seen_x = x;
    return S(3) * x - t;
  };
  const S t = S(0.75);
  const S x = S(1.5);
  const S h = S(0.125);
  const S next = hosm::ExplicitEuler::step(rhs, t, x, h);
  CHECK(calls == 1);
  CHECK(seen_t == t);
  CHECK(seen_x == x);
  CHECK(next == x + h * (S(3) * x - t));
}

TEMPLATE_TEST_CASE("Euler converges with order 1: the error halves with h", "[core][explicit_euler]",
                   float, double) {
  using S = TestType;
  // Float: h ≥ 1/400, so that the truncation error (≈ 0.1·h) dwarfs round-off (≈ N·ε).
  double previous = error_at_one<S>(50, S(1));
  for (const int n : {100, 200, 400}) {
    const double e = error_at_one<S>(n, S(1));
    const double ratio = previous / e;
    INFO("N = " << n << ", error " << e << ", ratio " << ratio);
    CHECK(ratio >= 1.8);
    CHECK(ratio <= 2.2);
    previous = e;
  }
}

TEST_CASE("Euler's error constant matches the local truncation bound", "[core][explicit_euler]") {
  // Global error ≈ C·h with C = ½∫_0^1 e^{−(1−s)}·|x''(s)| ds ≤ ½·max|x''|; here the error at
  // N = 1000 must be below that bound times h.
  const int n = 1000;
  double max_xdd = 0.0;
  for (int i = 0; i <= 1000; ++i) {
    // x'' = −x' + cos t = x − sin t + cos t
    const double t = i / 1000.0;
    max_xdd = std::fmax(max_xdd, std::fabs(Forced::exact(t, 1.0) - std::sin(t) + std::cos(t)));
  }
  const double e = error_at_one<double>(n, 1.0);
  CHECK(e > 0.0);
  CHECK(e <= 0.5 * max_xdd / n);
}

TEST_CASE("Euler steps every channel of a vector state like a scalar", "[core][explicit_euler]") {
  const Eigen::Vector3d x0(1.0, -0.5, 2.0);
  const double h = 1.0 / 64.0;
  Eigen::Vector3d x = x0;
  double xs[3] = {x0[0], x0[1], x0[2]};
  const auto vrhs = [](double t, const Eigen::Vector3d& v) {
    return Eigen::Vector3d(-v + Eigen::Vector3d::Constant(std::sin(t)));
  };
  for (int k = 0; k < 64; ++k) {
    const double t = k * h;
    x = hosm::ExplicitEuler::step(vrhs, t, x, h);
    for (double& s : xs) s = hosm::ExplicitEuler::step(Forced{}, t, s, h);
  }
  for (int i = 0; i < 3; ++i) {
    CHECK_THAT(x[i], close_to(xs[i], 1e-15));
    CHECK_THAT(x[i], close_to(Forced::exact(1.0, x0[i]), 0.0, 0.02));
  }
}

TEST_CASE("Euler steps a joint plant–actuator state component-wise", "[core][explicit_euler]") {
  using J = hosm::JointState<double, Eigen::Vector2d>;
  const auto rhs = [](double, const J& x) {
    return J{-x.plant, Eigen::Vector2d(2.0 * x.actuator)};
  };
  const J x{4.0, Eigen::Vector2d(1.0, -1.0)};
  const J next = hosm::ExplicitEuler::step(rhs, 0.0, x, 0.25);
  CHECK(next.plant == 4.0 - 0.25 * 4.0);
  CHECK(next.actuator == Eigen::Vector2d(1.5, -1.5));
}

TEST_CASE("Euler is exact when the solution is linear in t", "[core][explicit_euler]") {
  const auto constant_rate = [](double, double) { return -2.5; };
  double x = 1.0;
  for (int k = 0; k < 8; ++k) x = hosm::ExplicitEuler::step(constant_rate, k * 0.125, x, 0.125);
  CHECK(x == 1.0 - 2.5);
}
