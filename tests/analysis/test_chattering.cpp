// Tests for hosm/analysis/chattering.hpp: spectral fraction above a cutoff (measure (a)) and
// mean absolute change (measure (b)), general and on the numeric control derivative.

#include "hosm/analysis/chattering.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/generators/catch_generators.hpp>
#include <catch2/matchers/catch_matchers_exception.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <complex>
#include <cstdint>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <vector>

using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::MessageMatches;
using Catch::Matchers::WithinAbs;
namespace ha = hosm::analysis;

#define REQUIRE_INVALID(expr, matcher) \
  REQUIRE_THROWS_MATCHES(expr, std::invalid_argument, MessageMatches(matcher))

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

/// Tolerance on a fraction computed in T: round-off of an N-point FFT.
template <class T>
double fraction_tol() {
  return std::is_same_v<T, float> ? 1e-4 : 1e-10;
}

/// N samples of g(t_k), t_k = k·T, computed in double and rounded once to T.
template <class T>
std::vector<T> sampled(std::size_t n, double period, const std::function<double(double)>& g) {
  std::vector<T> x(n);
  for (std::size_t k = 0; k < n; ++k) x[k] = static_cast<T>(g(static_cast<double>(k) * period));
  return x;
}

/// Reference: the same fraction from an O(N²) direct DFT over the full two-sided spectrum,
/// bins j = 1..N−1 at |f| = min(j, N−j)/(N·T), no weights (independent of the one-sided
/// weighting in the header). Also returns Σ_j |X_j|² to check Parseval.
struct DirectDft {
  double fraction;
  double total_power;
  double time_energy;  // N·Σ(x − mean)²
};

template <class T>
DirectDft direct_dft_fraction(const std::vector<T>& x, double period, double cutoff_hz) {
  const std::size_t n = x.size();
  double mean = 0;
  for (const T v : x) mean += static_cast<double>(v);
  mean /= static_cast<double>(n);
  std::vector<double> r(n);
  double energy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    r[k] = static_cast<double>(x[k]) - mean;
    energy += r[k] * r[k];
  }
  std::vector<double> c(n);
  std::vector<double> s(n);
  for (std::size_t m = 0; m < n; ++m) {
    c[m] = std::cos(two_pi * static_cast<double>(m) / static_cast<double>(n));
    s[m] = std::sin(two_pi * static_cast<double>(m) / static_cast<double>(n));
  }
  double high = 0;
  double total = 0;
  for (std::size_t j = 1; j < n; ++j) {
    double re = 0;
    double im = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t m = (j * k) % n;  // exact phase index
      re += r[k] * c[m];
      im -= r[k] * s[m];
    }
    const double power = re * re + im * im;
    total += power;
    const double f = static_cast<double>(std::min(j, n - j)) /
                     (static_cast<double>(n) * period);
    if (f > cutoff_hz) high += power;
  }
  return {total > 0 ? high / total : 0.0, total, static_cast<double>(n) * energy};
}

/// A control trace whose numeric derivative is d: u[0] = 0, u[k+1] = u[k] + T·d[k].
template <class T>
std::vector<T> integrate(const std::vector<T>& d, T period) {
  std::vector<T> u(d.size() + 1, T(0));
  for (std::size_t k = 0; k < d.size(); ++k) u[k + 1] = u[k] + period * d[k];
  return u;
}

}  // namespace

TEMPLATE_TEST_CASE("hf fraction of pure tones", "[analysis][chattering]", float, double) {
  using T = TestType;
  const double period = 1e-3;
  const std::size_t n = 1000;  // 1 s window: 10 and 200 periods exactly
  const auto tone = [&](double hz) {
    return sampled<T>(n, period, [hz](double t) { return std::sin(two_pi * hz * t); });
  };
  const T p = static_cast<T>(period);

  const T low = ha::hf_energy_fraction(std::span<const T>(tone(10)), p);
  CHECK(low < T(1e-3));
  CHECK_THAT(static_cast<double>(low), WithinAbs(0.0, fraction_tol<T>()));

  const T high = ha::hf_energy_fraction(tone(200), p);
  CHECK(high > T(1) - T(1e-3));
  CHECK_THAT(static_cast<double>(high), WithinAbs(1.0, fraction_tol<T>()));

  // A tone just above and just below a non-default cutoff.
  CHECK_THAT(static_cast<double>(ha::hf_energy_fraction(tone(120), p, T(110))),
             WithinAbs(1.0, fraction_tol<T>()));
  CHECK_THAT(static_cast<double>(ha::hf_energy_fraction(tone(100), p, T(110))),
             WithinAbs(0.0, fraction_tol<T>()));
}

