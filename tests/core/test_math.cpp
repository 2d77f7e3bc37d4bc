// Tests of include/hosm/core/math.hpp: sign and the signed powers sig(x)^p = |x|^p·sign(x)
// (docs/equations.md#notation), scalar and channel-wise.

#include <hosm/core/math.hpp>

#include "../support/approx.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace {

using hosm::test::close_to;

/// Signs and magnitudes that stress the signed powers: zeros, the smallest normal and
/// subnormal numbers, ±1e-300 (double) or its float analogue, ordinary values, perfect cubes,
/// and very large values.
template <class S>
std::vector<S> value_table() {
  using L = std::numeric_limits<S>;
  const S tiny = sizeof(S) >= sizeof(double) ? static_cast<S>(1e-300) : static_cast<S>(1e-38);
  const S huge = sizeof(S) >= sizeof(double) ? static_cast<S>(1e300) : static_cast<S>(1e38);
  const std::vector<S> magnitudes = {
      L::denorm_min(), L::min() / S(4), L::min(), tiny,     S(1e-20), S(1e-7), S(1e-3),
      S(0.25),         S(0.5),          S(1),     S(2),     S(3.7),   S(8),    S(27),
      S(1000),         S(12345.678),    S(1e15),  S(1e30),  huge,     L::max()};
  std::vector<S> values = {S(0), -S(0)};
  for (const S m : magnitudes) {
    values.push_back(m);
    values.push_back(-m);
  }
  return values;
}

/// The reference |x|^p·sign(x), evaluated in long double and rounded once to S, of x after
/// flush_subnormal (a subnormal x is taken as a zero of its sign, core/math.hpp).
template <class S>
S reference_sig(S x, long double p) {
  if (std::fabs(x) < std::numeric_limits<S>::min()) return std::copysign(S(0), x);
  const long double xl = static_cast<long double>(x);
  const long double s = xl > 0.0L ? 1.0L : (xl < 0.0L ? -1.0L : 0.0L);
  return static_cast<S>(std::pow(std::fabs(xl), p) * s);
}

/// A few ulp relative, and one subnormal step absolute (results that underflow).
template <class S>
void require_close(S actual, S expected) {
  INFO("actual " << actual << ", expected " << expected);
  if (!std::isfinite(expected)) {
    REQUIRE(actual == expected);
  } else {
    REQUIRE_THAT(actual, close_to(expected, S(4) * std::numeric_limits<S>::epsilon(),
                                  std::numeric_limits<S>::denorm_min()));
  }
}

}  // namespace

TEMPLATE_TEST_CASE("sign: +1, -1, and 0 for zero and NaN", "[core][math]", float, double) {
  using S = TestType;
  using L = std::numeric_limits<S>;
  STATIC_REQUIRE(hosm::sign(S(-2)) == S(-1));
  STATIC_REQUIRE(hosm::sign(S(0)) == S(0));

  CHECK(hosm::sign(S(0)) == S(0));
  CHECK(hosm::sign(-S(0)) == S(0));
  CHECK(hosm::sign(L::quiet_NaN()) == S(0));
  CHECK(hosm::sign(-L::quiet_NaN()) == S(0));
  CHECK(hosm::sign(L::infinity()) == S(1));
  CHECK(hosm::sign(-L::infinity()) == S(-1));
  CHECK(hosm::sign(L::denorm_min()) == S(1));
  CHECK(hosm::sign(-L::denorm_min()) == S(-1));
  for (const S x : value_table<S>()) {
    INFO("x = " << x);
    const S expected = x > S(0) ? S(1) : (x < S(0) ? S(-1) : S(0));
    CHECK(hosm::sign(x) == expected);
  }
  // Exactly +0 (not −0) for both zeros and for NaN of either sign.
  CHECK_FALSE(std::signbit(hosm::sign(-S(0))));
  CHECK_FALSE(std::signbit(hosm::sign(S(0))));
  CHECK_FALSE(std::signbit(hosm::sign(-L::quiet_NaN())));
  // The run-time form agrees with the constant-evaluated one.
  constexpr S c_neg = hosm::sign(S(-0.5));
  constexpr S c_zero = hosm::sign(-S(0));
  volatile S neg = S(-0.5);
  volatile S zero = -S(0);
  CHECK(hosm::sign(static_cast<S>(neg)) == c_neg);
  CHECK(hosm::sign(static_cast<S>(zero)) == c_zero);
  CHECK(std::signbit(hosm::sign(static_cast<S>(zero))) == std::signbit(c_zero));
}

