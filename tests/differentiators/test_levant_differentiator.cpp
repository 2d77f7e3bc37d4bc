// Tests for hosm/differentiators/levant_differentiator.hpp: Levant's robust exact
// differentiator of order n, sampled with the Taylor terms of Livne & Levant (2014) or by
// plain explicit Euler.

#include <hosm/core/concepts.hpp>
#include <hosm/differentiators/levant_differentiator.hpp>

#include "../support/approx.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_exception.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace {

using hosm::ExplicitEuler;
using hosm::HomogeneousDiscrete;
using hosm::LevantDifferentiator;
using hosm::test::close_to;

static_assert(hosm::Filter<LevantDifferentiator<double, 2>>);
static_assert(hosm::Filter<LevantDifferentiator<float, 5, ExplicitEuler>>);
static_assert(hosm::DerivativeEstimator<LevantDifferentiator<double, 1>>);
static_assert(hosm::DerivativeEstimator<LevantDifferentiator<Eigen::Vector3d, 3>>);

/// d^i/dt^i of f(t) = sin t + 0.5·sin 3t.
double f_derivative(int i, double t) {
  const double shift = i * std::numbers::pi / 2;
  return std::sin(t + shift) + 0.5 * std::pow(3.0, i) * std::sin(3 * t + shift);
}

/// sup |f^{(n+1)}| for f = sin t + 0.5·sin 3t: the Lipschitz constant L of f^{(n)}.
double lipschitz_of_f(int n) { return 1.0 + 0.5 * std::pow(3.0, n + 1); }

/// max_i |z_i(t_k) − f^{(i)}(t_k)| over t_k ∈ [tf/2, tf), for f + uniform noise in [−eps, eps].
template <int N, class Sampling>
std::array<double, N + 1> steady_errors(double T, double eps, double tf = 20.0) {
  LevantDifferentiator<double, N, Sampling> d(lipschitz_of_f(N));
  std::mt19937 gen(12345);
  std::uniform_real_distribution<double> noise(-1.0, 1.0);
  const auto samples = static_cast<std::int64_t>(std::llround(tf / T));
  std::array<double, N + 1> err{};
  for (std::int64_t k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * T;
    if (2 * k >= samples) {
      for (int i = 0; i <= N; ++i)
        err[static_cast<std::size_t>(i)] = std::max(
            err[static_cast<std::size_t>(i)], std::fabs(d.derivative(i) - f_derivative(i, t)));
    }
    d.advance(f_derivative(0, t) + eps * noise(gen), T);
  }
  return err;
}

/// Least-squares slope of ln(y) against ln(x).
double loglog_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t j = 0; j < x.size(); ++j) {
    mx += std::log(x[j]);
    my += std::log(y[j]);
  }
  mx /= static_cast<double>(x.size());
  my /= static_cast<double>(x.size());
  double sxy = 0, sxx = 0;
  for (std::size_t j = 0; j < x.size(); ++j) {
    sxy += (std::log(x[j]) - mx) * (std::log(y[j]) - my);
    sxx += (std::log(x[j]) - mx) * (std::log(x[j]) - mx);
  }
  return sxy / sxx;
}

/// Slopes of the error of every derivative over a sweep of T (no noise).
template <int N, class Sampling>
std::array<double, N + 1> period_slopes(const std::vector<double>& periods) {
  std::vector<std::array<double, N + 1>> errors;
  errors.reserve(periods.size());
  for (const double T : periods) errors.push_back(steady_errors<N, Sampling>(T, 0.0));
  std::array<double, N + 1> slopes{};
  for (int i = 0; i <= N; ++i) {
    std::vector<double> e;
    e.reserve(errors.size());
    for (const auto& row : errors) e.push_back(row[static_cast<std::size_t>(i)]);
    slopes[static_cast<std::size_t>(i)] = loglog_slope(periods, e);
  }
  return slopes;
}