TEMPLATE_TEST_CASE("hf fraction of 1·sin(2π·10t) + 1·sin(2π·200t) is 1/2",
                   "[analysis][chattering]", float, double) {
  using T = TestType;
  const auto x = sampled<T>(1000, 1e-3, [](double t) {
    return std::sin(two_pi * 10 * t) + std::sin(two_pi * 200 * t);
  });
  const double tol = std::is_same_v<T, float> ? 1e-5 : 1e-6;
  CHECK_THAT(static_cast<double>(ha::hf_energy_fraction(x, T(1e-3))), WithinAbs(0.5, tol));
  // And with an offset: the mean is removed.
  auto shifted = x;
  for (T& v : shifted) v += T(42);
  CHECK_THAT(static_cast<double>(ha::hf_energy_fraction(shifted, T(1e-3))),
             WithinAbs(0.5, std::is_same_v<T, float> ? 1e-4 : 1e-6));
}

TEMPLATE_TEST_CASE("hf fraction of a 5 Hz square wave", "[analysis][chattering]", float,
                   double) {
  using T = TestType;
  // T = 1e-3, N = 1000: five periods of 200 samples, +1 on the first 100, −1 on the rest.
  const std::size_t n = 1000;
  const double period = 1e-3;
  std::vector<T> x(n);
  for (std::size_t k = 0; k < n; ++k) x[k] = (k % 200) < 100 ? T(1) : T(-1);
  const double fft = static_cast<double>(ha::hf_energy_fraction(x, static_cast<T>(period)));

  // 1. Against a direct O(N²) DFT of the same samples (cross-checks Eigen's FFT).
  const DirectDft direct = direct_dft_fraction(x, period, 50.0);
  CHECK_THAT(fft, WithinAbs(direct.fraction, fraction_tol<T>()));
  CHECK_THAT(direct.total_power, WithinAbs(direct.time_energy, 1e-6 * direct.time_energy));

  // 2. Against the closed form of the sampled wave: the odd harmonics m (at 5m Hz) have
  //    |X| ∝ 1/sin(π·m/200), m = 1, 3, …, 199; those at or below 50 Hz are m = 1..9 and their
  //    mirrors 200 − m.
  double all = 0;
  for (int m = 1; m < 200; m += 2) all += 1 / std::pow(std::sin(std::numbers::pi * m / 200), 2);
  double below = 0;
  for (int m = 1; m <= 9; m += 2) below += 2 / std::pow(std::sin(std::numbers::pi * m / 200), 2);
  CHECK_THAT(fft, WithinAbs(1 - below / all, fraction_tol<T>()));

  // 3. Against the continuous Fourier series 4/π Σ sin((2n+1)ωt)/(2n+1): energy ∝ 1/(2n+1)²,
  //    Σ_odd 1/m² = π²/8, harmonics above 50 Hz are m ≥ 11. Sampling at 100 points per
  //    half-period distorts the line spectrum by O((m/200)²): 1/sin²(πm/200) vs (200/πm)²,
  //    which moves the fraction by 3.3e-4 here.
  double series_below = 0;
  for (int m = 1; m <= 9; m += 2) series_below += 1.0 / (m * m);
  const double series = 1 - series_below * 8 / (std::numbers::pi * std::numbers::pi);
  CHECK_THAT(series, WithinAbs(0.0404, 1e-4));
  CHECK_THAT(fft, WithinAbs(series, 5e-4));
}