TEMPLATE_TEST_CASE("sig_half, sig_third, sig_two_thirds equal |x|^p·sign(x)", "[core][math]",
                   float, double) {
  using S = TestType;
  for (const S x : value_table<S>()) {
    INFO("x = " << x);
    require_close(hosm::sig_half(x), reference_sig(x, 0.5L));
    require_close(hosm::sig_third(x), reference_sig(x, 1.0L / 3.0L));
    require_close(hosm::sig_two_thirds(x), reference_sig(x, 2.0L / 3.0L));
  }
}

TEMPLATE_TEST_CASE("sig_half of perfect squares is exact (sqrt is correctly rounded)",
                   "[core][math]", float, double) {
  using S = TestType;
  CHECK(hosm::sig_half(S(4)) == S(2));
  CHECK(hosm::sig_half(S(-2.25)) == S(-1.5));
  CHECK(hosm::sig_half(S(-1)) == S(-1));
  CHECK(hosm::sig_half(S(0.0625)) == S(0.25));
}

TEMPLATE_TEST_CASE("sig(x, p) for a general exponent equals |x|^p·sign(x)", "[core][math]",
                   float, double) {
  using S = TestType;
  const std::vector<S> exponents = {S(0.1), S(0.25), S(0.7), S(0.75), S(1.5), S(2), S(3)};
  for (const S p : exponents) {
    for (const S x : value_table<S>()) {
      INFO("x = " << x << ", p = " << p);
      require_close(hosm::sig(x, p), reference_sig(x, static_cast<long double>(p)));
    }
  }
}

TEMPLATE_TEST_CASE("sig(x, p) takes the exact paths for p in {1, 1/2, 1/3, 2/3}", "[core][math]",
                   float, double) {
  using S = TestType;
  for (const S x : value_table<S>()) {
    INFO("x = " << x);
    CHECK(hosm::sig(x, S(1)) == hosm::flush_subnormal(x));
    CHECK(hosm::sig(x, S(0.5)) == hosm::sig_half(x));
    CHECK(hosm::sig(x, S(1) / S(3)) == hosm::sig_third(x));
    CHECK(hosm::sig(x, S(2) / S(3)) == hosm::sig_two_thirds(x));
  }
  // The identities above can tell the paths apart only if pow and cbrt round differently
  // somewhere on the table (glibc: pow(1000, 1/3) = 9.9999999999999982, cbrt(1000) = 10).
  bool pow_differs = false;
  for (const S x : value_table<S>()) {
    const S via_pow = std::pow(std::fabs(x), S(1) / S(3)) * hosm::sign(x);
    pow_differs = pow_differs || via_pow != hosm::sig_third(x);
  }
  CHECK(pow_differs);
}

TEMPLATE_TEST_CASE("channel-wise versions equal the scalar ones channel by channel",
                   "[core][math]", float, double) {
  using S = TestType;
  using V5 = Eigen::Matrix<S, 5, 1>;
  using V1 = Eigen::Matrix<S, 1, 1>;
  const std::vector<S> values = value_table<S>();
  REQUIRE(values.size() % 2 == 0);

  for (std::size_t start = 0; start + 5 <= values.size(); start += 3) {
    V5 v;
    for (int i = 0; i < 5; ++i) v[i] = values[start + static_cast<std::size_t>(i)];
    const V5 s = hosm::sign(v);
    const V5 h = hosm::sig_half(v);
    const V5 t = hosm::sig_third(v);
    const V5 tt = hosm::sig_two_thirds(v);
    const V5 g = hosm::sig(v, S(0.75));
    const V5 c = hosm::clamp_channels(v, S(-2), S(3));
    for (int i = 0; i < 5; ++i) {
      INFO("x = " << v[i]);
      CHECK(s[i] == hosm::sign(v[i]));
      CHECK(h[i] == hosm::sig_half(v[i]));
      CHECK(t[i] == hosm::sig_third(v[i]));
      CHECK(tt[i] == hosm::sig_two_thirds(v[i]));
      CHECK(g[i] == hosm::sig(v[i], S(0.75)));
      CHECK(c[i] == hosm::clamp_channels(v[i], S(-2), S(3)));
    }
  }

  // −27 through a volatile, so that neither side is constant-folded: at -O1 and above GCC folds
  // cbrt(−27) to −3 exactly (correctly rounded), while glibc's cbrt returns
  // −3.0000000000000004 for double, and the two sides would then differ by the compiler alone.
  volatile S minus_27 = S(-27);
  const S x = minus_27;
  const V1 one = V1::Constant(x);
  CHECK(hosm::sig_third(one)[0] == hosm::sig_third(x));
  CHECK(hosm::sig(one, S(2) / S(3))[0] == hosm::sig_two_thirds(x));
  CHECK(hosm::sign(one)[0] == S(-1));
}

