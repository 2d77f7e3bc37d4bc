// Tests for hosm/controllers/nested_hosm.hpp: Levant's nested r-sliding controller (Levant
// 2003), full state and with Levant's differentiator, on a chain of r integrators.

#include <hosm/controllers/nested_hosm.hpp>
#include <hosm/core/concepts.hpp>
#include <hosm/core/tuning.hpp>

#include "../support/integrator_chain.hpp"

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_exception.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace {
using hosm::NestedHOSM;
using hosm::NoDerivatives;
using hosm::Sample;

template <int R>
using FullState = NestedHOSM<double, R, NoDerivatives<double>>;

static_assert(hosm::ControlLaw<NestedHOSM<double, 1>>);
static_assert(hosm::ControlLaw<NestedHOSM<double, 3>>);
static_assert(hosm::ControlLaw<NestedHOSM<float, 5>>);
static_assert(hosm::ControlLaw<NestedHOSM<Eigen::Vector3f, 4>>);
static_assert(hosm::Tunable<NestedHOSM<double, 4>> && hosm::Restorable<NestedHOSM<double, 4>>);
static_assert(std::is_same_v<NestedHOSM<double, 3>::differentiator_type,
                             hosm::LevantDifferentiator<double, 2>>);
static_assert(std::is_same_v<NestedHOSM<double, 1>::differentiator_type, NoDerivatives<double>>);
static_assert(hosm::detail::lcm_up_to(5) == 60 && hosm::detail::lcm_up_to(4) == 12);
static_assert(hosm::levant_hosm_betas<4>() == std::array{0.5, 1.0, 3.0});

template <int R>
double u_at(const FullState<R>& law, std::array<double, R> x) {
  return law.control(x);
}
}  // namespace

TEST_CASE("NestedHOSM: closed forms of u at chosen points for r = 1 to 4",
          "[controllers][nested_hosm]") {
  // r = 1: u = −α·sign σ.
  const FullState<1> l1({2.0, {}});
  REQUIRE(u_at<1>(l1, {0.3}) == -2.0);
  REQUIRE(u_at<1>(l1, {-0.3}) == 2.0);
  REQUIRE(u_at<1>(l1, {0.0}) == 0.0);
  // r = 2: u = −α·sign(σ̇ + |σ|^½·sign σ).
  const FullState<2> l2({2.0, {1.0}});
  REQUIRE(u_at<2>(l2, {4.0, -1.0}) == -2.0);   // −1 + 2 > 0
  REQUIRE(u_at<2>(l2, {4.0, -3.0}) == 2.0);    // −3 + 2 < 0
  REQUIRE(u_at<2>(l2, {-4.0, 1.9}) == 2.0);    // 1.9 − 2 < 0
  // r = 3: u = −α·sign(σ̈ + 2(|σ̇|³ + σ²)^{1/6}·sign(σ̇ + |σ|^{2/3}·sign σ)).
  // At σ = 1, σ̇ = −2: φ1 = −1, N2 = 9^{1/6} = 1.44225, so the switch is at σ̈ = 2·N2 = 2.8845.
  const FullState<3> l3({5.0, {1.0, 2.0}});
  REQUIRE(u_at<3>(l3, {1.0, -2.0, 2.87}) == 5.0);
  REQUIRE(u_at<3>(l3, {1.0, -2.0, 2.90}) == -5.0);
  // At σ = 1, σ̇ = −0.5: φ1 = 0.5, (|σ̇|³ + σ²)^{1/6} = 1.125^{1/6} = 1.01982, switch at −2.0396.
  REQUIRE(u_at<3>(l3, {1.0, -0.5, -2.1}) == 5.0);
  REQUIRE(u_at<3>(l3, {1.0, -0.5, -2.0}) == -5.0);
  // r = 4: sign{σ⃛ + 3(σ̈⁶ + σ̇⁴ + |σ|³)^{1/12}·
  //               sign[σ̈ + (σ̇⁴ + |σ|³)^{1/6}·sign(σ̇ + ½|σ|^{¾}·sign σ)]}.
  // At σ = σ̇ = 1, σ̈ = −1: φ1 = 1.5, φ2 = −1 + 2^{1/6} > 0, 3·3^{1/12} = 3.28770.
  const FullState<4> l4({10.0, {0.5, 1.0, 3.0}});
  REQUIRE(u_at<4>(l4, {1.0, 1.0, -1.0, -3.27}) == -10.0);
  REQUIRE(u_at<4>(l4, {1.0, 1.0, -1.0, -3.30}) == 10.0);
  // σ̈ = −1.2 flips φ2 (2^{1/6} = 1.1225): then the switch is at σ⃛ = +3·(1.2⁶ + 2)^{1/12}.
  const double s3 = 3.0 * std::pow(std::pow(1.2, 6) + 2.0, 1.0 / 12.0);
  REQUIRE(u_at<4>(l4, {1.0, 1.0, -1.2, s3 - 0.01}) == 10.0);
  REQUIRE(u_at<4>(l4, {1.0, 1.0, -1.2, s3 + 0.01}) == -10.0);
}