TEST_CASE("hf fraction of a 5 Hz square wave plus 2^40 equals that of the square wave",
          "[analysis][chattering]") {
  // ±1 on 2^40 is exact in double; with the mean removed before the FFT the fraction is the
  // square wave's to within 1e-10 (left in, the DC bin's round-off moves it by ~1e-6).
  const std::size_t n = 1000;
  std::vector<double> x(n);
  std::vector<double> shifted(n);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = (k % 200) < 100 ? 1.0 : -1.0;
    shifted[k] = x[k] + 0x1p40;
  }
  const double plain = ha::hf_energy_fraction(x, 1e-3);
  CHECK_THAT(ha::hf_energy_fraction(shifted, 1e-3), WithinAbs(plain, 1e-10));
  for (std::size_t k = 0; k < n; ++k) shifted[k] = x[k] - 0x1p40;
  CHECK_THAT(ha::hf_energy_fraction(shifted, 1e-3), WithinAbs(plain, 1e-10));
}

TEMPLATE_TEST_CASE("hf fraction counts the Nyquist bin once and mirrored bins twice",
                   "[analysis][chattering]", float, double) {
  using T = TestType;
  // cos(π·k) (all its energy N in the Nyquist bin) + sin(2π·10t) (energy N/2, bins 10 and
  // N − 10): the high-frequency share of the variance is N / (N + N/2) = 2/3. Counting the
  // one-sided bins unweighted would give 4/5.
  const std::size_t n = 1000;
  std::vector<T> x(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * 1e-3;
    x[k] = static_cast<T>((k % 2 == 0 ? 1.0 : -1.0) + std::sin(two_pi * 10 * t));
  }
  CHECK_THAT(static_cast<double>(ha::hf_energy_fraction(x, T(1e-3))),
             WithinAbs(2.0 / 3.0, fraction_tol<T>()));

  // The alternating signal alone (the fastest chattering a sampled u̇ can show) is all high.
  std::vector<T> alternating(n);
  for (std::size_t k = 0; k < n; ++k) alternating[k] = k % 2 == 0 ? T(1) : T(-1);
  CHECK_THAT(static_cast<double>(ha::hf_energy_fraction(alternating, T(1e-3))),
             WithinAbs(1.0, fraction_tol<T>()));
}

TEMPLATE_TEST_CASE("hf fraction matches a direct two-sided DFT on random signals of odd and "
                   "even length",
                   "[analysis][chattering]", float, double) {
  using T = TestType;
  // Lengths: tiny ones (kissfft's generic path), N mod 4 = 0 (its real-input fast path),
  // N mod 4 = 2, odd, and a prime.
  const std::size_t n = GENERATE(as<std::size_t>{}, 2, 3, 4, 5, 6, 7, 8, 9, 12, 998, 999, 1000,
                                 1001, 997);
  const double cutoff = GENERATE(0.0, 50.0, 137.0, 499.0);
  std::mt19937_64 rng(0x5eed0000u + n);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<T> x(n);
  for (T& v : x) v = static_cast<T>(gauss(rng));
  const double period = 1e-3;
  const DirectDft direct = direct_dft_fraction(x, period, cutoff);
  const double fft =
      static_cast<double>(ha::hf_energy_fraction(x, static_cast<T>(period), static_cast<T>(cutoff)));
  INFO("N = " << n << ", cutoff = " << cutoff);
  CHECK_THAT(fft, WithinAbs(direct.fraction, fraction_tol<T>()));
  CHECK(fft >= 0.0);
  CHECK(fft <= 1.0);
}

TEMPLATE_TEST_CASE("hf fraction of a signal without variance is 0", "[analysis][chattering]",
                   float, double) {
  using T = TestType;
  CHECK(ha::hf_energy_fraction(std::vector<T>(1000, T(0)), T(1e-3)) == T(0));
  // 0.1 is not exact and its sum rounds, so x − mean would be a tiny constant, not 0.
  CHECK(ha::hf_energy_fraction(std::vector<T>(1000, T(0.1)), T(1e-3)) == T(0));
  CHECK(ha::hf_energy_fraction(std::vector<T>(999, T(-3.7)), T(1e-3), T(0)) == T(0));
  const std::array<T, 1> one{T(5)};
  CHECK(ha::hf_energy_fraction(one, T(1e-3)) == T(0));
}

