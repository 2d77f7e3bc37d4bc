// Tests for hosm/observers/super_twisting_observer.hpp: eqs. (12), (15),
//   e = σ − σ̂,  f̂ = ρ1·sig(e)^½ + ρ0·∫sign(e)dτ,  dσ̂/dt = f̂ + u  (forward Euler at T).

#include <hosm/core/concepts.hpp>
#include <hosm/core/integral_clamp.hpp>
#include <hosm/observers/super_twisting_observer.hpp>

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

using hosm::SuperTwistingObserver;
using hosm::test::close_to;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::MessageMatches;

/// An open-loop experiment with known f: dσ/dt = f(t) + u(t), σ sampled exactly at t_k.
///   f(t) = A·sin(ω t) + 0.5 (|df/dt| ≤ A·ω),  u(t) = cos 3t,
///   σ(t) = 1 + A·(1 − cos ω t)/ω + 0.5·t + sin(3t)/3.
struct KnownSignal {
  double A;
  double omega;
  double f(double t) const { return A * std::sin(omega * t) + 0.5; }
  double u(double t) const { return std::cos(3.0 * t); }
  double sigma(double t) const {
    return 1.0 + A * (1.0 - std::cos(omega * t)) / omega + 0.5 * t + std::sin(3.0 * t) / 3.0;
  }
};

struct Run {
  double steady_error;  // max |f − f̂| over the second half
  double settle_time;   // last time |f − f̂| exceeded the threshold
  bool finite;
};

Run observe(const KnownSignal& sig, double T, double tf, double threshold) {
  SuperTwistingObserver<double> observer{3, 4};
  const auto n = static_cast<std::int64_t>(std::llround(tf / T));
  Run r{0.0, 0.0, true};
  for (std::int64_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * T;
    const double sigma = sig.sigma(t);
    const double f_hat = observer.estimate(sigma);
    r.finite = r.finite && std::isfinite(f_hat) && std::isfinite(observer.sigma_hat());
    const double e = std::fabs(sig.f(t) - f_hat);
    if (t >= tf / 2.0) r.steady_error = std::max(r.steady_error, e);
    if (e > threshold) r.settle_time = t + T;
    observer.advance(sigma, sig.u(t), T);
  }
  return r;
}

static_assert(hosm::DisturbanceObserver<SuperTwistingObserver<double>>);
static_assert(hosm::DisturbanceObserver<SuperTwistingObserver<Eigen::Vector3f>>);
static_assert(hosm::DisturbanceObserver<SuperTwistingObserver<float, hosm::IntegralClamp<float>>>);

}  // namespace

TEMPLATE_TEST_CASE("SuperTwistingObserver: estimate and advance equal the closed form along a "
                   "sequence",
                   "[observers][super_twisting_observer]", float, double) {
  using S = TestType;
  const S rho1 = S(3);
  const S rho0 = S(4);
  const S T = S(1e-3);
  SuperTwistingObserver<S> observer{3, 4};  // eq. (15)'s gains
  REQUIRE(observer.rho1() == rho1);
  REQUIRE(observer.rho0() == rho0);
  // (σ_k, u_k) chosen so that e = σ − σ̂ visits 0, tiny and negative values.
  const std::array<S, 8> sigmas{S(0), S(1), S(-0.5), tiny<S>(), S(2), S(-2), S(0), S(1e-6)};
  const std::array<S, 8> controls{S(0), S(-1), S(2), S(0.5), S(0), S(-3), S(1), S(0)};
  S sigma_hat = S(0);
  S w = S(0);
  const S eps = std::numeric_limits<S>::epsilon();
  for (std::size_t k = 0; k < sigmas.size(); ++k) {
    const S sigma = sigmas[k];
    const S e = sigma - sigma_hat;
    const S f_hat = rho1 * std::sqrt(std::fabs(e)) * sgn(e) + rho0 * w;
    CAPTURE(k, sigma, sigma_hat, w, e);
    const S scale = std::fabs(rho1 * std::sqrt(std::fabs(e))) + std::fabs(rho0 * w) + tiny<S>();
    REQUIRE_THAT(observer.estimate(sigma), close_to(f_hat, S(0), S(64) * eps * scale));
    REQUIRE_THAT(observer.estimate(), close_to(f_hat, S(0), S(64) * eps * scale));
    REQUIRE_THAT(observer.error(), close_to(e, S(16) * eps, S(16) * eps * T));
    observer.advance(sigma, controls[k], T);
    sigma_hat = sigma_hat + T * (f_hat + controls[k]);
    w = w + T * sgn(e);
    REQUIRE_THAT(observer.sigma_hat(), close_to(sigma_hat, S(64) * eps, S(64) * eps * T));
    REQUIRE_THAT(observer.integral(), close_to(w, S(64) * eps, S(4) * eps * T));
  }
  // e = 0 at the first sample: the integral must not have moved on it.
  SuperTwistingObserver<S> fresh{3, 4};
  REQUIRE(fresh.estimate(S(0)) == S(0));
  fresh.advance(S(0), S(0), T);
  REQUIRE(fresh.integral() == S(0));
  REQUIRE(fresh.sigma_hat() == S(0));
  observer.reset();
  REQUIRE(observer.sigma_hat() == S(0));
  REQUIRE(observer.integral() == S(0));
  REQUIRE(observer.estimate() == S(0));
  REQUIRE(observer.error() == S(0));
}

