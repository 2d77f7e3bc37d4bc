// Tests for hosm/controllers/integral_law.hpp: the integral law family
// u = −k1·φ1(σ) − k2·∫φ2(σ)dτ as one template. SmoothPI, SuperTwisting and
// GeneralizedSuperTwisting are its instances; a shape written here (a linear PI,
// φ1 = φ2 = σ) checks that a user-defined shape gets the whole law from the template.

#include <hosm/controllers/generalized_super_twisting.hpp>
#include <hosm/controllers/integral_law.hpp>
#include <hosm/controllers/smooth_pi.hpp>
#include <hosm/controllers/super_twisting.hpp>
#include <hosm/core/concepts.hpp>
#include <hosm/core/config_error.hpp>
#include <hosm/core/gain.hpp>
#include <hosm/core/integral_clamp.hpp>
#include <hosm/core/sample.hpp>
#include <hosm/core/tuning.hpp>

#include "../support/channelwise.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_exception.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <Eigen/Core>

#include <cmath>
#include <concepts>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::MessageMatches;
using hosm::IntegralLaw;
using hosm::Sample;

/// A user-defined shape: the linear PI law u = −kp·σ − ki·∫σdτ (φ1 = φ2 = σ), its gains one
/// per channel (or one for all).
template <hosm::Signal V>
struct LinearPIShape {
  using signal_type = V;
  using scalar_type = hosm::scalar_of<V>;
  using S = scalar_type;
  struct Gains {
    hosm::Gain<V> kp;
    hosm::Gain<V> ki;
    [[nodiscard]] hosm::ConfigStatus check() const noexcept {
      return hosm::config::first_error(hosm::config::positive("LinearPI", "kp", kp),
                                       hosm::config::positive("LinearPI", "ki", ki));
    }
    bool operator==(const Gains&) const = default;
  };
  [[nodiscard]] static S k1(const Gains& g, int i) noexcept { return hosm::channel(g.kp, i); }
  [[nodiscard]] static S k2(const Gains& g, int i) noexcept { return hosm::channel(g.ki, i); }
  [[nodiscard]] static S phi1(const Gains&, int, S sigma) noexcept { return sigma; }
  [[nodiscard]] static S phi2(const Gains&, int, S sigma) noexcept { return sigma; }
};

/// Not a shape: no φ2.
struct ShapeWithoutPhi2 {
  using signal_type = double;
  using scalar_type = double;
  struct Gains {
    double k;
    [[nodiscard]] hosm::ConfigStatus check() const noexcept { return hosm::config::ok; }
    bool operator==(const Gains&) const = default;
  };
  static double k1(const Gains& g, int) noexcept { return g.k; }
  static double k2(const Gains& g, int) noexcept { return g.k; }
  static double phi1(const Gains&, int, double s) noexcept { return s; }
};

template <class V>
using LinearPI = IntegralLaw<V, LinearPIShape<V>>;

static_assert(hosm::IntegralLawShape<hosm::SmoothPIShape<double>>);
static_assert(hosm::IntegralLawShape<hosm::SuperTwistingShape<float>>);
static_assert(hosm::IntegralLawShape<hosm::GeneralizedSuperTwistingShape<double>>);
static_assert(hosm::IntegralLawShape<LinearPIShape<float>>);
static_assert(!hosm::IntegralLawShape<ShapeWithoutPhi2>);
static_assert(!hosm::IntegralLawShape<double>);

// The named instances are the template: each derives from IntegralLaw with its shape and
// shares its Gains and State types.
template <class Named, class Shape, class Clamp>
constexpr bool is_instance =
    std::derived_from<Named, IntegralLaw<typename Named::signal_type, Shape, Clamp>> &&
    std::same_as<typename Named::Gains, typename Shape::Gains> &&
    std::same_as<typename Named::State,
                 typename IntegralLaw<typename Named::signal_type, Shape, Clamp>::State>;
static_assert(is_instance<hosm::SmoothPI<double>, hosm::SmoothPIShape<double>, hosm::NoIntegralClamp>);
static_assert(is_instance<hosm::SmoothPI<Eigen::Vector3f, hosm::IntegralClamp<float>>,
                          hosm::SmoothPIShape<Eigen::Vector3f>, hosm::IntegralClamp<float>>);
