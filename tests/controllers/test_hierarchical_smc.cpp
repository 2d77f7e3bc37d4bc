// Tests for hosm/controllers/hierarchical_smc.hpp: the hierarchical sliding-mode law of Wang,
// Yi, Zhao & Liu (2004) on the overhead crane: its closed form, dS/dt = −κS − η·sat(S/φ) on
// the model, the crane moved to a target with its sway bounded and damped, and the gain checks.

#include <hosm/controllers/discrete_lqr.hpp>
#include <hosm/controllers/hierarchical_smc.hpp>
#include <hosm/controllers/sampled_controller.hpp>
#include <hosm/core/concepts.hpp>
#include <hosm/plants/overhead_crane.hpp>
#include <hosm/sim/rk4.hpp>
#include <hosm/sim/sampled_data_loop.hpp>

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <catch2/matchers/catch_matchers_exception.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace {
template <class S>
using Law = hosm::HierarchicalSMC<hosm::OverheadCrane<S>>;
static_assert(hosm::ControlLaw<Law<double>>);
static_assert(hosm::ControlLaw<Law<float>>);

/// The gains of every test: c1 = 0.5, c2 = 4, α = −1, κ = 2, η = 0.5, φ = 0.05, target 1 m.
template <class S>
typename Law<S>::Gains crane_gains() {
  return {S(0.5), S(4), S(-1), S(2), S(0.5), S(0.05), S(1)};
}
}  // namespace

TEMPLATE_TEST_CASE("HierarchicalSMC: closed form and dS/dt = -kappa*S - eta*sat(S/phi) on the model",
                   "[controllers][hierarchical_smc]", float, double) {
  using S = TestType;
  using X = Eigen::Matrix<S, 4, 1>;
  const hosm::OverheadCrane<S> crane;
  const auto g = crane_gains<S>();
  const Law<S> law(crane, g);
  for (const X& x : {X(S(0), S(0), S(0), S(0)), X(S(0.3), S(-0.2), S(0.1), S(0.5)),
                     X(S(1.2), S(0.4), S(-0.3), S(-0.1)), X(S(0.99), S(0), S(0.001), S(0))}) {
    CAPTURE(x.transpose());
    const X u = law.output(hosm::Sample<X>{0, S(0), x, S(1e-3)});
    CHECK(u[1] == S(0));
    CHECK(u[2] == S(0));
    CHECK(u[3] == S(0));
    // S and its derivative along the model's flow under u: α(c1·ẋ + ẍ) + c2·θ̇ + θ̈.
    const S s1 = g.c1 * (x[0] - g.target) + x[1];
    const S s2 = g.c2 * x[2] + x[3];
    const S surface = g.alpha * s1 + s2;
    CHECK_THAT(law.surface(x), Catch::Matchers::WithinAbs(static_cast<double>(surface), 1e-6));
    const X dx = crane.derivative(S(0), x, u[0]);
    const S ds = g.alpha * (g.c1 * x[1] + dx[1]) + g.c2 * x[3] + dx[3];
    const S sat = std::fmax(S(-1), std::fmin(S(1), surface / g.boundary_layer));
    CHECK_THAT(ds, Catch::Matchers::WithinAbs(static_cast<double>(-g.kappa * surface - g.eta * sat), 2e-5));
  }
}

TEMPLATE_TEST_CASE("HierarchicalSMC: moves the crane to the target with the sway bounded and "
                   "damped",
                   "[controllers][hierarchical_smc]", float, double) {
  using S = TestType;
  // From rest at x = 0 to the target 1 m; T = 1 ms, RK4 with 10 sub-steps per sample.
  const S T = S(1e-3);
  const hosm::OverheadCrane<S> crane;
  auto loop = hosm::make_loop<hosm::RK4>(crane, hosm::sampled(Law<S>(crane, crane_gains<S>()), T),
                                         hosm::StateFeedbackInput<S, 4, 1>{}, 10);
  double max_sway = 0.0, late_sway = 0.0, max_force = 0.0, max_overshoot = 0.0;
  loop.run(S(20), [&](const auto& s) {
    const double theta = std::fabs(static_cast<double>(s.sigma[2]));
    max_sway = std::fmax(max_sway, theta);
    if (s.time >= S(15)) late_sway = std::fmax(late_sway, theta);
    max_force = std::fmax(max_force, std::fabs(static_cast<double>(s.u[0])));
    max_overshoot = std::fmax(max_overshoot, static_cast<double>(s.sigma[0]) - 1.0);
  });
  const auto x = loop.plant_state();
  CAPTURE(max_sway, late_sway, max_force, max_overshoot, x.transpose());
  // Measured: max sway 0.0598 rad (double and float), sway after 15 s 4.3e-6 rad (double) and
  // 6.6e-7 rad (float), max |F| 0.676 N, no overshoot, final |x − 1| 4e-6 m (double) and
  // 3.5e-4 m (float). The float cart stops there with ẋ = 1.7e-4 m/s: an RK4 sub-step moves it
  // by h·ẋ ≈ 1.7e-8 m, below half an ulp of x ≈ 1 (6e-8), so the float integration absorbs
  // the increment (the law still sees ẋ ≠ 0; the double run reaches |x − 1| < 1e-9 by 30 s).
  // The bounds leave a margin of 1.7x on the sway and force, and 3x on the float position.
  CHECK(max_sway < 0.1);          // the sway stays bounded while the cart moves
  CHECK(late_sway < 1e-4);        // and is damped out at the target
  CHECK(std::fabs(static_cast<double>(x[0]) - 1.0) < 1e-3);
  CHECK(std::fabs(static_cast<double>(x[1])) < 1e-3);
  CHECK(max_overshoot < 0.05);
  CHECK(max_force < 1.5);
}

TEST_CASE("HierarchicalSMC: gains are rejected naming the parameter",
          "[controllers][hierarchical_smc]") {
  using G = Law<double>::Gains;
  const hosm::OverheadCrane<double> crane;
  const auto rejected = [&](G g, const char* name) {
    const hosm::ConfigStatus s = g.check();
    REQUIRE_FALSE(s.ok());
    CHECK(std::string(s.parameter) == name);
    CHECK_FALSE(Law<double>::check(crane, g).ok());
    CHECK_THROWS_MATCHES(Law<double>(crane, g), std::invalid_argument,
                         Catch::Matchers::MessageMatches(
                             Catch::Matchers::ContainsSubstring(std::string("'") + name + "'")));
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const struct {
    double G::*member;
    double value;
    const char* name;
  } bad[] = {{&G::c1, 0.0, "c1"},       {&G::c2, -1.0, "c2"},
             {&G::alpha, 0.0, "alpha"}, {&G::kappa, -1.0, "kappa"},
             {&G::eta, nan, "eta"},     {&G::boundary_layer, 0.0, "boundary_layer"},
             {&G::target, inf, "target"}};
  for (const auto& b : bad) {
    G g = crane_gains<double>();
    g.*b.member = b.value;
    rejected(g, b.name);
  }
  G g = crane_gains<double>();
  Law<double> law(crane, crane_gains<double>());
  g.target = 2.0;  // a new set point, through set_gains
  REQUIRE(law.set_gains(g).ok());
  CHECK(law.gains().target == 2.0);
}