TEST_CASE("SuperTwistingObserver: advance integrates f_hat + u with the control it is given",
          "[observers][super_twisting_observer]") {
  SuperTwistingObserver<double> a{3, 4};
  SuperTwistingObserver<double> b{3, 4};
  (void)a.estimate(0.3);
  (void)b.estimate(0.3);
  a.advance(0.3, 1.0, 1e-2);
  b.advance(0.3, -1.0, 1e-2);
  REQUIRE_THAT(a.sigma_hat() - b.sigma_hat(), close_to(2.0 * 1e-2));
  REQUIRE(a.integral() == b.integral());  // w depends on e only
}

TEST_CASE("SuperTwistingObserver: converges in finite time, |f - f_hat| = O(T) after it",
          "[observers][super_twisting_observer][convergence]") {
  // |df/dt| ≤ 1.5 < ρ0 = 4. The settling time does not depend on T (finite-time
  // convergence, not an exponential tail), and the residual error is first order in T.
  const KnownSignal sig{1.5, 1.0};
  const std::array<double, 3> periods{1e-3, 5e-4, 2.5e-4};
  std::vector<Run> runs;
  runs.reserve(periods.size());
  for (const double T : periods) runs.push_back(observe(sig, T, 10.0, 0.02));
  for (std::size_t i = 0; i < runs.size(); ++i) {
    CAPTURE(periods[i], runs[i].steady_error, runs[i].settle_time);
    REQUIRE(runs[i].finite);
    REQUIRE(runs[i].steady_error < 10.0 * periods[i]);
    REQUIRE(runs[i].settle_time < 2.0);
    if (i > 0) {
      const double ratio = runs[i - 1].steady_error / runs[i].steady_error;
      CAPTURE(ratio);
      REQUIRE(ratio > 1.8);  // halving T roughly halves (or better) the error
      REQUIRE_THAT(runs[i].settle_time, close_to(runs[i - 1].settle_time, 0.05));
    }
  }
}

TEST_CASE("SuperTwistingObserver: fails gracefully when |df/dt| exceeds rho0",
          "[observers][super_twisting_observer][convergence]") {
  // |df/dt| up to 15 and 50, above ρ0 = 4: f̂ cannot follow, but the error stays bounded (of
  // the order of f's own amplitude, not growing over the run), no NaN, and it does not
  // shrink with T (a real failure to track, not a discretization effect).
  for (const KnownSignal sig : {KnownSignal{5.0, 3.0}, KnownSignal{5.0, 10.0}}) {
    CAPTURE(sig.A, sig.omega);
    const Run coarse = observe(sig, 1e-3, 60.0, 1e300);
    const Run fine = observe(sig, 5e-4, 60.0, 1e300);
    const Run first_half = observe(sig, 1e-3, 30.0, 1e300);
    CAPTURE(coarse.steady_error, fine.steady_error, first_half.steady_error);
    REQUIRE(coarse.finite);
    REQUIRE(fine.finite);
    REQUIRE(coarse.steady_error < 2.0 * (sig.A + 0.5));
    REQUIRE(coarse.steady_error <= 1.1 * first_half.steady_error);  // no drift, no growth
    REQUIRE(fine.steady_error > 0.5 * coarse.steady_error);
    REQUIRE(coarse.steady_error > 100.0 * 1e-3);
  }
}