static_assert(is_instance<hosm::SuperTwisting<float>, hosm::SuperTwistingShape<float>,
                          hosm::NoIntegralClamp>);
static_assert(is_instance<hosm::GeneralizedSuperTwisting<Eigen::Vector2d>,
                          hosm::GeneralizedSuperTwistingShape<Eigen::Vector2d>,
                          hosm::NoIntegralClamp>);
static_assert(!std::derived_from<hosm::SmoothPI<double>,
                                 IntegralLaw<double, hosm::SuperTwistingShape<double>>>);

// A user-defined instance is a complete law.
static_assert(hosm::ControlLaw<LinearPI<double>>);
static_assert(hosm::ChannelwiseLaw<LinearPI<Eigen::Vector4f>>);
static_assert(hosm::Tunable<LinearPI<float>>);
static_assert(hosm::Restorable<LinearPI<Eigen::Vector2d>>);
static_assert(hosm::Tunable<hosm::SmoothPI<double>> && hosm::Restorable<hosm::SmoothPI<double>>);

}  // namespace

TEMPLATE_TEST_CASE("IntegralLaw: a user-defined shape gives u = -kp*sigma - ki*sum(T*sigma)",
                   "[controllers][integral_law]", float, double) {
  using S = TestType;
  const S kp = S(2);
  const S ki = S(3);
  const S T = S(0.01);
  LinearPI<S> law({kp, ki});
  S integral = S(0);
  const std::vector<S> sigmas{S(0.5), S(-0.25), S(1.5), S(0), S(-2)};
  for (std::size_t k = 0; k < sigmas.size(); ++k) {
    const Sample<S> s{static_cast<std::int64_t>(k), T * static_cast<S>(k), sigmas[k], T};
    const S expected = -kp * sigmas[k] - ki * integral;
    CHECK(law.output(s) == expected);
    law.advance(s, expected);
    integral = integral + T * sigmas[k];
    CHECK(law.integral() == integral);
  }
  law.reset();
  CHECK(law.integral() == S(0));
}

TEST_CASE("IntegralLaw: a named instance and the bare template step bit for bit alike",
          "[controllers][integral_law]") {
  using V = Eigen::Vector4d;
  hosm::SmoothPI<V> named(0.05, 5.0);
  IntegralLaw<V, hosm::SmoothPIShape<V>> bare({0.05, 5.0});
  hosm::GeneralizedSuperTwisting<V> gst(3.5, 6.0, 1.0, 0.5);
  IntegralLaw<V, hosm::GeneralizedSuperTwistingShape<V>> bare_gst({3.5, 6.0, 1.0, 0.5});
  for (const V& sigma : hosm::test::kernel_sigmas<double>(200)) {
    const Sample<V> s{0, 0.0, sigma, 1e-3};
    const V u = named.output(s);
    REQUIRE(hosm::test::same_bits(u, bare.output(s)));
    REQUIRE(hosm::test::same_bits(gst.output(s), bare_gst.output(s)));
    named.advance(s, u);
    bare.advance(s, u);
    gst.advance(s, u);
    bare_gst.advance(s, u);
    REQUIRE(hosm::test::same_bits(named.integral(), bare.integral()));
    REQUIRE(hosm::test::same_bits(gst.integral(), bare_gst.integral()));
  }
}

TEMPLATE_TEST_CASE("IntegralLaw: the channel kernels of a user-defined shape are channel i of "
                   "output and advance with and without a clamp",
                   "[controllers][integral_law][channelwise]", float, double) {
  using V = Eigen::Matrix<TestType, 4, 1>;
  const auto states = [](const auto& law) { return std::vector<V>{law.integral()}; };
  const LinearPI<V> plain({TestType(2), TestType(3)});
  hosm::test::require_law_kernels_match(plain, plain, states);
  const IntegralLaw<V, LinearPIShape<V>, hosm::IntegralClamp<TestType>> clamped(
      {TestType(2), TestType(3)}, hosm::IntegralClamp{TestType(0.01)});
  hosm::test::require_law_kernels_match(clamped, clamped, states);
}

