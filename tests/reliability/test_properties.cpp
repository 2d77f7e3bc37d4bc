// Seeded property tests of the eq. 14 closed loop (Catch2 generators).
//
// Each case draws, from a fixed seed (HOSM_SEED, default 20030906) and its own index:
//   gains in valid ranges around the paper's (k ∈ [5, 20], α1 ∈ [0.01, 0.5], α0 ∈ [1, 10],
//   observer ρ0 ∈ [2, 5], ρ1 = c·√ρ0 with c ∈ [1.2, 2] — the paper has k = 10, α1 = 0.05,
//   α0 = 5, ρ0 = 4, ρ1 = 3 = 1.5·√4);
//   σ(0) ∈ [−10, 10];
//   a smooth disturbance f(t) = b + a1·sin(ω1·t + φ1) + a2·sin(ω2·t + φ2), b ∈ [−2, 2],
//   ω ∈ [0.1, 2], with |df/dt| ≤ min(1.5, ρ0/2) (below the observer gain ρ0, eq. 12) and
//   |d²f/dt²| ≤ 1.5 (below the filter's λ0 = 2, eq. 16: the super-twisting filter tracks f̂
//   only when its second derivative is below λ0).
// Then it runs the sampled-data loop (T = 1e-3, 10 Euler sub-steps, 14 s) and checks:
//   - no non-finite value anywhere (σ, u, every controller state) at any sample;
//   - bounded: |σ(t)| ≤ |σ(0)| + 1 and |u| ≤ 10·k·(|σ(0)| + 1) throughout;
//   - converged: max |σ| over [12, 14] s ≤ 1e-4 = 100·T² (the paper's gains reach ~1e-6;
//     over these ranges the worst of 3000 cases was 5e-5, the slowest settled at 10.6 s).
//
// Case count: HOSM_PROPERTY_CASES (default 1000). The seed is fixed, not Catch2's (which is
// random per run unless --rng-seed is given, and ctest gives none), so every run of the suite
// checks the same cases and a failure, or a mutant it kills, reproduces. Other cases:
//   HOSM_SEED=42 HOSM_PROPERTY_CASES=1000000 build/test/tests/test_reliability_properties
// A failing case prints its index, seed and parameters; rerun it with the same HOSM_SEED.
#include "reliability/reliability_support.hpp"

#include <hosm/hosm.hpp>

#include <catch2/catch_test_macros.hpp>
#include <catch2/generators/catch_generators.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <ostream>
#include <random>

using hosm::reliability::Eq14Gains;
using hosm::reliability::SmoothDisturbance;

namespace {

struct Eq14Case {
  std::uint32_t seed = 0;
  std::int64_t index = 0;
  Eq14Gains<double> gains;
  SmoothDisturbance<double> f;
  double sigma0 = 0.0;
};

std::ostream& operator<<(std::ostream& os, const Eq14Case& c) {
  const auto& g = c.gains;
  return os << "case " << c.index << " (seed " << c.seed << "): k=" << g.k
            << " alpha1=" << g.alpha1 << " alpha0=" << g.alpha0 << " rho1=" << g.rho1
            << " rho0=" << g.rho0 << " sigma0=" << c.sigma0 << " f=" << c.f.bias << "+"
            << c.f.a1 << "*sin(" << c.f.w1 << "t+" << c.f.p1 << ")+" << c.f.a2 << "*sin("
            << c.f.w2 << "t+" << c.f.p2 << ")";
}

/// HOSM_SEED (a decimal number), or the default.
constexpr std::uint32_t default_seed = 20030906u;
std::uint32_t property_seed() {
  const char* text = std::getenv("HOSM_SEED");
  if (text == nullptr || *text == '\0') return default_seed;
  char* end = nullptr;
  const unsigned long long n = std::strtoull(text, &end, 10);
  return (*end == '\0' && n <= 0xffffffffull) ? static_cast<std::uint32_t>(n) : default_seed;
}

/// HOSM_PROPERTY_CASES, or 1000.
std::int64_t case_count() {
  const char* text = std::getenv("HOSM_PROPERTY_CASES");
  if (text == nullptr || *text == '\0') return 1000;
  const long long n = std::strtoll(text, nullptr, 10);
  return n > 0 ? n : 1000;
}

/// Case i from seed s, independent of every other case (so a case can be rerun alone with
/// the same seed). std::mt19937_64 is fully specified by the standard and the mapping to
/// [lo, hi) is ours: the same seed gives the same cases on every platform.
Eq14Case draw_case(std::uint32_t seed, std::int64_t index) {
  std::mt19937_64 rng((std::uint64_t{seed} << 32) ^ static_cast<std::uint64_t>(index));
  const auto uniform = [&rng](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1p-53);
  };
  Eq14Case c;
  c.seed = seed;
  c.index = index;
  c.gains.k = uniform(5.0, 20.0);
  c.gains.alpha1 = uniform(0.01, 0.5);
  c.gains.alpha0 = uniform(1.0, 10.0);
  c.gains.rho0 = uniform(2.0, 5.0);
  c.gains.rho1 = uniform(1.2, 2.0) * std::sqrt(c.gains.rho0);
  c.sigma0 = uniform(-10.0, 10.0);