TEST_CASE("SuperTwistingObserver: a vector signal gives the scalar result per channel",
          "[observers][super_twisting_observer][vector]") {
  using V = Eigen::Vector2d;
  SuperTwistingObserver<V> vec{3, 4};
  SuperTwistingObserver<double> ch0{3, 4};
  SuperTwistingObserver<double> ch1{3, 4};
  constexpr double T = 1e-3;
  for (int k = 0; k < 3000; ++k) {
    const double t = static_cast<double>(k) * T;
    const V sigma(std::sin(t), 1e-300 - 0.5 * t);
    const V u(0.1, std::cos(2.0 * t));
    const V f_hat = vec.estimate(sigma);
    REQUIRE_THAT(f_hat[0], close_to(ch0.estimate(sigma[0]), 1e-12, 1e-15));
    REQUIRE_THAT(f_hat[1], close_to(ch1.estimate(sigma[1]), 1e-12, 1e-15));
    vec.advance(sigma, u, T);
    ch0.advance(sigma[0], u[0], T);
    ch1.advance(sigma[1], u[1], T);
  }
  REQUIRE_THAT(vec.sigma_hat()[0], close_to(ch0.sigma_hat(), 1e-12, 1e-15));
  REQUIRE_THAT(vec.sigma_hat()[1], close_to(ch1.sigma_hat(), 1e-12, 1e-15));
  REQUIRE_THAT(vec.integral()[1], close_to(ch1.integral(), 1e-12, 1e-15));
}

TEST_CASE("SuperTwistingObserver: IntegralClamp limits w", "[observers][super_twisting_observer]") {
  SuperTwistingObserver<double, hosm::IntegralClamp<double>> observer(3.0, 4.0,
                                                                      hosm::IntegralClamp{0.002});
  for (int k = 0; k < 10; ++k) {
    (void)observer.estimate(100.0);  // e stays positive
    observer.advance(100.0, 0.0, 1e-3);
  }
  REQUIRE(observer.integral() == 0.002);
}

TEMPLATE_TEST_CASE("SuperTwistingObserver: invalid rho1/rho0 throw naming the parameter",
                   "[observers][super_twisting_observer][config]", float, double) {
  using S = TestType;
  using O = SuperTwistingObserver<S>;
  for (const S bad : {S(0), S(-3), std::numeric_limits<S>::quiet_NaN(),
                      std::numeric_limits<S>::infinity()}) {
    CAPTURE(bad);
    REQUIRE_THROWS_MATCHES(O(bad, S(4)), std::invalid_argument,
                           MessageMatches(ContainsSubstring("SuperTwistingObserver") &&
                                          ContainsSubstring("'rho1'")));
    REQUIRE_THROWS_MATCHES(O(S(3), bad), std::invalid_argument,
                           MessageMatches(ContainsSubstring("SuperTwistingObserver") &&
                                          ContainsSubstring("'rho0'")));
    REQUIRE_THROWS_MATCHES(
        (SuperTwistingObserver<S, hosm::IntegralClamp<S>>(S(3), S(4), hosm::IntegralClamp<S>{bad})),
        std::invalid_argument, MessageMatches(ContainsSubstring("'limit'")));
    REQUIRE_FALSE(hosm::try_make<O>(S(3), bad).ok());
  }
  REQUIRE(O::check(S(3), S(4)).ok());
}

TEMPLATE_TEST_CASE("SuperTwistingObserver: the channel kernels are channel i of estimate and "
                   "advance, bit for bit, with and without an integral clamp",
                   "[observers][super_twisting_observer][channelwise]", float, double) {
  using V = Eigen::Matrix<TestType, 4, 1>;
  STATIC_REQUIRE(hosm::ChannelwiseObserver<SuperTwistingObserver<V>>);
  STATIC_REQUIRE(hosm::ChannelwiseObserver<SuperTwistingObserver<TestType>>);
  const auto states = [](const auto& o) {
    return std::vector<V>{o.estimate(), o.sigma_hat(), o.error(), o.integral()};
  };
  const SuperTwistingObserver<V> plain(TestType(3), TestType(4));
  hosm::test::require_observer_kernels_match(plain, plain, states);
  const SuperTwistingObserver<V, hosm::IntegralClamp<TestType>> clamped(
      TestType(3), TestType(4), hosm::IntegralClamp{TestType(0.01)});
  hosm::test::require_observer_kernels_match(clamped, clamped, states);
}
