// Tests for hosm/filters/nonlinear_manifold_filter.hpp: stage 2 of eq. (16),
//   J = (z3 − z1) + c·∫sig(z3 − z1)^⅔dτ,  dz1/dt = z2 + k1·sig(J)^½,  dz2/dt = k2·sign(J),
// with the signs (+k1, +k2) of docs/equations.md#eq-16, forward Euler at T.

#include <hosm/core/concepts.hpp>
#include <hosm/core/integral_clamp.hpp>
#include <hosm/filters/nonlinear_manifold_filter.hpp>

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

using hosm::NonlinearManifoldFilter;
using hosm::test::close_to;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::MessageMatches;

struct Settling {
  double manifold_time;  // last time |J| exceeded the threshold
  double output_time;    // last time |x − z1| exceeded the threshold
  double steady_J;       // max |J| over the second half
  double steady_error;   // max |x − z1| over the second half
};

/// A constant input x (stage 2 fed with an already settled z3).
Settling settle(double x, double T, double tf, double threshold) {
  NonlinearManifoldFilter<double> filter{0.2, 10, 5};
  const auto n = static_cast<std::int64_t>(std::llround(tf / T));
  Settling r{0.0, 0.0, 0.0, 0.0};
  for (std::int64_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * T;
    filter.advance(x, T);
    const double J = std::fabs(filter.manifold());
    const double e = std::fabs(x - filter.output());
    if (J > threshold) r.manifold_time = t + T;
    if (e > threshold) r.output_time = t + T;
    if (t >= tf / 2.0) {
      r.steady_J = std::max(r.steady_J, J);
      r.steady_error = std::max(r.steady_error, e);
    }
  }
  return r;
}

static_assert(hosm::Filter<NonlinearManifoldFilter<double>>);
static_assert(hosm::Filter<NonlinearManifoldFilter<Eigen::Vector3f>>);
static_assert(hosm::Filter<NonlinearManifoldFilter<double, hosm::IntegralClamp<double>>>);

}  // namespace

TEMPLATE_TEST_CASE("NonlinearManifoldFilter: output and states equal the closed form along a "
                   "sequence (the paper's gains)",
                   "[filters][nonlinear_manifold_filter]", float, double) {
  using S = TestType;
  const S c = S(0.2);
  const S k1 = S(10);
  const S k2 = S(5);
  const S T = S(1e-2);
  NonlinearManifoldFilter<S> filter{S(0.2), 10, 5};
  NonlinearManifoldFilter<S> explicit_gains(c, k1, k2);
  const std::array<S, 9> inputs{S(0), S(1), S(-0.5), tiny<S>(), S(2), S(-2), S(0), S(1e-6),
                                -tiny<S>()};
  S z1 = S(0);
  S z2 = S(0);
  S q = S(0);
  const S eps = std::numeric_limits<S>::epsilon();
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const S d = inputs[k] - z1;
    const S J = d + c * q;
    const S dz1 = z2 + k1 * std::sqrt(std::fabs(J)) * sgn(J);
    z1 = z1 + T * dz1;
    z2 = z2 + T * k2 * sgn(J);
    q = q + T * std::pow(std::fabs(d), S(2) / S(3)) * sgn(d);
    filter.advance(inputs[k], T);
    explicit_gains.advance(inputs[k], T);
    CAPTURE(k, d, J);
    const S scale = std::fabs(z1) + T * std::fabs(dz1) + tiny<S>();
    REQUIRE_THAT(filter.manifold(), close_to(J, S(64) * eps, S(64) * eps * (std::fabs(d) + T)));
    REQUIRE_THAT(filter.output(), close_to(z1, S(0), S(64) * eps * scale));
    REQUIRE(filter.z1() == filter.output());
    REQUIRE_THAT(filter.z2(), close_to(z2, S(64) * eps, S(4) * eps * T));
    REQUIRE_THAT(filter.integral(), close_to(q, S(64) * eps, S(64) * eps * T));
    REQUIRE_THAT(explicit_gains.output(), close_to(filter.output(), S(0), S(64) * eps * scale));
    REQUIRE_THAT(explicit_gains.z2(), close_to(filter.z2(), S(64) * eps, S(4) * eps * T));
  }
  filter.reset();
  REQUIRE(filter.output() == S(0));
  REQUIRE(filter.z2() == S(0));
  REQUIRE(filter.integral() == S(0));
  REQUIRE(filter.manifold() == S(0));
}

TEST_CASE("NonlinearManifoldFilter: the signs +k1, +k2 drive J -> 0, then z1 -> z3, in finite "
          "time",
          "[filters][nonlinear_manifold_filter][convergence]") {
  // On J = 0, d(z3 − z1)/dt = −c·sig(z3 − z1)^⅔: z1 reaches z3 in finite time as well.
  for (const double x : {1.0, -0.3}) {
    CAPTURE(x);
    const Settling coarse = settle(x, 1e-3, 30.0, 1e-3);
    const Settling fine = settle(x, 5e-4, 30.0, 1e-3);
    CAPTURE(coarse.manifold_time, coarse.output_time, coarse.steady_J, coarse.steady_error,
            fine.manifold_time, fine.output_time, fine.steady_J, fine.steady_error);
    REQUIRE(coarse.manifold_time < 5.0);
    REQUIRE(coarse.output_time < 15.0);
    REQUIRE(coarse.manifold_time <= coarse.output_time);
    // Finite time: the settling times barely move with T.
    REQUIRE_THAT(fine.manifold_time, close_to(coarse.manifold_time, 0.05));
    REQUIRE_THAT(fine.output_time, close_to(coarse.output_time, 0.05));
    REQUIRE(coarse.steady_J < 1e-4);
    REQUIRE(coarse.steady_error < 1e-4);
    REQUIRE(fine.steady_error < coarse.steady_error);
  }
}