  auto& f = c.f;
  f.bias = uniform(-2.0, 2.0);
  f.w1 = uniform(0.1, 2.0);
  f.w2 = uniform(0.1, 2.0);
  f.p1 = uniform(0.0, 6.283185307179586);
  f.p2 = uniform(0.0, 6.283185307179586);
  const double slope = uniform(0.0, std::min(1.5, 0.5 * c.gains.rho0));  // bound on |df/dt|
  const double share = uniform(0.0, 1.0);
  f.a1 = share * slope / f.w1;
  f.a2 = (1.0 - share) * slope / f.w2;
  const double curvature = f.second_derivative_bound();
  if (curvature > 1.5) {
    f.a1 *= 1.5 / curvature;
    f.a2 *= 1.5 / curvature;
  }
  return c;
}

/// A Catch2 generator of `count` cases from property_seed().
class Eq14CaseGenerator final : public Catch::Generators::IGenerator<Eq14Case> {
 public:
  explicit Eq14CaseGenerator(std::int64_t count)
      : seed_(property_seed()), count_(count), current_(draw_case(seed_, 0)) {}
  [[nodiscard]] const Eq14Case& get() const override { return current_; }
  bool next() override {
    if (current_.index + 1 >= count_) return false;
    current_ = draw_case(seed_, current_.index + 1);
    return true;
  }

 private:
  std::uint32_t seed_;
  std::int64_t count_;
  Eq14Case current_;
};

Catch::Generators::GeneratorWrapper<Eq14Case> eq14_cases(std::int64_t count) {
  return Catch::Generators::GeneratorWrapper<Eq14Case>(
      Catch::Detail::make_unique<Eq14CaseGenerator>(count));
}

struct Outcome {
  bool finite = true;
  double max_sigma = 0.0;
  double max_u = 0.0;
  double accuracy = 0.0;  // max |σ| over the final window
};

constexpr double T = 1e-3;
constexpr int substeps = 10;
constexpr double horizon = 14.0;
constexpr double window_start = 12.0;
constexpr double band = 1e-4;

Outcome run_case(const Eq14Case& c) {
  using Plant = hosm::SlidingVariablePlant<double, SmoothDisturbance<double>>;
  hosm::SampledDataLoop loop{Plant{c.sigma0, c.f},
                             hosm::sampled(hosm::reliability::eq14_law_with<double>(c.gains), T),
                             substeps};
  Outcome o;
  loop.run(horizon, [&o](const auto& s) {
    o.finite = o.finite && std::isfinite(s.sigma) && std::isfinite(s.u) &&
               hosm::reliability::eq14_states_finite(s.controller.law());
    o.max_sigma = std::max(o.max_sigma, std::abs(s.sigma));
    o.max_u = std::max(o.max_u, std::abs(s.u));
    if (s.time >= window_start) o.accuracy = std::max(o.accuracy, std::abs(s.sigma));
  });
  o.finite = o.finite && std::isfinite(loop.plant_state()) && loop.controller().fault_count() == 0;
  return o;
}

}  // namespace

TEST_CASE("Eq. 14 closed loop: finite, bounded, and converged to the accuracy band for random "
          "gains, initial conditions and disturbances",
          "[property]") {
  const Eq14Case c = GENERATE(eq14_cases(case_count()));
  CAPTURE(c);
  // The generator itself keeps its promises.
  REQUIRE(c.f.derivative_bound() < c.gains.rho0);
  REQUIRE(c.f.second_derivative_bound() <= 1.5 + 1e-12);

  const Outcome o = run_case(c);
  CAPTURE(o.max_sigma, o.max_u, o.accuracy);
  CHECK(o.finite);
  CHECK(o.max_sigma <= std::abs(c.sigma0) + 1.0);
  CHECK(o.max_u <= 10.0 * c.gains.k * (std::abs(c.sigma0) + 1.0));
  CHECK(o.accuracy <= band);
}

TEST_CASE("The property cases are a function of the seed and the index only", "[property]") {
  const Eq14Case a = draw_case(7u, 123);
  const Eq14Case b = draw_case(7u, 123);
  const Eq14Case other = draw_case(7u, 124);
  CHECK(a.gains.k == b.gains.k);
  CHECK(a.sigma0 == b.sigma0);
  CHECK(a.f.a1 == b.f.a1);
  CHECK(a.sigma0 != other.sigma0);
  // Every draw is inside its documented range.
  for (std::int64_t i = 0; i < 1000; ++i) {
    const Eq14Case c = draw_case(1u, i);
    REQUIRE(c.gains.k >= 5.0);
    REQUIRE(c.gains.k < 20.0);
    REQUIRE(c.gains.rho0 >= 2.0);
    REQUIRE(c.gains.rho0 < 5.0);
    REQUIRE(std::abs(c.sigma0) <= 10.0);
    REQUIRE(std::abs(c.f.bias) <= 2.0);
    REQUIRE(c.f.derivative_bound() <= std::min(1.5, 0.5 * c.gains.rho0) + 1e-12);
  }
}

TEST_CASE("The property run's seed is HOSM_SEED or a fixed default, never Catch2's random one",
          "[property]") {
  const char* text = std::getenv("HOSM_SEED");
  if (text == nullptr || *text == '\0') {
    CHECK(property_seed() == default_seed);
  } else {
    CHECK(property_seed() == static_cast<std::uint32_t>(std::strtoull(text, nullptr, 10)));
  }
  // Two generators built one after the other draw the same first case.
  Eq14CaseGenerator first(3);
  Eq14CaseGenerator second(3);
  CHECK(first.get().seed == second.get().seed);
  CHECK(first.get().sigma0 == second.get().sigma0);
}
