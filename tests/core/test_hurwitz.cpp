// Tests of include/hosm/core/hurwitz.hpp: the Routh–Hurwitz test of a monic polynomial,
// against closed-form stability conditions and known factorizations.

#include <hosm/core/hurwitz.hpp>

#include <catch2/catch_test_macros.hpp>

#include <array>
#include <cmath>
#include <limits>

TEST_CASE("routh_failing_row: (s + 1)^M is Hurwitz for M = 1 to 6", "[core][hurwitz]") {
  CHECK(hosm::routh_failing_row(std::array<double, 1>{1.0}) == 0);
  CHECK(hosm::routh_failing_row(std::array<double, 2>{2.0, 1.0}) == 0);
  CHECK(hosm::routh_failing_row(std::array<double, 3>{3.0, 3.0, 1.0}) == 0);
  CHECK(hosm::routh_failing_row(std::array<double, 4>{4.0, 6.0, 4.0, 1.0}) == 0);
  CHECK(hosm::routh_failing_row(std::array<double, 5>{5.0, 10.0, 10.0, 5.0, 1.0}) == 0);
  CHECK(hosm::is_hurwitz(std::array<double, 6>{6.0, 15.0, 20.0, 15.0, 6.0, 1.0}));
}

TEST_CASE("routh_failing_row: the cubic s^3 + a s^2 + b s + c is Hurwitz exactly when a, b, c > 0 "
          "and a b > c",
          "[core][hurwitz]") {
  const double values[] = {-1.0, 0.0, 0.25, 0.5, 1.0, 2.0, 3.0, 5.0};
  int hurwitz = 0;
  for (double a : values) {
    for (double b : values) {
      for (double c : values) {
        INFO("a = " << a << ", b = " << b << ", c = " << c);
        const bool expected = a > 0.0 && b > 0.0 && c > 0.0 && a * b > c;
        CHECK(hosm::is_hurwitz(std::array<double, 3>{a, b, c}) == expected);
        hurwitz += expected ? 1 : 0;
      }
    }
  }
  CHECK(hurwitz > 50);  // the grid has both outcomes in numbers
}

TEST_CASE("routh_failing_row: names the first row whose first entry is not positive",
          "[core][hurwitz]") {
  // s^2 − s + 1: row 1 (a_1 = −1).
  CHECK(hosm::routh_failing_row(std::array<double, 2>{-1.0, 1.0}) == 1);
  // s^3 + s^2 + s + 1 = (s + 1)(s^2 + 1), roots on the imaginary axis: row 2 is 0.
  CHECK(hosm::routh_failing_row(std::array<double, 3>{1.0, 1.0, 1.0}) == 2);
  // s^3 + s^2 + s + 2 (a·b < c): row 2 is −1.
  CHECK(hosm::routh_failing_row(std::array<double, 3>{1.0, 1.0, 2.0}) == 2);
  // s^3 + 2s^2 + s − 1: only the last row (a_3 < 0).
  CHECK(hosm::routh_failing_row(std::array<double, 3>{2.0, 1.0, -1.0}) == 3);
  // s^4 + 4s^3 + 6s^2 + 4s − 1 (the constant of (s + 1)^4 made −1): rows 1 to 3 are 4, 5 and
  // 4.8, row 4 is −1.
  CHECK(hosm::routh_failing_row(std::array<double, 4>{4.0, 6.0, 4.0, -1.0}) == 4);
  // (s − 1)(s + 1)^3 = s^4 + 2s^3 − 2s − 1: row 3 is 0.
  CHECK(hosm::routh_failing_row(std::array<double, 4>{2.0, 0.0, -2.0, -1.0}) == 3);
}

TEST_CASE("routh_failing_row: a non-finite coefficient is never Hurwitz", "[core][hurwitz]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(hosm::routh_failing_row(std::array<double, 2>{nan, 1.0}) == 1);
  CHECK(hosm::routh_failing_row(std::array<double, 2>{inf, 1.0}) == 1);
  CHECK_FALSE(hosm::is_hurwitz(std::array<double, 3>{3.0, 3.0, nan}));
  CHECK_FALSE(hosm::is_hurwitz(std::array<double, 3>{3.0, inf, 1.0}));
}
