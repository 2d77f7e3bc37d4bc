// Tests for hosm/controllers/super_twisting.hpp: eq. (6),
// u = −ρ1·sig(σ)^½ − ρ0·∫sign(σ)dτ, with the integral stepped by forward Euler at T.

#include <hosm/controllers/sampled_controller.hpp>
#include <hosm/controllers/super_twisting.hpp>
#include <hosm/core/concepts.hpp>
#include <hosm/core/integral_clamp.hpp>
#include <hosm/plants/sliding_variable_plant.hpp>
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
using hosm::SuperTwisting;
using hosm::test::close_to;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::MessageMatches;

/// f = sin t: |df/dt| ≤ 1, below ρ0.
struct SineDisturbance {
  template <hosm::Signal V>
  V operator()(const V&, hosm::scalar_of<V> t) const noexcept {
    return hosm::constant_signal<V>(std::sin(t));
  }
};

static_assert(hosm::ControlLaw<SuperTwisting<double>>);
static_assert(hosm::ControlLaw<SuperTwisting<float, hosm::IntegralClamp<float>>>);
static_assert(hosm::ControlLaw<SuperTwisting<Eigen::Vector2d>>);

}  // namespace

TEMPLATE_TEST_CASE("SuperTwisting: output and integral equal the closed form along a sequence",
                   "[controllers][super_twisting]", float, double) {
  using S = TestType;
  const S rho1 = S(1.05);
  const S rho0 = S(1.4);
  const S T = S(1e-3);
  // σ_k chosen to visit 0 (sign 0: the integral must not move), tiny and negative values.
  const std::array<S, 10> sigmas{S(0.3), S(-2), S(0),    tiny<S>(), -tiny<S>(),
                                 S(0),   S(1), S(-1e-6), S(4),      -S(0)};
  SuperTwisting<S> law(rho1, rho0);
  REQUIRE(law.rho1() == rho1);
  REQUIRE(law.rho0() == rho0);
  S w = S(0);  // w_k by hand: w_{k+1} = w_k + T·sign(σ_k)
  for (std::size_t k = 0; k < sigmas.size(); ++k) {
    const S sigma = sigmas[k];
    CAPTURE(k, sigma, w);
    const Sample<S> s{static_cast<std::int64_t>(k), static_cast<S>(k) * T, sigma, T};
    const S expected = -rho1 * std::sqrt(std::fabs(sigma)) * sgn(sigma) - rho0 * w;
    REQUIRE_THAT(law.output(s), close_to(expected, S(64) * std::numeric_limits<S>::epsilon(),
                                         S(4) * std::numeric_limits<S>::epsilon() * T));
    law.advance(s, S(123));  // the applied control plays no role in eq. (6)
    w = w + T * sgn(sigma);
    REQUIRE_THAT(law.integral(), close_to(w, S(16) * std::numeric_limits<S>::epsilon(),
                                          std::numeric_limits<S>::epsilon() * T));
  }
  // The integral steps by exactly ±T or 0: after +,−,0,+,−,0,+,−,+,0 it is back to +T.
  REQUIRE_THAT(law.integral(), close_to(T, S(1e-5)));
  law.reset();
  REQUIRE(law.integral() == S(0));
  REQUIRE(law.output(Sample<S>{0, S(0), S(0), T}) == S(0));
}

TEST_CASE("SuperTwisting: the Gains constructor (README Design) is the positional one",
          "[controllers][super_twisting]") {
  SuperTwisting<double> from_gains({.rho1 = 1.5, .rho0 = 1.1});
  SuperTwisting<double> positional(1.5, 1.1);
  CHECK(from_gains.gains() == positional.gains());
  for (int k = 0; k < 5; ++k) {
    const Sample<double> s{k, 0.01 * k, 0.3 - 0.2 * k, 0.01};
    CHECK(from_gains.output(s) == positional.output(s));
    from_gains.advance(s, 0.0);
    positional.advance(s, 0.0);
  }
  CHECK(from_gains.state() == positional.state());
  CHECK_THROWS_WITH((SuperTwisting<double>({.rho1 = 1.5, .rho0 = -1.0})),
                    Catch::Matchers::ContainsSubstring("rho0"));
}

TEST_CASE("SuperTwisting: the integral uses the sample's own period",
          "[controllers][super_twisting]") {
  SuperTwisting<double> law(1.0, 2.0);
  law.advance(Sample<double>{0, 0.0, 0.5, 0.01}, 0.0);
  law.advance(Sample<double>{1, 0.01, 0.5, 0.02}, 0.0);
  REQUIRE_THAT(law.integral(), close_to(0.03));
  REQUIRE_THAT(law.output(Sample<double>{2, 0.03, 0.0, 0.02}), close_to(-2.0 * 0.03));
}

TEST_CASE("SuperTwisting: IntegralClamp limits w to [-limit, limit]",
          "[controllers][super_twisting][clamp]") {
  SuperTwisting<double, hosm::IntegralClamp<double>> law(1.0, 2.0, hosm::IntegralClamp{0.005});
  for (int k = 0; k < 20; ++k) law.advance(Sample<double>{k, 0.0, 1.0, 1e-3}, 0.0);
  REQUIRE(law.integral() == 0.005);
  for (int k = 0; k < 3; ++k) law.advance(Sample<double>{k, 0.0, -1.0, 1e-3}, 0.0);
  REQUIRE_THAT(law.integral(), close_to(0.002, 1e-12));
  for (int k = 0; k < 20; ++k) law.advance(Sample<double>{k, 0.0, -1.0, 1e-3}, 0.0);
  REQUIRE(law.integral() == -0.005);
  REQUIRE_THAT(law.output(Sample<double>{0, 0.0, 0.0, 1e-3}), close_to(0.01));
}

