// Tests for hosm/controllers/smooth_pi.hpp: the paper's smooth nonlinear PI law, eq. (7),
// u = −α1·sig(σ)^½ − α0·∫sig(σ)^⅓dτ, and the Theorem of Section V (eqs. 8–10).

#include <hosm/controllers/sampled_controller.hpp>
#include <hosm/controllers/smooth_pi.hpp>
#include <hosm/core/concepts.hpp>
#include <hosm/core/integral_clamp.hpp>
#include <hosm/plants/sliding_variable_plant.hpp>
#include <hosm/sim/rk4.hpp>
#include <hosm/sim/sampled_data_loop.hpp>

#include "../support/approx.hpp"
#include "../support/channelwise.hpp"
#include "../support/reference.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_exception.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace {

using hosm::test::tiny;
using hosm::test::sgn;

using hosm::Sample;
using hosm::SmoothPI;
using hosm::test::close_to;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::MessageMatches;

/// |x|^p·sign(x), written out with pow (independent of hosm's exact-path sig()).
template <std::floating_point S>
S signed_pow(S x, S p) {
  return std::pow(std::fabs(x), p) * sgn(x);
}

static_assert(hosm::ControlLaw<SmoothPI<double>>);
static_assert(hosm::ControlLaw<SmoothPI<float, hosm::IntegralClamp<float>>>);
static_assert(hosm::ControlLaw<SmoothPI<Eigen::Vector4d>>);

/// One closed-loop run of the Theorem's setting, recorded at every sample t_k.
struct TheoremTrace {
  double T;
  std::vector<double> x1;  // σ_k
  std::vector<double> x2;  // −α0·I_k (eq. 8)
  std::vector<double> u;   // u_k = dσ/dt on [t_k, t_{k+1})
};

TheoremTrace run_theorem(double alpha0, double alpha1, double T, double tf) {
  using Plant = hosm::SlidingVariablePlant<double, hosm::ZeroDisturbance>;
  auto controller = hosm::sampled(SmoothPI<double>(alpha1, alpha0), T);
  hosm::SampledDataLoop<Plant, decltype(controller), hosm::IdealActuator<double>, hosm::RK4> loop(
      Plant(1.0), controller, 4);
  TheoremTrace trace{T, {}, {}, {}};
  loop.run(tf, [&](const auto& s) {
    trace.x1.push_back(s.sigma);
    trace.x2.push_back(s.controller.law().x2());
    trace.u.push_back(s.u);
  });
  return trace;
}

/// V of eq. (9).
double lyapunov(double alpha0, double x1, double x2) {
  return 0.75 * alpha0 * std::pow(std::fabs(x1), 4.0 / 3.0) + 0.5 * x2 * x2;
}

}  // namespace

TEMPLATE_TEST_CASE("SmoothPI: output and integral equal the closed form along a sequence",
                   "[controllers][smooth_pi]", float, double) {
  using S = TestType;
  const S alpha1 = S(0.05);
  const S alpha0 = S(5);
  const S T = S(1e-3);
  const std::array<S, 10> sigmas{S(1),      S(-0.125), S(0),  tiny<S>(), -tiny<S>(),
                                 S(8e-6),   S(-27),    -S(0), S(0.5),    S(-1e-6)};
  SmoothPI<S> law(alpha1, alpha0);
  REQUIRE(law.alpha1() == alpha1);
  REQUIRE(law.alpha0() == alpha0);
  S I = S(0);  // I_{k+1} = I_k + T·sig(σ_k)^⅓, by hand
  for (std::size_t k = 0; k < sigmas.size(); ++k) {
    const S sigma = sigmas[k];
    CAPTURE(k, sigma, I);
    const Sample<S> s{static_cast<std::int64_t>(k), static_cast<S>(k) * T, sigma, T};
    const S expected = -alpha1 * signed_pow(sigma, S(0.5)) - alpha0 * I;
    const S scale = std::fabs(alpha1 * std::sqrt(std::fabs(sigma))) + std::fabs(alpha0 * I);
    REQUIRE_THAT(law.output(s), close_to(expected, S(0), S(64) * std::numeric_limits<S>::epsilon() *
                                                              (scale + tiny<S>())));
    law.advance(s, S(-9));  // the applied control plays no role in eq. (7)
    I = I + T * signed_pow(sigma, S(1) / S(3));
    REQUIRE_THAT(law.integral(), close_to(I, S(64) * std::numeric_limits<S>::epsilon(),
                                          S(4) * std::numeric_limits<S>::epsilon() * T));
    REQUIRE_THAT(law.x2(), close_to(S(-alpha0 * law.integral())));
  }
  law.reset();
  REQUIRE(law.integral() == S(0));
  REQUIRE(law.output(Sample<S>{0, S(0), S(0), T}) == S(0));
}