/// Slopes of the error of every derivative over a sweep of the noise bound ε (T small).
template <int N>
std::array<double, N + 1> noise_slopes(double T, const std::vector<double>& epsilons) {
  std::vector<std::array<double, N + 1>> errors;
  errors.reserve(epsilons.size());
  for (const double eps : epsilons) errors.push_back(steady_errors<N, HomogeneousDiscrete>(T, eps));
  std::array<double, N + 1> slopes{};
  for (int i = 0; i <= N; ++i) {
    std::vector<double> e;
    e.reserve(errors.size());
    for (const auto& row : errors) e.push_back(row[static_cast<std::size_t>(i)]);
    slopes[static_cast<std::size_t>(i)] = loglog_slope(epsilons, e);
  }
  return slopes;
}

const std::vector<double> kPeriods{0.01, 0.005, 0.0025, 0.00125};

}  // namespace

namespace {
namespace published {

// The parameters λ_0 … λ_n of the non-recursive n-th order differentiator, transcribed from
// A. Levant, "Sliding-mode-based differentiation and filtering", IEEE Trans. Automatic Control
// 63(9), 2018, the parameter table of the non-recursive form (tabulated again by Levant &
// Livne 2020, "Robust exact filtering differentiators", and in the Robust Exact Differentiator
// Toolbox, Andritsch et al. 2021, Reichhartinger's group), for n = 1 … 7.
// Test data, typed in from the publication, not copied from the header.
constexpr double n1[] = {1.1, 1.5};
constexpr double n2[] = {1.1, 2.12, 2};
constexpr double n3[] = {1.1, 3.06, 4.16, 3};
constexpr double n4[] = {1.1, 4.57, 9.30, 10.03, 5};
constexpr double n5[] = {1.1, 6.75, 20.26, 32.24, 23.72, 7};
constexpr double n6[] = {1.1, 9.91, 43.65, 101.96, 110.08, 47.69, 10};
constexpr double n7[] = {1.1, 14.13, 88.78, 295.74, 455.40, 281.37, 84.14, 12};

// The recursive-form sequence of the same paper (Levant 2018): λ̃ = 1.1, 1.5, 2, 3, 5, 7, 10,
// 12, the n-th order recursive differentiator using λ̃_0 … λ̃_n. (Levant 2003, Int. J. Control
// 76(9/10), gave 1.1, 1.5, 2, 3, 5, 8 for n ≤ 5; the 2018 sequence replaced 8 by 7.)
constexpr double recursive[] = {1.1, 1.5, 2, 3, 5, 7, 10, 12};

}  // namespace published

/// The non-recursive parameters of order n from the recursive ones: writing the recursive
/// differentiator out, the gain of ⌊z_0 − f⌉^{j/(n+1)} in ż_{n−j} is λ_j = λ̃_j·λ_{j+1}^{j/(j+1)}
/// (times a power of L), with λ_n = λ̃_n.
std::vector<double> from_recursive(int n, const double* recursive = published::recursive) {
  std::vector<double> lambda(static_cast<std::size_t>(n + 1));
  lambda[static_cast<std::size_t>(n)] = recursive[n];
  for (int j = n - 1; j >= 0; --j) {
    const auto at = static_cast<std::size_t>(j);
    lambda[at] = recursive[j] *
                 std::pow(lambda[at + 1], static_cast<double>(j) / static_cast<double>(j + 1));
  }
  return lambda;
}

template <int N, std::size_t M>
void require_published(const double (&table)[M]) {
  static_assert(M == N + 1);
  const auto header = hosm::levant_lambdas<N>();
  const LevantDifferentiator<double, N> d(1.0);
  const std::vector<double> derived = from_recursive(N);
  for (int i = 0; i <= N; ++i) {
    const auto u = static_cast<std::size_t>(i);
    CAPTURE(N, i, table[u], header[u], derived[u]);
    REQUIRE(header[u] == table[u]);
    REQUIRE(d.lambda(i) == table[u]);
    // The published table is the recursive sequence converted and rounded to 2 decimals.
    REQUIRE(std::fabs(derived[u] - table[u]) <= 0.0075);
  }
}

}  // namespace

TEST_CASE("LevantDifferentiator: the standard gains are Levant's (2018) published table, "
          "for every order n = 1 … 7",
          "[differentiators][levant]") {
  require_published<1>(published::n1);
  require_published<2>(published::n2);
  require_published<3>(published::n3);
  require_published<4>(published::n4);
  require_published<5>(published::n5);
  require_published<6>(published::n6);
  require_published<7>(published::n7);
}