TEMPLATE_TEST_CASE("hf fraction is invariant to scale and offset", "[analysis][chattering]",
                   float, double) {
  using T = TestType;
  std::mt19937_64 rng(0x5eed0001u);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<T> x(500);
  for (T& v : x) v = static_cast<T>(uniform(rng));
  const double reference = static_cast<double>(ha::hf_energy_fraction(x, T(1e-3)));
  const double huge = std::is_same_v<T, float> ? 1e30 : 1e300;
  const double tiny = std::is_same_v<T, float> ? 1e-30 : 1e-300;
  for (const double scale : {huge, tiny, -7.0}) {
    std::vector<T> y(x.size());
    for (std::size_t k = 0; k < x.size(); ++k)
      y[k] = static_cast<T>(scale * static_cast<double>(x[k]));
    INFO("scale = " << scale);
    CHECK_THAT(static_cast<double>(ha::hf_energy_fraction(y, T(1e-3))),
               WithinAbs(reference, fraction_tol<T>()));
  }
  // And with offsets much larger than the signal: the mean is removed before the FFT, so the
  // DC bin's round-off does not leak into the others. x is rounded to multiples of 2^-8 first
  // so that x + offset is exact in T (float: offset 2^10, double: 2^40).
  std::vector<T> q(x.size());
  for (std::size_t k = 0; k < x.size(); ++k)
    q[k] = static_cast<T>(std::ldexp(std::round(std::ldexp(static_cast<double>(x[k]), 8)), -8));
  const double q_reference = static_cast<double>(ha::hf_energy_fraction(q, T(1e-3)));
  const double offset = std::is_same_v<T, float> ? 0x1p10 : 0x1p40;
  for (const double shift : {offset, -offset}) {
    std::vector<T> y(q.size());
    for (std::size_t k = 0; k < q.size(); ++k)
      y[k] = static_cast<T>(shift + static_cast<double>(q[k]));
    INFO("offset = " << shift);
    CHECK_THAT(static_cast<double>(ha::hf_energy_fraction(y, T(1e-3))),
               WithinAbs(q_reference, std::is_same_v<T, float> ? 1e-5 : 1e-10));
  }
  // cutoff 0: everything but DC is above it.
  CHECK_THAT(static_cast<double>(ha::hf_energy_fraction(x, T(1e-3), T(0))),
             WithinAbs(1.0, fraction_tol<T>()));
}

TEST_CASE("hf fraction: a bin exactly at the cutoff counts as low", "[analysis][chattering]") {
  const auto x = sampled<double>(1000, 1e-3, [](double t) { return std::sin(two_pi * 50 * t); });
  CHECK_THAT(ha::hf_energy_fraction(x, 1e-3, 50.0), WithinAbs(0.0, 1e-10));
  CHECK_THAT(ha::hf_energy_fraction(x, 1e-3, 49.5), WithinAbs(1.0, 1e-10));
  // An int literal cutoff converts to the sample type.
  CHECK_THAT(ha::hf_energy_fraction(x, 1e-3, 49), WithinAbs(1.0, 1e-10));
}

TEMPLATE_TEST_CASE("chattering_hf_fraction is hf_energy_fraction of the second half of u̇",
                   "[analysis][chattering]", float, double) {
  using T = TestType;
  const T period = T(1e-3);
  // K = 2001 samples of u: u̇ has 2000, its second half is u̇[1000..1999], one second.
  const std::size_t derivative_count = 2000;
  const auto tones = [&](double first_hz, double second_hz) {
    std::vector<T> d(derivative_count);
    for (std::size_t k = 0; k < derivative_count; ++k) {
      const double t = static_cast<double>(k) * 1e-3;
      d[k] = static_cast<T>(std::sin(two_pi * (k < 1000 ? first_hz : second_hz) * t));
    }
    return d;
  };

  SECTION("only the second half counts") {
    const auto chatters_late = integrate(tones(10, 200), period);
    REQUIRE(chatters_late.size() == 2001);
    CHECK_THAT(static_cast<double>(ha::chattering_hf_fraction(chatters_late, period)),
               WithinAbs(1.0, 1e-4));
    const auto chatters_early = integrate(tones(200, 10), period);
    CHECK_THAT(static_cast<double>(ha::chattering_hf_fraction(chatters_early, period)),
               WithinAbs(0.0, 1e-4));
  }
  SECTION("it is exactly the composition of the general tools") {
    std::mt19937_64 rng(0x5eed0002u);
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (const std::size_t count : {3u, 4u, 5u, 1000u, 1001u, 2001u}) {
      std::vector<T> u(count);
      for (T& v : u) v = static_cast<T>(gauss(rng));
      const auto du = ha::numeric_derivative(u, period);
      const auto tail = ha::second_half(du);
      INFO("K = " << count);
      CHECK(ha::chattering_hf_fraction(std::span<const T>(u), period, T(50)) ==
            ha::hf_energy_fraction(tail, period, T(50)));
      CHECK(ha::chattering_hf_fraction(u, period, T(300)) ==
            ha::hf_energy_fraction(tail, period, T(300)));
    }
  }
  SECTION("a control that chatters at the Nyquist rate") {
    std::vector<T> d(derivative_count);
    for (std::size_t k = 0; k < derivative_count; ++k) d[k] = k % 2 == 0 ? T(1) : T(-1);
    CHECK_THAT(static_cast<double>(ha::chattering_hf_fraction(integrate(d, period), period)),
               WithinAbs(1.0, 1e-4));
  }
  SECTION("a linear control has a constant u̇: no chattering") {
    std::vector<T> u(101);
    for (std::size_t k = 0; k < u.size(); ++k) u[k] = T(0.5) * static_cast<T>(k);
    CHECK(ha::chattering_hf_fraction(u, T(0.5), T(0.1)) == T(0));
  }
}

