// Tests for hosm/filters/super_twisting_filter.hpp: stage 1 of eq. (16),
//   dz3/dt = λ1·sig(x − z3)^½ + λ0·∫sign(x − z3)dτ  (forward Euler at T).

#include <hosm/core/concepts.hpp>
#include <hosm/core/integral_clamp.hpp>
#include <hosm/filters/super_twisting_filter.hpp>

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

using hosm::SuperTwistingFilter;
using hosm::test::close_to;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::MessageMatches;

struct Tracking {
  double settle_time;   // last time |x − z3| exceeded the threshold
  double steady_error;  // max |x − z3| over the second half
};

/// Drives the filter with x(t) = offset + a·sin(ω t) (|ẍ| ≤ a·ω² < λ0 = 2).
Tracking track(double offset, double a, double omega, double T, double tf, double threshold) {
  SuperTwistingFilter<double> filter{1.5, 2};
  const auto n = static_cast<std::int64_t>(std::llround(tf / T));
  Tracking r{0.0, 0.0};
  for (std::int64_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * T;
    const double x = offset + a * std::sin(omega * t);
    const double e = std::fabs(x - filter.output());
    if (e > threshold) r.settle_time = t + T;
    if (t >= tf / 2.0) r.steady_error = std::max(r.steady_error, e);
    filter.advance(x, T);
  }
  return r;
}

static_assert(hosm::Filter<SuperTwistingFilter<double>>);
static_assert(hosm::Filter<SuperTwistingFilter<Eigen::Vector2f>>);
static_assert(hosm::Filter<SuperTwistingFilter<double, hosm::IntegralClamp<double>>>);

}  // namespace

TEMPLATE_TEST_CASE("SuperTwistingFilter: output and states equal the closed form along a "
                   "sequence (the paper's gains)",
                   "[filters][super_twisting_filter]", float, double) {
  using S = TestType;
  const S lambda1 = S(1.5);
  const S lambda0 = S(2);
  const S T = S(1e-2);
  SuperTwistingFilter<S> filter{1.5, 2};
  SuperTwistingFilter<S> explicit_gains(lambda1, lambda0);
  // Inputs chosen so that e = x − z3 visits 0, tiny and negative values.
  const std::array<S, 8> inputs{S(0), S(1), S(-1), tiny<S>(), S(0.25), S(-3), S(0), S(1e-6)};
  S z3 = S(0);
  S w = S(0);
  const S eps = std::numeric_limits<S>::epsilon();
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    CAPTURE(k, z3, w);
    REQUIRE(filter.output() == filter.z3());
    REQUIRE_THAT(filter.output(), close_to(z3, S(64) * eps, S(64) * eps * T));
    REQUIRE_THAT(filter.integral(), close_to(w, S(64) * eps, S(4) * eps * T));
    const S e = inputs[k] - z3;
    z3 = z3 + T * (lambda1 * std::sqrt(std::fabs(e)) * sgn(e) + lambda0 * w);
    w = w + T * sgn(e);
    filter.advance(inputs[k], T);
    explicit_gains.advance(inputs[k], T);
    REQUIRE_THAT(explicit_gains.output(), close_to(filter.output(), S(64) * eps, S(64) * eps * T));
  }
  filter.reset();
  REQUIRE(filter.output() == S(0));
  REQUIRE(filter.integral() == S(0));
  // Zero input on a zero state: nothing moves (sign(0) = 0).
  filter.advance(S(0), T);
  REQUIRE(filter.output() == S(0));
  REQUIRE(filter.integral() == S(0));
}

TEST_CASE("SuperTwistingFilter: reaches a constant input in finite time",
          "[filters][super_twisting_filter][convergence]") {
  const Tracking coarse = track(1.0, 0.0, 0.0, 1e-3, 20.0, 1e-3);
  const Tracking fine = track(1.0, 0.0, 0.0, 5e-4, 20.0, 1e-3);
  CAPTURE(coarse.settle_time, fine.settle_time, coarse.steady_error, fine.steady_error);
  REQUIRE(coarse.settle_time < 10.0);
  REQUIRE_THAT(fine.settle_time, close_to(coarse.settle_time, 0.05));  // not an exponential tail
  REQUIRE(coarse.steady_error < 1e-5);
  REQUIRE(fine.steady_error < coarse.steady_error);
}