TEST_CASE("LevantDifferentiator: the recursive-to-non-recursive conversion reproduces the rows "
          "printed in Shtessel et al. 2014 from Levant's 2003 sequence",
          "[differentiators][levant]") {
  // Shtessel, Edwards, Fridman & Levant, Sliding Mode Control and Observation, 2014, §6.7,
  // after eq. (6.29): from λ̃ = 1.1, 1.5, 2, 3, 5, 8 (Remark 6.1, Levant 2003) the book prints
  // the non-recursive λ for k = 1 … 5, rounded to the digits below. Typed in from the book.
  constexpr double levant2003[] = {1.1, 1.5, 2, 3, 5, 8};
  const std::vector<std::vector<double>> printed{{1.1, 1.5},
                                                 {1.1, 2.12, 2},
                                                 {1.1, 3.06, 4.16, 3},
                                                 {1.1, 4.57, 9.3, 10.03, 5},
                                                 {1.1, 6.93, 21.4, 34.9, 26.4, 8}};
  for (int k = 1; k <= 5; ++k) {
    const std::vector<double> derived = from_recursive(k, levant2003);
    const std::vector<double>& row = printed[static_cast<std::size_t>(k - 1)];
    for (int i = 0; i <= k; ++i) {
      const auto u = static_cast<std::size_t>(i);
      CAPTURE(k, i, derived[u], row[u]);
      // The printed digits: two decimals up to k = 4, one for k = 5's three middle values.
      REQUIRE(std::fabs(derived[u] - row[u]) <= (k == 5 ? 0.075 : 0.0075));
    }
  }
  // The 2003 and 2018 sequences agree up to k = 4, so the book's k ≤ 4 rows are the header's.
  REQUIRE(hosm::levant_lambdas<4>() == std::array{1.1, 4.57, 9.30, 10.03, 5.0});
}

TEST_CASE("LevantDifferentiator: gains k_i = lambda_{n-i} L^{(i+1)/(n+1)}",
          "[differentiators][levant]") {
  // k_i = λ_{n−i}·L^{(i+1)/(n+1)}
  const LevantDifferentiator<double, 2> d(8.0);
  REQUIRE_THAT(d.gain(0), close_to(2.0 * 2.0, 1e-14));          // λ2·8^{1/3}
  REQUIRE_THAT(d.gain(1), close_to(2.12 * 4.0, 1e-14));         // λ1·8^{2/3}
  REQUIRE_THAT(d.gain(2), close_to(1.1 * 8.0, 1e-14));          // λ0·8
  REQUIRE(d.lambda(1) == 2.12);
  REQUIRE(d.lipschitz() == 8.0);
}

TEST_CASE("LevantDifferentiator: bad parameters are rejected, naming the parameter",
          "[differentiators][levant][config]") {
  using Catch::Matchers::ContainsSubstring;
  using Catch::Matchers::MessageMatches;
  using D = LevantDifferentiator<double, 2>;
  REQUIRE_THROWS_MATCHES(D(0.0), std::invalid_argument,
                         MessageMatches(ContainsSubstring("'lipschitz'")));
  REQUIRE_THROWS_MATCHES(D(std::nan("")), std::invalid_argument,
                         MessageMatches(ContainsSubstring("LevantDifferentiator")));
  REQUIRE_THROWS_MATCHES(D(1.0, {1.1, -2.0, 2.0}), std::invalid_argument,
                         MessageMatches(ContainsSubstring("'lambda'")));
  REQUIRE(D::check(1.0).ok());
  REQUIRE_FALSE(D::check(-1.0).ok());
  REQUIRE(hosm::try_make<D>(1.0).ok());
  REQUIRE_FALSE(hosm::try_make<D>(-1.0).ok());
}