TEST_CASE("SmoothPI: exact values where the roots are exact", "[controllers][smooth_pi]") {
  SmoothPI<double> law(2.0, 3.0);
  REQUIRE(law.output(Sample<double>{0, 0.0, 0.25, 0.1}) == -1.0);
  law.advance(Sample<double>{0, 0.0, -8.0, 0.1}, 0.0);  // I = −0.2
  REQUIRE_THAT(law.integral(), close_to(-0.2));
  REQUIRE_THAT(law.output(Sample<double>{1, 0.1, 0.0, 0.1}), close_to(0.6));
  REQUIRE_THAT(law.output(Sample<double>{1, 0.1, -4.0, 0.1}), close_to(4.6));
}

TEST_CASE("SmoothPI: IntegralClamp limits I (anti-windup)", "[controllers][smooth_pi][clamp]") {
  SmoothPI<double, hosm::IntegralClamp<double>> law(1.0, 1.0, hosm::IntegralClamp{0.01});
  for (int k = 0; k < 100; ++k) law.advance(Sample<double>{k, 0.0, 8.0, 1e-3}, 0.0);
  REQUIRE(law.integral() == 0.01);
  law.advance(Sample<double>{0, 0.0, -1.0, 1e-3}, 0.0);
  REQUIRE_THAT(law.integral(), close_to(0.009, 1e-12));
  for (int k = 0; k < 100; ++k) law.advance(Sample<double>{k, 0.0, -8.0, 1e-3}, 0.0);
  REQUIRE(law.integral() == -0.01);
}

TEST_CASE("SmoothPI: a vector signal gives the scalar result per channel",
          "[controllers][smooth_pi][vector]") {
  SmoothPI<Eigen::Vector2d> vec(0.05, 5.0);
  SmoothPI<double> ch0(0.05, 5.0);
  SmoothPI<double> ch1(0.05, 5.0);
  const std::array<Eigen::Vector2d, 4> sigmas{
      Eigen::Vector2d(1.0, -1e-300), Eigen::Vector2d(-0.3, 0.0), Eigen::Vector2d(0.0, 2.0),
      Eigen::Vector2d(1e-12, -7.0)};
  for (std::size_t k = 0; k < sigmas.size(); ++k) {
    const auto idx = static_cast<std::int64_t>(k);
    const Sample<Eigen::Vector2d> s{idx, 0.0, sigmas[k], 1e-3};
    const Sample<double> s0{idx, 0.0, sigmas[k][0], 1e-3};
    const Sample<double> s1{idx, 0.0, sigmas[k][1], 1e-3};
    const Eigen::Vector2d u = vec.output(s);
    CAPTURE(k);
    REQUIRE_THAT(u[0], close_to(ch0.output(s0), 1e-12, 1e-15));
    REQUIRE_THAT(u[1], close_to(ch1.output(s1), 1e-12, 1e-15));
    vec.advance(s, u);
    ch0.advance(s0, u[0]);
    ch1.advance(s1, u[1]);
    REQUIRE_THAT(vec.x2()[0], close_to(ch0.x2(), 1e-12, 1e-15));
    REQUIRE_THAT(vec.x2()[1], close_to(ch1.x2(), 1e-12, 1e-15));
  }
}