TEST_CASE("NonlinearManifoldFilter: the opposite signs would not converge (why the [choice])",
          "[filters][nonlinear_manifold_filter][convergence]") {
  // The extraction's "z1 = z2 − 10 J" read literally is k1 → −k1: the same closed form with
  // negative gains must diverge, which is what makes +k1, +k2 the only sensible reading.
  // The class rejects negative gains, so the literal reading is written out here.
  double z1 = 0.0;
  double z2 = 0.0;
  double q = 0.0;
  constexpr double T = 1e-3;
  double worst = 0.0;
  for (int k = 0; k < 5000 && std::isfinite(z1); ++k) {
    const double d = 1.0 - z1;
    const double J = d + 0.2 * q;
    z1 += T * (z2 - 10.0 * std::copysign(std::sqrt(std::fabs(J)), J));
    z2 += T * (-5.0) * (J > 0.0 ? 1.0 : (J < 0.0 ? -1.0 : 0.0));
    q += T * std::copysign(std::pow(std::fabs(d), 2.0 / 3.0), d);
    worst = std::max(worst, std::fabs(1.0 - z1));
  }
  NonlinearManifoldFilter<double> filter{0.2, 10, 5};
  for (int k = 0; k < 5000; ++k) filter.advance(1.0, T);
  REQUIRE(worst > 10.0);
  REQUIRE(std::fabs(1.0 - filter.output()) < 0.5);
}

TEST_CASE("NonlinearManifoldFilter: a vector signal gives the scalar result per channel",
          "[filters][nonlinear_manifold_filter][vector]") {
  using V = Eigen::Vector2d;
  NonlinearManifoldFilter<V> vec{0.2, 10, 5};
  NonlinearManifoldFilter<double> ch0{0.2, 10, 5};
  NonlinearManifoldFilter<double> ch1{0.2, 10, 5};
  constexpr double T = 1e-3;
  for (int k = 0; k < 3000; ++k) {
    const double t = static_cast<double>(k) * T;
    const V x(std::cos(t), k < 1500 ? -1e-300 : 2.0);
    vec.advance(x, T);
    ch0.advance(x[0], T);
    ch1.advance(x[1], T);
    REQUIRE_THAT(vec.output()[0], close_to(ch0.output(), 1e-12, 1e-15));
    REQUIRE_THAT(vec.output()[1], close_to(ch1.output(), 1e-12, 1e-15));
  }
  REQUIRE_THAT(vec.manifold()[1], close_to(ch1.manifold(), 1e-12, 1e-15));
  REQUIRE_THAT(vec.integral()[0], close_to(ch0.integral(), 1e-12, 1e-15));
}

TEST_CASE("NonlinearManifoldFilter: IntegralClamp limits z2 and q",
          "[filters][nonlinear_manifold_filter]") {
  NonlinearManifoldFilter<double, hosm::IntegralClamp<double>> filter(0.2, 10.0, 5.0,
                                                                      hosm::IntegralClamp{0.01});
  for (int k = 0; k < 100; ++k) filter.advance(1e6, 1e-3);
  REQUIRE(filter.z2() == 0.01);
  REQUIRE(filter.integral() == 0.01);
}

TEMPLATE_TEST_CASE("NonlinearManifoldFilter: invalid gains throw naming the parameter",
                   "[filters][nonlinear_manifold_filter][config]", float, double) {
  using S = TestType;
  using F = NonlinearManifoldFilter<S>;
  for (const S bad : {S(0), S(-1), std::numeric_limits<S>::quiet_NaN(),
                      std::numeric_limits<S>::infinity()}) {
    CAPTURE(bad);
    REQUIRE_THROWS_MATCHES(F(bad, S(10), S(5)), std::invalid_argument,
                           MessageMatches(ContainsSubstring("NonlinearManifoldFilter") &&
                                          ContainsSubstring("'manifold_gain'")));
    REQUIRE_THROWS_MATCHES(F(S(0.2), bad, S(5)), std::invalid_argument,
                           MessageMatches(ContainsSubstring("'k1'")));
    REQUIRE_THROWS_MATCHES(F(S(0.2), S(10), bad), std::invalid_argument,
                           MessageMatches(ContainsSubstring("'k2'")));
    REQUIRE_THROWS_MATCHES((NonlinearManifoldFilter<S, hosm::IntegralClamp<S>>(
                               S(0.2), S(10), S(5), hosm::IntegralClamp<S>{bad})),
                           std::invalid_argument, MessageMatches(ContainsSubstring("'limit'")));
    REQUIRE_FALSE(hosm::try_make<F>(S(0.2), S(10), bad).ok());
  }
  REQUIRE(F::check(S(0.2), S(10), S(5)).ok());
}

TEMPLATE_TEST_CASE("NonlinearManifoldFilter: the channel kernels are channel i of output and "
                   "advance, bit for bit, with and without a clamp",
                   "[filters][nonlinear_manifold_filter][channelwise]", float, double) {
  using V = Eigen::Matrix<TestType, 4, 1>;
  STATIC_REQUIRE(hosm::ChannelwiseFilter<NonlinearManifoldFilter<V>>);
  const auto states = [](const auto& f) {
    return std::vector<V>{f.z1(), f.z2(), f.integral(), f.manifold()};
  };
  const NonlinearManifoldFilter<V> plain(TestType(0.2), TestType(10), TestType(5));
  hosm::test::require_filter_kernels_match(plain, plain, states);
  const NonlinearManifoldFilter<V, hosm::IntegralClamp<TestType>> clamped(
      TestType(0.2), TestType(10), TestType(5), hosm::IntegralClamp{TestType(0.05)});
  hosm::test::require_filter_kernels_match(clamped, clamped, states);
}