TEST_CASE("NestedHOSM: u is homogeneous of degree 0 and has no overflow in float",
          "[controllers][nested_hosm]") {
  // Φ(κ^r σ, κ^{r−1} σ̇, …, κ σ^{(r−1)}) = Φ(σ, …): the law only sees the homogeneous shape.
  const FullState<4> l4({1.0, {0.5, 1.0, 3.0}});
  const std::array<double, 4> x{0.7, -1.3, 0.4, -2.0};
  for (double kappa : {1e-3, 0.1, 10.0, 1e3}) {
    std::array<double, 4> y{};
    for (std::size_t i = 0; i < 4; ++i) y[i] = x[i] * std::pow(kappa, static_cast<double>(4 - i));
    REQUIRE(l4.control(y) == l4.control(x));
  }
  // r = 5 in float: a naive (|σ|^{12} + |σ̇|^{15} + |σ̈|^{20} + |σ⃛|^{30})^{1/60} overflows
  // at |σ⃛| = 100 (10^60 > FLT_MAX) and gives ±∞·0 = NaN; the scaled form does not.
  const NestedHOSM<float, 5, NoDerivatives<float>> l5({3.0f, {1.0f, 2.0f, 3.0f, 4.0f}});
  for (float big : {100.0f, 1e4f, 1e8f}) {
    const float u = l5.control({0.0f, 0.0f, 0.0f, big, 0.0f});
    REQUIRE(u == -3.0f);
    REQUIRE(l5.control({-1.0f, big, -big, 0.5f, 0.0f}) != 0.0f);
  }
  REQUIRE(l5.control({0.0f, 0.0f, 0.0f, 0.0f, 0.0f}) == 0.0f);  // all zero: u = 0, no 0/0
  REQUIRE(std::isfinite(l5.control({1e-30f, -1e-30f, 1e-38f, 0.0f, 1e-20f})));
}

TEST_CASE("NestedHOSM: a huge higher derivative does not zero the lower levels, in float as in double",
          "[controllers][nested_hosm]") {
  // One scale m over every level made N_{1,5} = m^4·(a_0/m)^{60/5·…} = ∞·0 = NaN in float once
  // |σ⃛| ≥ 1e20 or |σ̈| ≥ 1e30 (m^4 overflows, the lower ratio underflows), and sign(NaN) = 0
  // gave u = 0 instead of ±α. Each level's N now uses the largest a_j of that level only.
  const std::array<float, 4> beta{0.35f, 0.8f, 4.0f, 60.0f};
  const NestedHOSM<float, 5, NoDerivatives<float>> lf({3.0f, beta});
  const NestedHOSM<double, 5, NoDerivatives<double>> ld(
      {3.0, {0.35, 0.8, 4.0, 60.0}});
  for (float big : {1e20f, 1e25f, 1e30f, 1e35f, 3e38f}) {
    for (const std::array<float, 5> x : {std::array<float, 5>{1.0f, -2.0f, 0.5f, big, 0.0f},
                                         std::array<float, 5>{-1.0f, 0.5f, big, -3.0f, 7.0f},
                                         std::array<float, 5>{0.25f, big, -big, big, -1.0f},
                                         std::array<float, 5>{0.0f, 0.0f, big, 0.0f, 0.0f}}) {
      std::array<double, 5> xd{};
      for (std::size_t i = 0; i < 5; ++i) xd[i] = static_cast<double>(x[i]);
      CAPTURE(big, x[0], x[1], x[2], x[3], x[4]);
      const float u = lf.control(x);
      REQUIRE(std::fabs(u) == 3.0f);  // ±α, never 0 or NaN
      REQUIRE(static_cast<double>(u) == ld.control(xd));
    }
  }
}

TEST_CASE("NestedHOSM: gains are validated naming the parameter",
          "[controllers][nested_hosm][config]") {
  using Law = FullState<3>;
  REQUIRE(Law::check({1.0, {1.0, 2.0}}).ok());
  const auto bad_alpha = Law::check({0.0, {1.0, 2.0}});
  REQUIRE(std::string(bad_alpha.parameter) == "alpha");
  const auto bad_beta = Law::check({1.0, {1.0, -2.0}});
  REQUIRE(std::string(bad_beta.parameter) == "beta2");
  REQUIRE(bad_beta.value == -2.0);
  REQUIRE(std::string(bad_beta.component) == "NestedHOSM");
  REQUIRE_THROWS_MATCHES(
      (Law({1.0, {std::nan(""), 2.0}})), std::invalid_argument,
      Catch::Matchers::MessageMatches(Catch::Matchers::ContainsSubstring("beta1")));
  Law law({1.0, {1.0, 2.0}});
  REQUIRE_FALSE(law.set_gains({1.0, {1.0, 0.0}}).ok());
  REQUIRE(law.gains() == Law::Gains{1.0, {1.0, 2.0}});
  REQUIRE(hosm::levant_gains<NestedHOSM<float, 4>>(7.0f) ==
          NestedHOSM<float, 4>::Gains{7.0f, {0.5f, 1.0f, 3.0f}});
}