TEST_CASE("SuperTwistingFilter: tracks a smooth input with |x''| < lambda0, error O(T^2)",
          "[filters][super_twisting_filter][convergence]") {
  const Tracking coarse = track(0.5, 0.5, 1.0, 1e-3, 30.0, 1e-2);
  const Tracking fine = track(0.5, 0.5, 1.0, 5e-4, 30.0, 1e-2);
  CAPTURE(coarse.settle_time, fine.settle_time, coarse.steady_error, fine.steady_error);
  REQUIRE(coarse.settle_time < 10.0);
  REQUIRE(coarse.steady_error < 1e-4);
  REQUIRE(coarse.steady_error / fine.steady_error > 3.0);
}

TEST_CASE("SuperTwistingFilter: a vector signal gives the scalar result per channel",
          "[filters][super_twisting_filter][vector]") {
  using V = Eigen::Vector2d;
  SuperTwistingFilter<V> vec{1.5, 2};
  SuperTwistingFilter<double> ch0{1.5, 2};
  SuperTwistingFilter<double> ch1{1.5, 2};
  constexpr double T = 1e-3;
  for (int k = 0; k < 2000; ++k) {
    const double t = static_cast<double>(k) * T;
    const V x(std::sin(3.0 * t), -1e-300 + (k % 2 == 0 ? 1e-3 : -1e-3));
    vec.advance(x, T);
    ch0.advance(x[0], T);
    ch1.advance(x[1], T);
    REQUIRE_THAT(vec.output()[0], close_to(ch0.output(), 1e-12, 1e-15));
    REQUIRE_THAT(vec.output()[1], close_to(ch1.output(), 1e-12, 1e-15));
  }
  REQUIRE_THAT(vec.integral()[0], close_to(ch0.integral(), 1e-12, 1e-15));
}

TEST_CASE("SuperTwistingFilter: IntegralClamp limits w", "[filters][super_twisting_filter]") {
  SuperTwistingFilter<double, hosm::IntegralClamp<double>> filter(1.5, 2.0,
                                                                  hosm::IntegralClamp{0.003});
  for (int k = 0; k < 10; ++k) filter.advance(1e6, 1e-3);
  REQUIRE(filter.integral() == 0.003);
}

TEMPLATE_TEST_CASE("SuperTwistingFilter: invalid lambda1/lambda0 throw naming the parameter",
                   "[filters][super_twisting_filter][config]", float, double) {
  using S = TestType;
  using F = SuperTwistingFilter<S>;
  for (const S bad : {S(0), S(-1.5), std::numeric_limits<S>::quiet_NaN(),
                      std::numeric_limits<S>::infinity()}) {
    CAPTURE(bad);
    REQUIRE_THROWS_MATCHES(F(bad, S(2)), std::invalid_argument,
                           MessageMatches(ContainsSubstring("SuperTwistingFilter") &&
                                          ContainsSubstring("'lambda1'")));
    REQUIRE_THROWS_MATCHES(F(S(1.5), bad), std::invalid_argument,
                           MessageMatches(ContainsSubstring("SuperTwistingFilter") &&
                                          ContainsSubstring("'lambda0'")));
    REQUIRE_THROWS_MATCHES(
        (SuperTwistingFilter<S, hosm::IntegralClamp<S>>(S(1.5), S(2), hosm::IntegralClamp<S>{bad})),
        std::invalid_argument, MessageMatches(ContainsSubstring("'limit'")));
    REQUIRE_FALSE(hosm::try_make<F>(bad, S(2)).ok());
  }
  REQUIRE(F::check(S(1.5), S(2)).ok());
}

TEMPLATE_TEST_CASE("SuperTwistingFilter: the channel kernels are channel i of output and advance, "
                   "bit for bit, with and without an integral clamp",
                   "[filters][super_twisting_filter][channelwise]", float, double) {
  using V = Eigen::Matrix<TestType, 4, 1>;
  STATIC_REQUIRE(hosm::ChannelwiseFilter<SuperTwistingFilter<V>>);
  const auto states = [](const auto& f) { return std::vector<V>{f.z3(), f.integral()}; };
  const SuperTwistingFilter<V> plain(TestType(1.5), TestType(2));
  hosm::test::require_filter_kernels_match(plain, plain, states);
  const SuperTwistingFilter<V, hosm::IntegralClamp<TestType>> clamped(
      TestType(1.5), TestType(2), hosm::IntegralClamp{TestType(0.01)});
  hosm::test::require_filter_kernels_match(clamped, clamped, states);
}