TEST_CASE("SuperTwisting: a vector signal gives the scalar result per channel",
          "[controllers][super_twisting][vector]") {
  SuperTwisting<Eigen::Vector2d> vec(1.05, 1.4);
  SuperTwisting<double> ch0(1.05, 1.4);
  SuperTwisting<double> ch1(1.05, 1.4);
  const std::array<Eigen::Vector2d, 4> sigmas{
      Eigen::Vector2d(0.5, -1e-300), Eigen::Vector2d(-0.25, 0.0), Eigen::Vector2d(0.0, 3.0),
      Eigen::Vector2d(1e-9, -2.0)};
  for (std::size_t k = 0; k < sigmas.size(); ++k) {
    const auto& sig = sigmas[k];
    const auto idx = static_cast<std::int64_t>(k);
    const Eigen::Vector2d u = vec.output(Sample<Eigen::Vector2d>{idx, 0.0, sig, 1e-3});
    CAPTURE(k);
    REQUIRE_THAT(u[0], close_to(ch0.output(Sample<double>{idx, 0.0, sig[0], 1e-3}), 1e-12, 1e-15));
    REQUIRE_THAT(u[1], close_to(ch1.output(Sample<double>{idx, 0.0, sig[1], 1e-3}), 1e-12, 1e-15));
    vec.advance(Sample<Eigen::Vector2d>{idx, 0.0, sig, 1e-3}, u);
    ch0.advance(Sample<double>{idx, 0.0, sig[0], 1e-3}, u[0]);
    ch1.advance(Sample<double>{idx, 0.0, sig[1], 1e-3}, u[1]);
  }
  REQUIRE_THAT(vec.integral()[0], close_to(ch0.integral(), 1e-12, 1e-15));
  REQUIRE_THAT(vec.integral()[1], close_to(ch1.integral(), 1e-12, 1e-15));
}

TEST_CASE("SuperTwisting: second-order real sliding, max|sigma| = O(T^2) under sampling",
          "[controllers][super_twisting][closed_loop]") {
  // dσ/dt = sin t + u with |df/dt| ≤ 1 < ρ0: after the finite-time transient σ stays in a
  // band that shrinks about fourfold when T halves (paper, Section VII, Figs. 6–7).
  double coarse = 0.0;
  for (const double T : {2e-3, 1e-3}) {
    CAPTURE(T);
    hosm::SlidingVariablePlant<double, SineDisturbance> plant(0.5);
    hosm::SampledDataLoop loop(plant, hosm::sampled(SuperTwisting<double>(1.5, 2.0), T), 10);
    double band = 0.0;
    loop.run(20.0, [&](const auto& s) {
      if (s.time >= 10.0) band = std::max(band, std::fabs(s.sigma));
    });
    CAPTURE(band);
    REQUIRE(band < 20.0 * T * T);
    if (coarse > 0.0) REQUIRE(coarse / band > 3.0);
    coarse = band;
  }
}

TEMPLATE_TEST_CASE("SuperTwisting: invalid rho1/rho0 throw naming the parameter",
                   "[controllers][super_twisting][config]", float, double) {
  using S = TestType;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S inf = std::numeric_limits<S>::infinity();
  for (const S bad : {S(0), S(-1), nan, inf}) {
    CAPTURE(bad);
    REQUIRE_THROWS_MATCHES(SuperTwisting<S>(bad, S(1)), std::invalid_argument,
                           MessageMatches(ContainsSubstring("SuperTwisting") &&
                                          ContainsSubstring("'rho1'")));
    REQUIRE_THROWS_MATCHES(SuperTwisting<S>(S(1), bad), std::invalid_argument,
                           MessageMatches(ContainsSubstring("SuperTwisting") &&
                                          ContainsSubstring("'rho0'")));
    REQUIRE_THROWS_MATCHES(
        (SuperTwisting<S, hosm::IntegralClamp<S>>(S(1), S(1), hosm::IntegralClamp<S>{bad})),
        std::invalid_argument, MessageMatches(ContainsSubstring("'limit'")));
  }
  REQUIRE(SuperTwisting<S>::check(S(1.05), S(1.4)).ok());
  REQUIRE(hosm::try_make<SuperTwisting<S>>(S(1.05), S(1.4)).ok());
  REQUIRE_FALSE(hosm::try_make<SuperTwisting<S>>(S(1.05), S(-1.4)).ok());
}

TEMPLATE_TEST_CASE("SuperTwisting: the channel kernels are channel i of output and advance, bit "
                   "for bit, with and without an integral clamp",
                   "[controllers][super_twisting][channelwise]", float, double) {
  using V = Eigen::Matrix<TestType, 4, 1>;
  STATIC_REQUIRE(hosm::ChannelwiseLaw<SuperTwisting<V>>);
  const auto states = [](const auto& law) { return std::vector<V>{law.integral()}; };
  const SuperTwisting<V> plain(TestType(1.05), TestType(1.4));
  hosm::test::require_law_kernels_match(plain, plain, states);
  const SuperTwisting<V, hosm::IntegralClamp<TestType>> clamped(
      TestType(1.05), TestType(1.4), hosm::IntegralClamp{TestType(0.05)});
  hosm::test::require_law_kernels_match(clamped, clamped, states);
}