TEST_CASE("SmoothPI: Theorem of Section V, V of eq. (9) decreases and sigma, dsigma/dt -> 0 "
          "with f = 0",
          "[controllers][smooth_pi][theorem][closed_loop]") {
  // With f = 0 the held u_k is integrated exactly, so the sampled loop is *exactly* the
  // forward-Euler map of the Theorem's system (eq. 8):
  //   x1_{k+1} = x1_k + T·(x2_k − α1·sig(x1_k)^½),   x2_{k+1} = x2_k − T·α0·sig(x1_k)^⅓.
  // Hence V_{k+1} − V_k = T·dV/dt(x_k) + R_k, with T·dV/dt = −T·α0·α1·|x1_k|^{5/6} (eq. 10) and
  // a Taylor remainder R_k that is bounded exactly: the x2² part contributes Δ2²/2, and
  // |x|^{4/3} has a ⅓-Hölder derivative (cbrt is ⅓-Hölder with constant 2^{2/3}), so its
  // remainder is at most 2^{2/3}·|Δ1|^{4/3}. The per-step tolerance below is that bound (plus
  // rounding); it is what lets V rise at all, and it vanishes as T → 0.
  struct Gains {
    double alpha0;
    double alpha1;
  };
  const std::array<Gains, 4> pairs{Gains{1.0, 1.0}, Gains{5.0, 2.0}, Gains{2.0, 0.5},
                                   Gains{0.5, 3.0}};
  constexpr double T = 1e-4;
  constexpr double tf = 12.0;
  for (const auto [alpha0, alpha1] : pairs) {
    CAPTURE(alpha0, alpha1);
    const TheoremTrace tr = run_theorem(alpha0, alpha1, T, tf);
    const std::size_t n = tr.x1.size();
    REQUIRE(n == 120000);

    std::vector<double> V(n);
    for (std::size_t k = 0; k < n; ++k) V[k] = lyapunov(alpha0, tr.x1[k], tr.x2[k]);
    const double V0 = V[0];

    double worst_excess = -1e300;  // max of (V_{k+1} − V_k) − (T·dV/dt + R_k)
    double max_rise = 0.0;         // max over k of V_k − min_{j ≤ k} V_j
    double running_min = V0;
    double worst_rel_dvdt = 0.0;   // numeric dV/dt vs eq. (10) where |x1| ≥ 1e-2
    std::size_t dvdt_points = 0;
    for (std::size_t k = 0; k + 1 < n; ++k) {
      const double x1 = tr.x1[k];
      const double d1 = T * tr.u[k];
      const double d2 = -alpha0 * T * std::cbrt(x1);
      const double dissipation = -T * alpha0 * alpha1 * std::pow(std::fabs(x1), 5.0 / 6.0);
      const double remainder =
          0.75 * alpha0 * std::cbrt(4.0) * std::pow(std::fabs(d1), 4.0 / 3.0) + 0.5 * d2 * d2;
      const double rounding = 1e-14 * V[k];
      const double allowed = dissipation + remainder + rounding;
      worst_excess = std::max(worst_excess, (V[k + 1] - V[k]) - allowed);
      running_min = std::min(running_min, V[k + 1]);
      max_rise = std::max(max_rise, V[k + 1] - running_min);
      if (k >= 1 && std::fabs(x1) >= 1e-2) {
        const double numeric = (V[k + 1] - V[k - 1]) / (2.0 * T);
        const double formula = -alpha0 * alpha1 * std::pow(std::fabs(x1), 5.0 / 6.0);
        const double rel = std::fabs(numeric - formula) / std::fabs(formula);
        worst_rel_dvdt = std::max(worst_rel_dvdt, rel);
        ++dvdt_points;
      }
    }
    double tail_sigma = 0.0;
    double tail_dsigma = 0.0;
    for (std::size_t k = n - n / 12; k < n; ++k) {  // the last second
      tail_sigma = std::max(tail_sigma, std::fabs(tr.x1[k]));
      tail_dsigma = std::max(tail_dsigma, std::fabs(tr.u[k]));
    }
    CAPTURE(V0, V.back(), worst_excess, max_rise, worst_rel_dvdt, dvdt_points, tail_sigma,
            tail_dsigma);
    REQUIRE(worst_excess <= 0.0);
    REQUIRE(max_rise <= 1e-4 * V0);
    REQUIRE(dvdt_points > 1000);
    REQUIRE(worst_rel_dvdt < 0.1);
    REQUIRE(V.back() < 1e-9 * V0);
    REQUIRE(tail_sigma < 1e-6);
    REQUIRE(tail_dsigma < 1e-3);
  }
}

