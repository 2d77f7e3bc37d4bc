// OverheadCrane (plants/overhead_crane.hpp): the solved equations of motion satisfy the two
// Lagrange equations, energy is conserved with F = 0 and changes at F·ẋ, the small-sway
// frequency is √((M + m)g/(M·l)), and the config check names bad parameters.

#include "hosm/core/concepts.hpp"
#include "hosm/plants/overhead_crane.hpp"
#include "hosm/sim/rk4.hpp"

#include <Eigen/Core>
#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using Crane = hosm::OverheadCrane<double>;
using X = Crane::state_type;

static_assert(hosm::Plant<Crane>);
static_assert(hosm::Plant<hosm::OverheadCrane<float>>);
static_assert(Crane::relative_degree == 2);

TEMPLATE_TEST_CASE("OverheadCrane: the accelerations satisfy the Lagrange equations",
                   "[plants][crane]", float, double) {
  using S = TestType;
  const hosm::OverheadCrane<S> crane;
  const auto& p = crane.parameters();
  const S force = S(3);
  for (const S theta : {S(0), S(0.4), S(-1.2), S(2.5)}) {
    const Eigen::Matrix<S, 4, 1> x(S(0.2), S(-0.3), theta, S(1.1));
    const auto dx = crane.derivative(S(0), x, force);
    const S xdd = dx[1], thdd = dx[3];
    // (M + m)ẍ + m·l·cos θ·θ̈ − m·l·sin θ·θ̇² = F;  l·θ̈ + cos θ·ẍ + g·sin θ = 0.
    const S r1 = (p.cart_mass + p.payload_mass) * xdd +
                 p.payload_mass * p.rope_length * (std::cos(theta) * thdd - std::sin(theta) * x[3] * x[3]) -
                 force;
    const S r2 = p.rope_length * thdd + std::cos(theta) * xdd + p.gravity * std::sin(theta);
    CAPTURE(theta);
    CHECK_THAT(r1, WithinAbs(0.0, 1e-5));
    CHECK_THAT(r2, WithinAbs(0.0, 1e-5));
    CHECK(dx[0] == x[1]);
    CHECK(dx[2] == x[3]);
    // The affine form is the same model: ẍ = f1 + b1·F, θ̈ = f2 + b2·F.
    const auto a = crane.affine_form(x);
    CHECK_THAT(a.f1 + a.b1 * force, WithinAbs(static_cast<double>(xdd), 1e-5));
    CHECK_THAT(a.f2 + a.b2 * force, WithinAbs(static_cast<double>(thdd), 1e-5));
  }
}

TEST_CASE("OverheadCrane: energy is conserved with F = 0 and changes at F times the cart speed",
          "[plants][crane]") {
  const Crane crane({}, X(0.0, 0.3, 1.0, 0.0));  // a large swing
  const auto rhs = [&](double t, const X& x) { return crane.derivative(t, x, 0.0); };
  X x = crane.initial_state();
  const double e0 = crane.energy(x);
  double drift = 0.0;
  const double h = 1e-3;
  for (int k = 0; k < 5000; ++k) {
    x = hosm::RK4::step(rhs, k * h, x, h);
    drift = std::fmax(drift, std::fabs(crane.energy(x) - e0));
  }
  CHECK(std::fabs(x[2] - 1.0) > 0.1);
  CHECK(drift < 1e-9 * e0);
  const X z(0.1, 0.4, 0.3, -0.2);
  const double force = 2.0, dt = 1e-6;
  const auto f = [&](double t, const X& s) { return crane.derivative(t, s, force); };
  const double de =
      (crane.energy(hosm::RK4::step(f, 0.0, z, dt)) - crane.energy(hosm::RK4::step(f, 0.0, z, -dt))) / (2 * dt);
  CHECK_THAT(de, WithinAbs(force * z[1], 1e-7));
}

TEST_CASE("OverheadCrane: small sway oscillates at sqrt((M + m) g / (M l))", "[plants][crane]") {
  // F = 0, free cart: the linearization θ̈ = −(M + m)g/(M·l)·θ (momentum conserved).
  const Crane crane({}, X(0.0, 0.0, 1e-3, 0.0));
  const auto& p = crane.parameters();
  const double omega = std::sqrt((p.cart_mass + p.payload_mass) * p.gravity / (p.cart_mass * p.rope_length));
  const auto rhs = [&](double t, const X& x) { return crane.derivative(t, x, 0.0); };
  X x = crane.initial_state();
  const double h = 1e-4;
  double first = -1.0, last = -1.0;
  int crossings = 0;
  for (int k = 0; k < 50000; ++k) {
    const X next = hosm::RK4::step(rhs, k * h, x, h);
    if (x[2] > 0.0 && next[2] <= 0.0) {  // downward zero crossing, interpolated
      const double t = (k + x[2] / (x[2] - next[2])) * h;
      if (first < 0.0) first = t;
      last = t;
      ++crossings;
    }
    x = next;
  }
  REQUIRE(crossings >= 4);
  CHECK_THAT((last - first) / (crossings - 1), WithinRel(2.0 * std::numbers::pi / omega, 1e-5));
}

TEST_CASE("OverheadCrane: bad parameters are rejected naming them", "[plants][crane]") {
  hosm::OverheadCraneParameters<double> p;
  p.rope_length = 0.0;
  hosm::ConfigStatus s = Crane::check(p);
  REQUIRE_FALSE(s.ok());
  CHECK(std::string(s.parameter) == "rope_length");
  CHECK_THROWS_AS(Crane(p), std::invalid_argument);
  p = {};
  p.payload_mass = -1.0;
  CHECK(std::string(Crane::check(p).parameter) == "payload_mass");
  s = Crane::check({}, X(0.0, std::nan(""), 0.0, 0.0));
  CHECK(std::string(s.parameter) == "x0");
  CHECK(Crane::check({}).ok());
}