TEMPLATE_TEST_CASE("LevantDifferentiator: one step equals the closed form (n = 2)",
                   "[differentiators][levant]", float, double) {
  using S = TestType;
  const S L = S(3);
  const S T = S(0.01);
  const std::array<S, 3> z{S(0.2), S(-0.7), S(1.3)};
  const S f = S(0.35);
  const S e = z[0] - f;
  auto sg = [](S x, S p) { return std::pow(std::fabs(x), p) * (x > 0 ? S(1) : S(-1)); };
  const S k0 = S(2) * std::cbrt(L);
  const S k1 = S(2.12) * std::cbrt(L * L);
  const S k2 = S(1.1) * L;
  const S v0 = -k0 * sg(e, S(2) / S(3)) + z[1];
  const S v1 = -k1 * sg(e, S(1) / S(3)) + z[2];
  const S v2 = -k2 * (e > 0 ? S(1) : S(-1));
  const S tol = S(64) * std::numeric_limits<S>::epsilon();

  LevantDifferentiator<S, 2, HomogeneousDiscrete> hdd(L);
  hdd.set_derivatives(z);
  hdd.advance(f, T);
  REQUIRE_THAT(hdd.derivative(0), close_to(z[0] + T * v0 + T * T / S(2) * z[2], tol, tol));
  REQUIRE_THAT(hdd.derivative(1), close_to(z[1] + T * v1, tol, tol));
  REQUIRE_THAT(hdd.derivative(2), close_to(z[2] + T * v2, tol, tol));
  REQUIRE(hdd.output() == hdd.derivative(0));

  LevantDifferentiator<S, 2, ExplicitEuler> euler(L);
  euler.set_derivatives(z);
  euler.advance(f, T);
  REQUIRE_THAT(euler.derivative(0), close_to(z[0] + T * v0, tol, tol));
  REQUIRE_THAT(euler.derivative(1), close_to(z[1] + T * v1, tol, tol));
  REQUIRE_THAT(euler.derivative(2), close_to(z[2] + T * v2, tol, tol));

  euler.reset();
  for (int i = 0; i <= 2; ++i) REQUIRE(euler.derivative(i) == S(0));
  euler.initialize(S(4));
  REQUIRE(euler.derivative(0) == S(4));
  REQUIRE(euler.derivative(1) == S(0));
}

TEST_CASE("LevantDifferentiator: the homogeneous discrete form is exact on polynomials of "
          "degree n started at the exact state; plain Euler is not",
          "[differentiators][levant][taylor]") {
  // f = 1 + t − t²/2 (n = 2, f‴ = 0), z_0..z_2 exact at t = 0. T = 1/64 and dyadic
  // coefficients keep every value exactly representable, so the check is exact: z_0 − f_k is
  // exactly 0 at every sample and the sliding terms (whose sign would amplify any rounding
  // residue) never act.
  const auto poly = [](double t) { return 1 + t - t * t / 2; };
  const std::array<double, 3> exact0{1.0, 1.0, -1.0};
  const double T = 1.0 / 64;
  LevantDifferentiator<double, 2, HomogeneousDiscrete> hdd(1.0);
  LevantDifferentiator<double, 2, ExplicitEuler> euler(1.0);
  hdd.set_derivatives(exact0);
  euler.set_derivatives(exact0);
  double hdd_err = 0, euler_err = 0;
  for (int k = 0; k < 200; ++k) {
    const double t = k * T;
    hdd_err = std::max(hdd_err, std::fabs(hdd.derivative(0) - poly(t)));
    hdd_err = std::max(hdd_err, std::fabs(hdd.derivative(1) - (1 - t)));
    hdd_err = std::max(hdd_err, std::fabs(hdd.derivative(2) + 1));
    euler_err = std::max(euler_err, std::fabs(euler.derivative(0) - poly(t)));
    hdd.advance(poly(t), T);
    euler.advance(poly(t), T);
  }
  // The Taylor prediction of a quadratic is exact; Euler's misses T²/2·z_2 every step.
  REQUIRE(hdd_err == 0.0);
  REQUIRE(euler_err > 1e-5);
}