TEMPLATE_TEST_CASE("signed powers are odd, monotone and continuous through 0", "[core][math]",
                   float, double) {
  using S = TestType;
  using L = std::numeric_limits<S>;
  const auto half = [](S x) { return hosm::sig_half(x); };
  const auto third = [](S x) { return hosm::sig_third(x); };
  const auto two_thirds = [](S x) { return hosm::sig_two_thirds(x); };
  const auto quarter = [](S x) { return hosm::sig(x, S(0.25)); };
  const auto three_halves = [](S x) { return hosm::sig(x, S(1.5)); };

  const auto check = [](const auto& f, S p) {
    INFO("p = " << p);
    REQUIRE(f(S(0)) == S(0));
    REQUIRE(f(-S(0)) == S(0));
    // x_j = 10^-j down to where x_j^p reaches the smallest normal: f(x_j) → 0 like x_j^p,
    // monotonically.
    const S x_min = p > S(1) ? std::pow(L::min(), S(1) / p) : L::min();
    S previous = f(S(1));
    for (S x = S(0.1); x >= x_min; x *= S(0.1)) {
      INFO("x = " << x);
      const S y = f(x);
      REQUIRE(y > S(0));
      REQUIRE(y < previous);
      REQUIRE(y <= S(1.001) * static_cast<S>(std::pow(static_cast<long double>(x),
                                                        static_cast<long double>(p))));
      REQUIRE(f(-x) == -y);
      previous = y;
    }
    // Non-decreasing on a grid that crosses 0 (no jump there, unlike sign).
    S last = f(S(-1));
    for (int i = -1000; i <= 1000; ++i) {
      const S x = static_cast<S>(i) / S(1000);
      const S y = f(x);
      INFO("x = " << x);
      REQUIRE(y >= last);
      last = y;
    }
    // The step across 0 between ±1e-6 is small: |f(1e-6) − f(−1e-6)| = 2·(1e-6)^p.
    const S eps = S(1e-6);
    REQUIRE(f(eps) - f(-eps) <=
            S(2.001) * static_cast<S>(std::pow(static_cast<long double>(eps),
                                               static_cast<long double>(p))));
  };
  check(half, S(0.5));
  check(third, S(1) / S(3));
  check(two_thirds, S(2) / S(3));
  check(quarter, S(0.25));
  check(three_halves, S(1.5));
}

TEMPLATE_TEST_CASE("clamp_channels limits every channel to [lo, hi]", "[core][math]", float,
                   double) {
  using S = TestType;
  using V3 = Eigen::Matrix<S, 3, 1>;
  CHECK(hosm::clamp_channels(S(5), S(-1), S(2)) == S(2));
  CHECK(hosm::clamp_channels(S(-5), S(-1), S(2)) == S(-1));
  CHECK(hosm::clamp_channels(S(0.5), S(-1), S(2)) == S(0.5));
  CHECK(hosm::clamp_channels(S(2), S(-1), S(2)) == S(2));
  const V3 v = hosm::clamp_channels(V3(S(-3), S(0.25), S(7)), S(-1), S(1));
  CHECK(v == V3(S(-1), S(0.25), S(1)));
}