// The chain σ^{(r)} = u + d(t), d = 0.5·sin 2t, σ(0) = 1, full state: the r-sliding mode is
// reached in finite time and sup |σ^{(i)}| after it falls as T^{r−i}.
TEST_CASE("NestedHOSM: finite-time convergence and accuracy order r - i on integrator chains",
          "[controllers][nested_hosm][accuracy]") {
  SECTION("r = 2") {
    const FullState<2> law(hosm::levant_gains<FullState<2>>(2.0));
    const auto sw = hosm::test::sweep_full_state(law, 8.0, 5.0);
    REQUIRE(sw.finite);
    REQUIRE(sw.max_settling < 3.0);  // measured 2.05 s
    hosm::test::check_orders(sw);    // measured 1.97, 0.97
  }
  SECTION("r = 3") {
    const FullState<3> law(hosm::levant_gains<FullState<3>>(10.0));
    const auto sw = hosm::test::sweep_full_state(law, 8.0, 5.0);
    REQUIRE(sw.finite);
    REQUIRE(sw.max_settling < 3.5);  // measured 2.37 s
    hosm::test::check_orders(sw);    // measured 3.04, 2.06, 1.02
  }
  SECTION("r = 4") {
    const FullState<4> law(hosm::levant_gains<FullState<4>>(20.0));
    const auto sw = hosm::test::sweep_full_state(law, 20.0, 12.0);
    REQUIRE(sw.finite);
    REQUIRE(sw.max_settling < 7.0);  // measured 5.69 s
    hosm::test::check_orders(sw);    // measured 3.80, 2.79, 1.88, 0.97
  }
  SECTION("r = 5 with gains chosen here by simulation") {
    // No published r = 5 set was found (docs/equations.md#nested-hosm); β = (0.35, 0.8, 4, 60),
    // α = 2000 was chosen here from a grid and a random search on this sweep, not a default.
    // Of 200 random sets within ±10 % of each gain, 174 settle before 20 s and pass
    // check_orders on this sweep.
    const FullState<5> law({2000.0, {0.35, 0.8, 4.0, 60.0}});
    const auto sw = hosm::test::sweep_full_state(law, 30.0, 20.0);
    REQUIRE(sw.finite);
    REQUIRE(sw.max_settling < 10.0);  // measured 7.88 s
    hosm::test::check_orders(sw);     // measured 5.18, 3.90, 2.86, 1.97, 1.00
  }
}

// Output feedback: σ only, σ̇ … σ^{(r−1)} from Levant's differentiator of order r − 1 with
// L ≥ α + C ≥ sup|σ^{(r)}|.
TEST_CASE("NestedHOSM: output feedback through Levant's differentiator converges",
          "[controllers][nested_hosm][output_feedback]") {
  const auto d = hosm::test::sine_disturbance(0.5);
  SECTION("r = 2") {
    NestedHOSM<double, 2> law(hosm::levant_gains<NestedHOSM<double, 2>>(2.0),
                              hosm::LevantDifferentiator<double, 1>(2.5));
    const auto run = hosm::test::run_chain<2>(hosm::test::output_feedback(law), d,
                                              hosm::test::start_at<2>(1.0), 1e-3, 8.0, 1e-3, 5.0);
    REQUIRE(run.finite);
    REQUIRE(run.settling_time < 4.0);
    REQUIRE(run.steady[0] < 1e-4);
  }
  SECTION("r = 3") {
    // L = 10.5 (= α + C, the bound) converges too slowly for a cheap test (8.5 s); L = 100 does.
    NestedHOSM<double, 3> law(hosm::levant_gains<NestedHOSM<double, 3>>(10.0),
                              hosm::LevantDifferentiator<double, 2>(100.0));
    const auto run = hosm::test::run_chain<3>(hosm::test::output_feedback(law), d,
                                              hosm::test::start_at<3>(1.0), 1e-3, 8.0, 1e-3, 5.0);
    REQUIRE(run.finite);
    REQUIRE(run.settling_time < 4.0);
    REQUIRE(run.steady[0] < 1e-4);
  }
  SECTION("r = 4") {
    NestedHOSM<double, 4> law(hosm::levant_gains<NestedHOSM<double, 4>>(20.0),
                              hosm::LevantDifferentiator<double, 3>(100.0));
    const auto run = hosm::test::run_chain<4>(hosm::test::output_feedback(law), d,
                                              hosm::test::start_at<4>(1.0), 1e-3, 15.0, 1e-3, 10.0);
    REQUIRE(run.finite);
    REQUIRE(run.settling_time < 10.0);  // measured 7.9 s
    REQUIRE(run.steady[0] < 1e-4);
  }
}

