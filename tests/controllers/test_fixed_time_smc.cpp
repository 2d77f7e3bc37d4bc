// Tests for hosm/controllers/fixed_time_smc.hpp: u = −k1·⌊σ⌉^α − k2·⌊σ⌉^β − k3·sign σ
// (Polyakov 2012), its settling-time bound and the sampled loop against it.

#include <hosm/controllers/fixed_time_smc.hpp>
#include <hosm/controllers/sampled_controller.hpp>
#include <hosm/controllers/stability.hpp>
#include <hosm/core/concepts.hpp>
#include <hosm/plants/sliding_variable_plant.hpp>
#include <hosm/sim/sampled_data_loop.hpp>

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <string>

namespace {
using hosm::FixedTimeSMC;
using hosm::Sample;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

static_assert(hosm::ControlLaw<FixedTimeSMC<double>>);
static_assert(hosm::ControlLaw<FixedTimeSMC<float>>);
static_assert(hosm::ControlLaw<FixedTimeSMC<Eigen::Vector3d>>);

/// f = 0.4·sin(t) on every channel: |f| ≤ 0.4 < k3 = 0.5.
struct SineDisturbance {
  template <hosm::Signal V>
  [[nodiscard]] V operator()(const V& sigma, hosm::scalar_of<V> t) const noexcept {
    const auto f = hosm::scalar_of<V>(0.4) * std::sin(t);
    return hosm::map_channels(sigma, [f](auto) noexcept { return f; });
  }
};

/// The band the explicit sampled loop keeps once σ has crossed 0: a crossing from |σ_k| ≤ b
/// lands at |σ_{k+1}| ≤ T·(k1·b^α + k2·b^β + k3 + f_max) (the held control and the disturbance
/// over one period), so b is the fixed point of that map (iterated from 1; a contraction for
/// small T); the tests allow twice it.
template <class S>
S sampled_band(const typename FixedTimeSMC<S>::Gains& g, S T, S f_max) {
  double b = 1.0;
  for (int i = 0; i < 200; ++i)
    b = static_cast<double>(T) * (static_cast<double>(g.k1) * std::pow(b, static_cast<double>(g.alpha)) +
                                  static_cast<double>(g.k2) * std::pow(b, static_cast<double>(g.beta)) +
                                  static_cast<double>(g.k3 + f_max));
  return static_cast<S>(2.0 * b);
}

/// The reaching time of |σ| ≤ band on every channel, and the largest |σ| after it (until t_end),
/// of the sampled loop (explicit Euler plant step at the controller's period: the plant is
/// dσ/dt = u + f, integrated exactly for the held u up to the O(T²) of f).
struct Reach {
  double time = -1.0;     ///< first t_k with max|σ_k| ≤ band (−1: never)
  double max_after = 0.0; ///< max|σ_k| for t_k ≥ time
};
template <class V, class Disturbance>
Reach reach(const FixedTimeSMC<V>& law, V sigma0, hosm::scalar_of<V> T, hosm::scalar_of<V> band,
            hosm::scalar_of<V> t_end, Disturbance f) {
  using S = hosm::scalar_of<V>;
  auto loop = hosm::make_loop(hosm::SlidingVariablePlant<V, Disturbance>(sigma0, f),
                              hosm::sampled(law, T), 1);
  Reach r;
  loop.run(t_end, [&](const auto& s) {
    double m = 0.0;
    for (int i = 0; i < hosm::channels_of<V>; ++i)
      m = std::fmax(m, static_cast<double>(std::fabs(hosm::channel(s.sigma, i))));
    if (r.time < 0.0 && m <= static_cast<double>(band)) r.time = static_cast<double>(s.time);
    if (r.time >= 0.0) r.max_after = std::fmax(r.max_after, m);
  });
  (void)S{};
  return r;
}
}  // namespace

TEMPLATE_TEST_CASE("FixedTimeSMC: closed form at chosen sigma", "[controllers][fixed_time_smc]",
                   float, double) {
  using S = TestType;
  const FixedTimeSMC<S> law(S(2), S(0.5), S(0.3), S(0.5), S(1.5));
  // σ = 4: −2·2 − 0.5·8 − 0.3 = −8.3; σ = −0.25: 2·0.5 + 0.5·0.125 + 0.3 = 1.3625; σ = 0: 0.
  CHECK_THAT(law.output(Sample<S>{0, S(0), S(4), S(1e-3)}), WithinRel(S(-8.3), S(1e-6)));
  CHECK_THAT(law.output(Sample<S>{0, S(0), S(-0.25), S(1e-3)}), WithinRel(S(1.3625), S(1e-6)));
  CHECK(law.output(Sample<S>{0, S(0), S(0), S(1e-3)}) == S(0));
  // Exponents off sig's exact paths (pow): α = 0.7, β = 2.2 at σ = 3.
  const FixedTimeSMC<S> other(S(1), S(1), S(0), S(0.7), S(2.2));
  const double expected = -(std::pow(3.0, 0.7) + std::pow(3.0, 2.2));
  CHECK_THAT(other.output(Sample<S>{0, S(0), S(3), S(1e-3)}), WithinRel(S(expected), S(1e-5)));
  // Odd: u(−σ) = −u(σ).
  CHECK(other.output(Sample<S>{0, S(0), S(-3), S(1e-3)}) ==
        -other.output(Sample<S>{0, S(0), S(3), S(1e-3)}));
}