TEMPLATE_TEST_CASE("mean_abs_change", "[analysis][chattering]", float, double) {
  using T = TestType;
  const std::vector<T> x{T(0), T(1), T(-1), T(2)};  // |1| + |−2| + |3| = 6 over 3 changes
  CHECK(ha::mean_abs_change(std::span<const T>(x)) == T(2));
  const std::array<T, 2> two{T(1.5), T(-0.25)};
  CHECK(ha::mean_abs_change(two) == T(1.75));
  CHECK(ha::mean_abs_change(std::vector<T>(10, T(3))) == T(0));
}

TEMPLATE_TEST_CASE("chattering_mean_abs_dudot_change is mean |Δu̇| over the second half",
                   "[analysis][chattering]", float, double) {
  using T = TestType;
  const T period = T(1) / T(1024);  // dyadic: the traces and differences below are exact

  SECTION("u̇ alternating ±1 in the second half; a wilder first half is ignored") {
    std::vector<T> d(2000);
    for (std::size_t k = 0; k < d.size(); ++k)
      d[k] = (k % 2 == 0 ? T(1) : T(-1)) * (k < 1000 ? T(100) : T(1));
    const auto u = integrate(d, period);
    REQUIRE(u.size() == 2001);
    CHECK(ha::chattering_mean_abs_dudot_change(std::span<const T>(u), period) == T(2));
  }
  SECTION("u = t²: u̇[k] = (2k+1)·T, so every change is 2T") {
    std::vector<T> u(2001);
    for (std::size_t k = 0; k < u.size(); ++k) {
      const T t = static_cast<T>(k) * period;
      u[k] = t * t;
    }
    CHECK(ha::chattering_mean_abs_dudot_change(u, period) == T(2) * period);
  }
  SECTION("it is exactly the composition of the general tools") {
    std::mt19937_64 rng(0x5eed0003u);
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (const std::size_t count : {5u, 6u, 7u, 1000u, 1001u}) {
      std::vector<T> u(count);
      for (T& v : u) v = static_cast<T>(gauss(rng));
      const auto du = ha::numeric_derivative(u, T(1e-3));
      INFO("K = " << count);
      CHECK(ha::chattering_mean_abs_dudot_change(u, T(1e-3)) ==
            ha::mean_abs_change(ha::second_half(du)));
    }
  }
}