TEST_CASE("NestedHOSM: vector channels equal scalar laws and advance feeds the differentiator",
          "[controllers][nested_hosm][vector]") {
  using V = Eigen::Vector2d;
  NestedHOSM<V, 3> vec({4.0, {1.0, 2.0}}, hosm::LevantDifferentiator<V, 2>(5.0));
  NestedHOSM<double, 3> a({4.0, {1.0, 2.0}}, hosm::LevantDifferentiator<double, 2>(5.0));
  NestedHOSM<double, 3> b({4.0, {1.0, 2.0}}, hosm::LevantDifferentiator<double, 2>(5.0));
  for (int k = 0; k < 200; ++k) {
    const double t = 1e-2 * k;
    const Sample<V> s{k, t, V(std::sin(t), 0.3 * std::cos(2 * t)), 1e-2};
    const V u = vec.output(s);
    const double ua = a.output(Sample<double>{k, t, s.sigma[0], 1e-2});
    const double ub = b.output(Sample<double>{k, t, s.sigma[1], 1e-2});
    REQUIRE(u[0] == ua);
    REQUIRE(u[1] == ub);
    vec.advance(s, u);
    a.advance(Sample<double>{k, t, s.sigma[0], 1e-2}, ua);
    b.advance(Sample<double>{k, t, s.sigma[1], 1e-2}, ub);
  }
  REQUIRE(vec.differentiator().derivative(1)[0] == a.differentiator().derivative(1));
  REQUIRE(vec.derivatives(Sample<V>{})[2][1] == b.differentiator().derivative(2));
}

TEST_CASE("NestedHOSM: the float law converges on the chain as the double one",
          "[controllers][nested_hosm][float]") {
  using Law = NestedHOSM<float, 3, NoDerivatives<float>>;
  const Law law(hosm::levant_gains<Law>(10.0f));
  const auto control = [&](const std::array<double, 3>& x, const Sample<double>&) {
    return static_cast<double>(law.control(
        {static_cast<float>(x[0]), static_cast<float>(x[1]), static_cast<float>(x[2])}));
  };
  const auto run = hosm::test::run_chain<3>(control, hosm::test::sine_disturbance(0.5),
                                            hosm::test::start_at<3>(1.0), 1e-3, 8.0, 1e-2, 5.0);
  REQUIRE(run.finite);
  REQUIRE(run.settling_time < 3.5);  // double: 2.37 s
  REQUIRE(run.steady[0] < 1e-5);     // double: 1.4e-7 at T = 1 ms
}

// Output feedback, r = 2: σ measured, σ̇ from Levant's first-order differentiator (L = 2.5 =
// α + C ≥ sup|σ̈|), on σ̈ = u + 0.5·sin 2t from σ(0) = 1: sup |σ| = O(T²) and sup |σ̇| = O(T)
// after convergence, by slope over T = 8, 4, 2, 1 ms (the sampled differentiator's own errors
// are O(T²) and O(T), so the orders of the full-state law survive).
TEST_CASE("NestedHOSM: output feedback keeps the accuracy orders 2 and 1 for r = 2",
          "[controllers][nested_hosm][output_feedback][accuracy]") {
  const auto sw = hosm::test::sweep_periods<2>({0.008, 0.004, 0.002, 0.001}, [](double T) {
    NestedHOSM<double, 2> law(hosm::levant_gains<NestedHOSM<double, 2>>(2.0),
                              hosm::LevantDifferentiator<double, 1>(2.5));
    return hosm::test::run_chain<2>(hosm::test::output_feedback(law),
                                    hosm::test::sine_disturbance(0.5), hosm::test::start_at<2>(1.0),
                                    T, 8.0, 1e-2, 5.0);
  });
  REQUIRE(sw.finite);
  CAPTURE(sw.slopes[0], sw.slopes[1], sw.max_settling, sw.steady.back()[0], sw.steady.back()[1]);
  REQUIRE(sw.max_settling < 4.0);  // measured 2.90 s
  // Measured 1.96, 0.95 (full state: 1.97, 0.97); at T = 1 ms sup|σ| = 2.8e-5, sup|σ̇| = 8.6e-3.
  hosm::test::check_orders(sw);
}