TEMPLATE_TEST_CASE("FixedTimeSMC: settling-time bounds and the sampled escape radius",
                   "[controllers][fixed_time_smc]", float, double) {
  using S = TestType;
  // T_max = 1/(k1(1−α)) + 1/(k2(β−1)) = 1/(2·0.5) + 1/(0.5·0.5) = 5.
  const FixedTimeSMC<S> law(S(2), S(0.5), S(0), S(0.5), S(1.5));
  CHECK_THAT(law.settling_time_bound(), WithinRel(S(5), S(1e-6)));
  // α = 1 − 1/μ, β = 1 + 1/μ with μ = 2: π·2/(2·√(2·0.5)) = π, below T_max.
  CHECK_THAT(law.symmetric_settling_time_bound(), WithinRel(S(3.14159265358979), S(1e-6)));
  CHECK(law.symmetric_settling_time_bound() < law.settling_time_bound());
  const FixedTimeSMC<S> asymmetric(S(2), S(0.5), S(0), S(0.5), S(2));
  CHECK(std::isnan(asymmetric.symmetric_settling_time_bound()));
  // (2/(k2·T))^{1/(β−1)} = (2/(0.5·0.01))² = 160000.
  CHECK_THAT(law.sampled_escape_radius(S(0.01)), WithinRel(S(160000), S(1e-5)));
}