TEMPLATE_TEST_CASE("chattering measures reject bad arguments", "[analysis][chattering]", float,
                   double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  const std::vector<T> x(100, T(1));
  const std::vector<T> empty;

  SECTION("hf_energy_fraction") {
    REQUIRE_INVALID(ha::hf_energy_fraction(x, T(-1)),
                    ContainsSubstring("hosm::analysis::hf_energy_fraction: sample_period must be "
                                      "finite and > 0, got -1"));
    REQUIRE_INVALID(ha::hf_energy_fraction(x, T(0)), ContainsSubstring("sample_period") &&
                                                         ContainsSubstring("got 0"));
    REQUIRE_INVALID(ha::hf_energy_fraction(x, nan), ContainsSubstring("sample_period") &&
                                                        ContainsSubstring("got nan"));
    REQUIRE_INVALID(ha::hf_energy_fraction(x, inf), ContainsSubstring("sample_period") &&
                                                        ContainsSubstring("got inf"));
    REQUIRE_INVALID(ha::hf_energy_fraction(empty, T(1e-3)),
                    ContainsSubstring("x must have at least 1 sample, got 0"));
    std::vector<T> bad = x;
    bad[42] = nan;
    REQUIRE_INVALID(ha::hf_energy_fraction(bad, T(1e-3)),
                    ContainsSubstring("x must contain only finite samples, got nan at index 42"));
    REQUIRE_INVALID(ha::hf_energy_fraction(x, T(1e-3), T(-1)),
                    ContainsSubstring("cutoff_hz") && ContainsSubstring("got -1"));
    REQUIRE_INVALID(ha::hf_energy_fraction(x, T(1e-3), nan),
                    ContainsSubstring("cutoff_hz") && ContainsSubstring("got nan"));
    REQUIRE_INVALID(ha::hf_energy_fraction(x, T(1e-3), inf),
                    ContainsSubstring("cutoff_hz") && ContainsSubstring("got inf"));
    // At or above Nyquist (500 Hz at T = 1e-3) the measure would be 0 for any signal.
    REQUIRE_INVALID(ha::hf_energy_fraction(x, T(1e-3), T(500)),
                    ContainsSubstring("cutoff_hz") && ContainsSubstring("Nyquist") &&
                        ContainsSubstring("got 500"));
    REQUIRE_INVALID(ha::hf_energy_fraction(x, T(0.01)),  // default 50 Hz = Nyquist at T = 0.01
                    ContainsSubstring("cutoff_hz") && ContainsSubstring("= 50, got 50"));
  }
  SECTION("chattering_hf_fraction") {
    REQUIRE_INVALID(ha::chattering_hf_fraction(x, T(-1)),
                    ContainsSubstring("hosm::analysis::chattering_hf_fraction: sample_period") &&
                        ContainsSubstring("got -1"));
    REQUIRE_INVALID(ha::chattering_hf_fraction(x, T(1e-3), T(-2)),
                    ContainsSubstring("chattering_hf_fraction: cutoff_hz") &&
                        ContainsSubstring("got -2"));
    const std::array<T, 2> two{T(0), T(1)};
    REQUIRE_INVALID(ha::chattering_hf_fraction(two, T(1e-3)),
                    ContainsSubstring("u must have at least 3 samples, got 2"));
    std::vector<T> bad = x;
    bad[0] = -inf;
    REQUIRE_INVALID(ha::chattering_hf_fraction(bad, T(1e-3)),
                    ContainsSubstring("u must contain only finite samples, got -inf at index 0"));
  }
  SECTION("mean_abs_change") {
    const std::array<T, 1> one{T(0)};
    REQUIRE_INVALID(ha::mean_abs_change(one),
                    ContainsSubstring("hosm::analysis::mean_abs_change: x must have at least 2 "
                                      "samples, got 1"));
    REQUIRE_INVALID(ha::mean_abs_change(empty), ContainsSubstring("got 0"));
    std::vector<T> bad = x;
    bad[99] = inf;
    REQUIRE_INVALID(ha::mean_abs_change(bad), ContainsSubstring("inf at index 99"));
  }
  SECTION("chattering_mean_abs_dudot_change") {
    const std::array<T, 4> four{T(0), T(1), T(2), T(3)};
    REQUIRE_INVALID(ha::chattering_mean_abs_dudot_change(four, T(1e-3)),
                    ContainsSubstring("hosm::analysis::chattering_mean_abs_dudot_change: u must "
                                      "have at least 5 samples, got 4"));
    REQUIRE_INVALID(ha::chattering_mean_abs_dudot_change(x, T(0)),
                    ContainsSubstring("sample_period") && ContainsSubstring("got 0"));
    REQUIRE_INVALID(ha::chattering_mean_abs_dudot_change(x, nan),
                    ContainsSubstring("sample_period") && ContainsSubstring("got nan"));
    std::vector<T> bad = x;
    bad[3] = nan;
    REQUIRE_INVALID(ha::chattering_mean_abs_dudot_change(bad, T(1e-3)),
                    ContainsSubstring("u must contain only finite samples, got nan at index 3"));
  }
}

