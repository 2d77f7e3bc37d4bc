// zero_order_hold (core/zero_order_hold.hpp): the exact ZOH discretization against closed
// forms (the double integrator, the harmonic oscillator over many periods, which takes the
// scaling-and-squaring path), and the semigroup property e^{A·2T} = (e^{A·T})². All on 2×2
// systems, because each size instantiates the exponential's LU again (CI compile time); the
// scalar closed form A_d = e^{aT}, B_d = (e^{aT} − 1)·b/a is checked through DiscreteLQR's
// scalar test (tests/controllers/test_discrete_lqr.cpp).

#include "hosm/core/zero_order_hold.hpp"

#include <Eigen/Core>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>

#include <cmath>

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("zero_order_hold: the double integrator", "[core][zoh]") {
  Eigen::Matrix2d a;
  a << 0.0, 1.0, 0.0, 0.0;
  const Eigen::Vector2d b(0.0, 1.0);
  for (const double T : {1e-3, 0.1, 3.0}) {
    INFO("T = " << T);
    const auto d = hosm::zero_order_hold(a, b, T);
    CHECK(d.a(0, 0) == 1.0);
    CHECK_THAT(d.a(0, 1), WithinRel(T, 1e-14));
    CHECK(d.a(1, 0) == 0.0);
    CHECK(d.a(1, 1) == 1.0);
    CHECK_THAT(d.b(0), WithinRel(T * T / 2.0, 1e-14));
    CHECK_THAT(d.b(1), WithinRel(T, 1e-14));
  }
}

TEST_CASE("zero_order_hold: the harmonic oscillator over many periods", "[core][zoh]") {
  // dx/dt = [[0, w], [-w, 0]]·x + (0, 1)·u: A_d is the rotation by w·T, and
  // B_d = ((1 − cos wT)/w, sin(wT)/w).
  const double w = 2.0;
  Eigen::Matrix2d a;
  a << 0.0, w, -w, 0.0;
  const Eigen::Vector2d b(0.0, 1.0);
  for (const double T : {0.01, 1.3, 40.0}) {  // ‖A·T‖ up to 80: six squarings and more
    INFO("T = " << T);
    const auto d = hosm::zero_order_hold(a, b, T);
    const double c = std::cos(w * T);
    const double s = std::sin(w * T);
    CHECK_THAT(d.a(0, 0), WithinAbs(c, 1e-11));
    CHECK_THAT(d.a(0, 1), WithinAbs(s, 1e-11));
    CHECK_THAT(d.a(1, 0), WithinAbs(-s, 1e-11));
    CHECK_THAT(d.a(1, 1), WithinAbs(c, 1e-11));
    CHECK_THAT(d.b(0), WithinAbs((1.0 - c) / w, 1e-11));
    CHECK_THAT(d.b(1), WithinAbs(s / w, 1e-11));
  }
}

TEST_CASE("zero_order_hold: two steps of T are one step of 2T", "[core][zoh]") {
  Eigen::Matrix2d a;
  a << -1.0, 2.0, 0.3, -0.7;
  const Eigen::Vector2d b(0.2, -1.0);
  const double T = 0.37;
  const auto one = hosm::zero_order_hold(a, b, T);
  const auto two = hosm::zero_order_hold(a, b, 2.0 * T);
  // x_{k+2} = A_d²·x_k + (A_d + I)·B_d·u for u held over both.
  const Eigen::Matrix2d a2 = one.a * one.a;
  const Eigen::Vector2d b2 = (one.a + Eigen::Matrix2d::Identity()) * one.b;
  CHECK((two.a - a2).cwiseAbs().maxCoeff() <= 1e-13 * a2.cwiseAbs().maxCoeff());
  CHECK((two.b - b2).cwiseAbs().maxCoeff() <= 1e-13 * b2.cwiseAbs().maxCoeff());
}