TEST_CASE("FixedTimeSMC: gains are rejected naming the parameter and its value",
          "[controllers][fixed_time_smc]") {
  using G = FixedTimeSMC<double>::Gains;
  const auto rejected = [](const G& g, const char* name, double value) {
    const hosm::ConfigStatus s = g.check();
    REQUIRE_FALSE(s.ok());
    CHECK(std::string(s.parameter) == name);
    if (std::isnan(value)) {
      CHECK(std::isnan(s.value));
    } else {
      CHECK(s.value == value);
    }
    CHECK_THAT(s.message(), Catch::Matchers::ContainsSubstring(std::string("'") + name + "'"));
    CHECK_FALSE(FixedTimeSMC<double>::check(g.k1, g.k2, g.k3, g.alpha, g.beta).ok());
    CHECK_THROWS_AS(FixedTimeSMC<double>(g.k1, g.k2, g.k3, g.alpha, g.beta), std::invalid_argument);
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  rejected({0.0, 1.0, 0.0, 0.5, 1.5}, "k1", 0.0);
  rejected({1.0, nan, 0.0, 0.5, 1.5}, "k2", nan);
  rejected({1.0, 1.0, -0.1, 0.5, 1.5}, "k3", -0.1);
  rejected({1.0, 1.0, 0.0, 1.0, 1.5}, "alpha", 1.0);
  rejected({1.0, 1.0, 0.0, 0.0, 1.5}, "alpha", 0.0);
  rejected({1.0, 1.0, 0.0, 0.5, 1.0}, "beta", 1.0);
  rejected({1.0, 1.0, 0.0, 0.5, std::numeric_limits<double>::infinity()}, "beta",
           std::numeric_limits<double>::infinity());
  CHECK(G{1.0, 1.0, 0.0, 0.5, 1.5}.check().ok());  // k3 = 0 allowed
  FixedTimeSMC<double> law(1.0, 1.0, 0.0, 0.5, 1.5);
  CHECK_FALSE(law.set_gains({1.0, 1.0, 0.0, 0.5, 0.5}).ok());
  CHECK(law.gains() == G{1.0, 1.0, 0.0, 0.5, 1.5});
}

TEMPLATE_TEST_CASE("FixedTimeSMC: the sampled loop settles within the bound from every sigma0 in "
                   "1e-3 to 1e6",
                   "[controllers][fixed_time_smc]", float, double) {
  using S = TestType;
  // k1 = k2 = 1, α = ½, β = 3/2: T_max = 2 + 2 = 4 s whatever σ0; |f| ≤ 0.4 < k3 = 0.5.
  // T = 1e-4 keeps k2·T·|σ0|^{β−1} ≤ 0.1 at σ0 = 1e6 (escape radius 2e8).
  const S T = S(1e-4);
  const FixedTimeSMC<S> law(S(1), S(1), S(0.5), S(0.5), S(1.5));
  const S bound = law.settling_time_bound();
  REQUIRE_THAT(bound, WithinRel(S(4), S(1e-6)));
  REQUIRE(law.sampled_escape_radius(T) > S(1e7));
  const S band = sampled_band<S>(law.gains(), T, S(0.4));
  CAPTURE(band);
  REQUIRE(band < S(2e-4));
  double slowest = 0.0;
  for (int e = -3; e <= 6; ++e) {
    for (const double sign : {1.0, -1.0}) {
      const S sigma0 = S(sign * std::pow(10.0, e));
      CAPTURE(sigma0);
      const Reach r = reach(law, sigma0, T, band, bound + S(0.5), SineDisturbance{});
      REQUIRE(r.time >= 0.0);
      CHECK(r.time <= static_cast<double>(bound) + 5.0 * static_cast<double>(T));
      CHECK(r.max_after <= static_cast<double>(band));
      slowest = std::fmax(slowest, r.time);
    }
  }
  // The point of fixed time: the slowest σ0 (1e6) still takes less than the bound.
  CHECK(slowest < static_cast<double>(bound));
  CHECK(slowest > 0.6 * static_cast<double>(bound));  // 2.56 s measured: the bound is not vacuous
}

TEST_CASE("FixedTimeSMC: without disturbance the sampled reaching time follows the exact "
          "continuous one",
          "[controllers][fixed_time_smc]") {
  // k3 = 0, f = 0, μ = 2: t(σ0 → b) = μ/√(k1k2)·(arctan(√(k2/k1)·σ0^{1/μ}) − arctan(√(k2/k1)·b^{1/μ})).
  const double T = 1e-4, k1 = 2.0, k2 = 0.5, mu = 2.0;
  const FixedTimeSMC<double> law(k1, k2, 0.0, 0.5, 1.5);
  const double band = 1e-3;
  for (const double sigma0 : {1e-2, 1.0, 1e2, 1e4, 1e6}) {
    CAPTURE(sigma0);
    const double r = std::sqrt(k2 / k1);
    const double exact = mu / std::sqrt(k1 * k2) *
                         (std::atan(r * std::pow(sigma0, 1.0 / mu)) - std::atan(r * std::pow(band, 1.0 / mu)));
    const Reach got = reach(law, sigma0, T, band, 4.0, hosm::ZeroDisturbance{});
    REQUIRE(got.time >= 0.0);
    CHECK_THAT(got.time, WithinAbs(exact, 2e-3));
    CHECK(got.time <= law.symmetric_settling_time_bound());
  }
}

TEST_CASE("FixedTimeSMC: a fixed-size vector settles every channel within the bound",
          "[controllers][fixed_time_smc]") {
  using V = Eigen::Vector3d;
  const double T = 1e-4;
  const FixedTimeSMC<V> law(1.0, 1.0, 0.5, 0.5, 1.5);
  const double band = sampled_band<double>({1.0, 1.0, 0.5, 0.5, 1.5}, T, 0.4);
  const Reach r = reach(law, V(1e-3, -1.0, 1e6), T, band, 4.5, SineDisturbance{});
  REQUIRE(r.time >= 0.0);
  CHECK(r.time <= law.settling_time_bound() + 5.0 * T);
  CHECK(r.max_after <= band);
}

TEST_CASE("FixedTimeSMC: beyond the escape radius the sampled loop diverges and "
          "check_stability says so",
          "[controllers][fixed_time_smc]") {
  const double T = 1e-2;
  const FixedTimeSMC<double> law(1.0, 1.0, 0.0, 0.5, 1.5);
  const double radius = law.sampled_escape_radius(T);  // (2/0.01)² = 40000
  REQUIRE_THAT(radius, WithinRel(40000.0, 1e-12));
  // Inside (a quarter of it) the loop settles; outside (twice it) |σ| grows from sample to sample.
  CHECK(reach(law, 0.25 * radius, T, 0.1, 6.0, hosm::ZeroDisturbance{}).time >= 0.0);
  auto loop = hosm::make_loop(hosm::SlidingVariablePlant<double, hosm::ZeroDisturbance>(2.0 * radius),
                              hosm::sampled(law, T), 1);
  double previous = 2.0 * radius;
  bool grows = true;
  loop.run(5 * T, [&](const auto& s) {
    if (s.index > 0) grows = grows && std::fabs(s.sigma) > previous;
    previous = std::fabs(s.sigma);
  });
  CHECK(grows);
  const hosm::StabilityReport report = hosm::check_stability(law, T);
  REQUIRE(report.warnings.size() == 1);
  CHECK_THAT(report.warnings[0], Catch::Matchers::ContainsSubstring("FixedTimeSMC"));
  CHECK_THAT(report.warnings[0], Catch::Matchers::ContainsSubstring("40000"));
}