// --- issue 13: the FFT's cost does not depend on the prime factors of the window length ---

TEMPLATE_TEST_CASE("half_spectrum: Bluestein's path equals a direct DFT for lengths with large "
                   "prime factors",
                   "[analysis][chattering][fft]", float, double) {
  using S = TestType;
  const std::size_t n = GENERATE(std::size_t{7}, std::size_t{97}, std::size_t{1009},
                                 std::size_t{1212}  /* 2·2·3·101 */, std::size_t{4999});
  REQUIRE(ha::detail::bluestein_length(n) > 0);
  std::mt19937 rng(static_cast<std::uint32_t>(n));
  std::normal_distribution<double> noise;
  std::vector<S> x(n);
  for (S& v : x) v = static_cast<S>(noise(rng));
  std::vector<std::complex<S>> spectrum;
  ha::detail::half_spectrum(x, spectrum);
  REQUIRE(spectrum.size() == n / 2 + 1);
  double worst = 0;
  double largest = 0;
  for (std::size_t j = 0; j <= n / 2; j += (n > 1000 ? 37 : 1)) {
    std::complex<double> direct{0};
    for (std::size_t k = 0; k < n; ++k) {
      const double angle = -2.0 * std::numbers::pi * static_cast<double>((j * k) % n) /
                           static_cast<double>(n);
      direct += static_cast<double>(x[k]) * std::polar(1.0, angle);
    }
    const std::complex<double> got(static_cast<double>(spectrum[j].real()),
                                   static_cast<double>(spectrum[j].imag()));
    worst = std::max(worst, std::abs(got - direct));
    largest = std::max(largest, std::abs(direct));
  }
  const double tolerance = std::is_same_v<S, float> ? 1e-4 : 1e-11;
  CHECK(worst <= tolerance * largest);
}

TEST_CASE("half_spectrum: five-smooth lengths take Eigen's FFT, every other length a "
          "power-of-two transform shorter than 4N",
          "[analysis][chattering][fft]") {
  CHECK(ha::detail::bluestein_length(10000) == 0);
  CHECK(ha::detail::bluestein_length(4096) == 0);
  CHECK(ha::detail::bluestein_length(99991) == 262144);  // prime
  for (std::size_t n = 2; n <= 20000; ++n) {
    const std::size_t m = ha::detail::bluestein_length(n);
    if (m == 0) continue;
    REQUIRE(m >= 2 * n - 1);
    REQUIRE(m < 4 * n);
    REQUIRE((m & (m - 1)) == 0);
  }
}

TEST_CASE("chattering: the u̇ window of a 199.983 s run (prime length) costs at most 1.2x that "
          "of a 199.982 s run",
          "[analysis][chattering][fft]") {
  // K samples at T = 1 ms; u̇ has K − 1, its second half floor((K − 1)/2) (steady_state.hpp).
  const auto window = [](std::size_t K) { return (K - 1) - ha::second_half_begin(K - 1); };
  const std::size_t prime = window(199983);
  const std::size_t other = window(199982);
  CHECK(prime == 99991);
  CHECK(other == 99990);
  // The work of one spectrum: N·log2 N for a direct five-smooth transform, three
  // transforms of length m for Bluestein's (a model of the operation count, not a timing).
  const auto work = [](std::size_t n) {
    const std::size_t m = ha::detail::bluestein_length(n);
    return m == 0 ? static_cast<double>(n) * std::log2(static_cast<double>(n))
                  : 3.0 * static_cast<double>(m) * std::log2(static_cast<double>(m));
  };
  CHECK(work(prime) <= 1.2 * work(other));
  // And it runs: a prime window of this size took about two minutes before.
  std::vector<double> u(199983);
  for (std::size_t k = 0; k < u.size(); ++k) u[k] = std::sin(0.37 * static_cast<double>(k));
  const double fraction = ha::chattering_hf_fraction(u, 1e-3);
  CHECK(fraction >= 0.0);
  CHECK(fraction <= 1.0);
}