TEST_CASE("LevantDifferentiator (homogeneous discrete): without noise the error of the i-th "
          "derivative is O(T^(n-i+1)), n = 1..5",
          "[differentiators][levant][accuracy]") {
  const auto check = [](const auto& slopes, int n) {
    for (int i = 0; i <= n; ++i) {
      CAPTURE(n, i, slopes[static_cast<std::size_t>(i)]);
      REQUIRE(std::fabs(slopes[static_cast<std::size_t>(i)] - (n - i + 1)) < 0.35);
    }
  };
  check(period_slopes<1, HomogeneousDiscrete>(kPeriods), 1);
  check(period_slopes<2, HomogeneousDiscrete>(kPeriods), 2);
  check(period_slopes<3, HomogeneousDiscrete>(kPeriods), 3);
  check(period_slopes<4, HomogeneousDiscrete>(kPeriods), 4);
  check(period_slopes<5, HomogeneousDiscrete>(kPeriods), 5);
}

TEST_CASE("LevantDifferentiator (plain Euler): same as the homogeneous form for n = 1, loses "
          "the T^(n-i+1) order of the derivatives for n >= 2",
          "[differentiators][levant][accuracy]") {
  const auto e1 = steady_errors<1, ExplicitEuler>(0.005, 0.0);
  const auto t1 = steady_errors<1, HomogeneousDiscrete>(0.005, 0.0);
  REQUIRE(e1 == t1);  // no Taylor terms for n = 1: bit-for-bit the same algorithm
  const auto s3 = period_slopes<3, ExplicitEuler>(kPeriods);
  CAPTURE(s3[0], s3[1], s3[2], s3[3]);
  REQUIRE(s3[1] < 1.5);  // the homogeneous form gives 3
  REQUIRE(s3[2] < 1.5);  // the homogeneous form gives 2
  const auto s5 = period_slopes<5, ExplicitEuler>(kPeriods);
  CAPTURE(s5[1], s5[2]);
  REQUIRE(s5[1] < 1.5);  // the homogeneous form gives 5
}

TEST_CASE("LevantDifferentiator: with noise |eta| <= eps the error of the i-th derivative "
          "scales as eps^((n-i+1)/(n+1))",
          "[differentiators][levant][noise]") {
  const double T = 1e-4;
  const auto check = [](const auto& slopes, int n) {
    for (int i = 0; i <= n; ++i) {
      const double expected = static_cast<double>(n - i + 1) / (n + 1);
      CAPTURE(n, i, slopes[static_cast<std::size_t>(i)], expected);
      REQUIRE(std::fabs(slopes[static_cast<std::size_t>(i)] - expected) < 0.1);
    }
  };
  check(noise_slopes<1>(T, {1e-2, 1e-3, 1e-4, 1e-5}), 1);
  check(noise_slopes<2>(T, {1e-2, 1e-3, 1e-4, 1e-5}), 2);
  check(noise_slopes<3>(T, {1e-2, 1e-3, 1e-4}), 3);
}

TEST_CASE("LevantDifferentiator: float converges like double",
          "[differentiators][levant][float]") {
  LevantDifferentiator<float, 2> d(float(lipschitz_of_f(2)));
  const float T = 1e-3f;
  float worst = 0.0f;
  for (int k = 0; k < 20000; ++k) {
    const double t = k * 1e-3;
    if (k >= 10000) worst = std::max(worst, std::fabs(d.derivative(1) - float(f_derivative(1, t))));
    d.advance(float(f_derivative(0, t)), T);
  }
  REQUIRE(worst < 1e-3f);  // double gives ≈ 1e-4 here: float rounding adds little
}

TEST_CASE("LevantDifferentiator: a vector signal is differentiated channel by channel",
          "[differentiators][levant][vector]") {
  LevantDifferentiator<Eigen::Vector2d, 2> vec(10.0);
  LevantDifferentiator<double, 2> a(10.0), b(10.0);
  for (int k = 0; k < 500; ++k) {
    const double t = k * 1e-3;
    const Eigen::Vector2d f(std::sin(t), std::cos(2 * t));
    vec.advance(f, 1e-3);
    a.advance(f[0], 1e-3);
    b.advance(f[1], 1e-3);
  }
  for (int i = 0; i <= 2; ++i) {
    REQUIRE(vec.derivative(i)[0] == a.derivative(i));
    REQUIRE(vec.derivative(i)[1] == b.derivative(i));
  }
}