TEST_CASE("SmoothPI: the discretization effects in the Theorem check vanish with T",
          "[controllers][smooth_pi][theorem][closed_loop]") {
  // The two tolerances the Theorem test needs — V's largest rise and the numeric dV/dt error
  // — are discretization effects: halving T must shrink both.
  constexpr double alpha0 = 2.0;
  constexpr double alpha1 = 0.5;
  double rise[2] = {0.0, 0.0};
  double rel[2] = {0.0, 0.0};
  const double periods[2] = {1e-4, 5e-5};
  for (int i = 0; i < 2; ++i) {
    const TheoremTrace tr = run_theorem(alpha0, alpha1, periods[i], 3.0);
    double running_min = 1e300;
    for (std::size_t k = 0; k + 1 < tr.x1.size(); ++k) {
      const double v = lyapunov(alpha0, tr.x1[k], tr.x2[k]);
      running_min = std::min(running_min, v);
      rise[i] = std::max(rise[i], lyapunov(alpha0, tr.x1[k + 1], tr.x2[k + 1]) - running_min);
      if (k >= 1 && std::fabs(tr.x1[k]) >= 1e-2) {
        const double numeric = (lyapunov(alpha0, tr.x1[k + 1], tr.x2[k + 1]) -
                                lyapunov(alpha0, tr.x1[k - 1], tr.x2[k - 1])) /
                               (2.0 * tr.T);
        const double formula = -alpha0 * alpha1 * std::pow(std::fabs(tr.x1[k]), 5.0 / 6.0);
        rel[i] = std::max(rel[i], std::fabs(numeric - formula) / std::fabs(formula));
      }
    }
  }
  CAPTURE(rise[0], rise[1], rel[0], rel[1]);
  REQUIRE(rise[1] > 0.0);
  REQUIRE(rise[0] / rise[1] > 1.5);
  REQUIRE(rel[0] / rel[1] > 1.8);  // first order in T
}

TEMPLATE_TEST_CASE("SmoothPI: invalid alpha1/alpha0/limit throw naming the parameter",
                   "[controllers][smooth_pi][config]", float, double) {
  using S = TestType;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S inf = std::numeric_limits<S>::infinity();
  for (const S bad : {S(0), S(-0.5), nan, inf}) {
    CAPTURE(bad);
    REQUIRE_THROWS_MATCHES(SmoothPI<S>(bad, S(5)), std::invalid_argument,
                           MessageMatches(ContainsSubstring("SmoothPI") &&
                                          ContainsSubstring("'alpha1'")));
    REQUIRE_THROWS_MATCHES(SmoothPI<S>(S(0.05), bad), std::invalid_argument,
                           MessageMatches(ContainsSubstring("SmoothPI") &&
                                          ContainsSubstring("'alpha0'")));
    REQUIRE_THROWS_MATCHES((SmoothPI<S, hosm::IntegralClamp<S>>(S(0.05), S(5),
                                                                 hosm::IntegralClamp<S>{bad})),
                           std::invalid_argument,
                           MessageMatches(ContainsSubstring("IntegralClamp") &&
                                          ContainsSubstring("'limit'")));
    REQUIRE_FALSE(SmoothPI<S>::check(bad, S(5)).ok());
    REQUIRE_FALSE(hosm::try_make<SmoothPI<S>>(S(0.05), bad).ok());
  }
  REQUIRE(SmoothPI<S>::check(S(0.05), S(5)).ok());
  REQUIRE(hosm::try_make<SmoothPI<S>>(S(0.05), S(5)).ok());
}

TEMPLATE_TEST_CASE("SmoothPI: the channel kernels are channel i of output and advance, bit for "
                   "bit, with and without an integral clamp",
                   "[controllers][smooth_pi][channelwise]", float, double) {
  using V = Eigen::Matrix<TestType, 4, 1>;
  STATIC_REQUIRE(hosm::ChannelwiseLaw<SmoothPI<V>>);
  const auto states = [](const auto& law) { return std::vector<V>{law.integral()}; };
  const SmoothPI<V> plain(TestType(0.05), TestType(5));
  hosm::test::require_law_kernels_match(plain, plain, states);
  // A clamp that bites on channel 3 (σ ≈ 50, so I grows by ~3.7e-3 per sample).
  const SmoothPI<V, hosm::IntegralClamp<TestType>> clamped(TestType(0.05), TestType(5),
                                                           hosm::IntegralClamp{TestType(0.1)});
  hosm::test::require_law_kernels_match(clamped, clamped, states);
}