TEST_CASE("IntegralLaw: the clamp limits the integral of a user-defined shape",
          "[controllers][integral_law][clamp]") {
  IntegralLaw<double, LinearPIShape<double>, hosm::IntegralClamp<double>> law(
      {1.0, 1.0}, hosm::IntegralClamp{0.05});
  for (int k = 0; k < 100; ++k) law.advance(Sample<double>{k, 0.0, 10.0, 0.01}, 0.0);
  CHECK(law.integral() == 0.05);
  CHECK(law.clamp().limit == 0.05);
  for (int k = 0; k < 100; ++k) law.advance(Sample<double>{k, 0.0, -10.0, 0.01}, 0.0);
  CHECK(law.integral() == -0.05);
}

TEST_CASE("IntegralLaw: bad gains are rejected naming the shape's parameter",
          "[controllers][integral_law][config]") {
  using L = LinearPI<double>;
  CHECK_THROWS_MATCHES(L({2.0, -1.0}), std::invalid_argument,
                       MessageMatches(ContainsSubstring("LinearPI") && ContainsSubstring("ki")));
  CHECK(L::check({0.0, 1.0}).parameter == std::string("kp"));
  CHECK(L::check({1.0, 1.0}, hosm::NoIntegralClamp{}).ok());
  const auto made = hosm::try_make<L>(L::Gains{1.0, std::nan("")});
  REQUIRE_FALSE(made.ok());
  CHECK(made.error().parameter == std::string("ki"));
  using C = IntegralLaw<double, LinearPIShape<double>, hosm::IntegralClamp<double>>;
  CHECK(C::check({1.0, 1.0}, hosm::IntegralClamp{-1.0}).parameter == std::string("limit"));
}

TEST_CASE("IntegralLaw: set_gains keeps the integral and rejects bad gains without a change",
          "[controllers][integral_law][tuning]") {
  LinearPI<double> law({2.0, 3.0});
  law.advance(Sample<double>{0, 0.0, 1.0, 0.5}, 0.0);
  const double integral = law.integral();
  REQUIRE(integral == 0.5);
  CHECK_FALSE(law.set_gains({-1.0, 4.0}).ok());
  CHECK(law.gains() == LinearPI<double>::Gains{2.0, 3.0});
  REQUIRE(law.set_gains({1.0, 4.0}).ok());
  CHECK(law.integral() == integral);
  CHECK(law.output(Sample<double>{1, 0.5, 2.0, 0.5}) == -1.0 * 2.0 - 4.0 * 0.5);
  const auto snapshot = law.state();
  law.advance(Sample<double>{1, 0.5, 2.0, 0.5}, 0.0);
  CHECK(law.integral() == 1.5);
  law.set_state(snapshot);
  CHECK(law.integral() == 0.5);
}

TEST_CASE("IntegralLaw: a vector law of a user-defined shape equals scalar laws channel by channel",
          "[controllers][integral_law][channelwise]") {
  using V = Eigen::Matrix<double, 8, 1>;
  LinearPI<V> law({2.0, 3.0});
  std::vector<LinearPI<double>> channels(8, LinearPI<double>({2.0, 3.0}));
  V sigma;
  for (int i = 0; i < 8; ++i) sigma(i) = 0.1 * (i - 4);
  for (int k = 0; k < 5; ++k) {
    const Sample<V> s{k, 1e-3 * k, sigma, 1e-3};
    const V u = law.output(s);
    V by_scalars;
    for (int i = 0; i < 8; ++i) {
      const auto c = static_cast<std::size_t>(i);
      const Sample<double> si{k, 1e-3 * k, sigma(i), 1e-3};
      by_scalars(i) = channels[c].output(si);
      channels[c].advance(si, by_scalars(i));
    }
    REQUIRE(hosm::test::same_bits(u, by_scalars));
    law.advance(s, u);
    sigma = V(0.5 * sigma + V::Constant(0.01));
  }
}
