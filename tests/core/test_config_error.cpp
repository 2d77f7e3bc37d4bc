// Tests of include/hosm/core/config_error.hpp: parameter checks, their messages, enforce and
// the non-throwing factory try_make.

#include <hosm/controllers/smooth_pi.hpp>
#include <hosm/core/config_error.hpp>

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_exception.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::MessageMatches;

namespace {

/// A component with two parameters that counts its constructions, to show that try_make
/// builds nothing when the check fails.
struct Probe {
  static inline int constructed = 0;
  double gain;
  double width;

  Probe(double g, double w) : gain(g), width(w) {
    ++constructed;
    hosm::enforce(check(g, w));
  }
  [[nodiscard]] static hosm::ConfigStatus check(double g, double w) noexcept {
    return hosm::config::first_error(hosm::config::positive("Probe", "gain", g),
                                     hosm::config::non_negative("Probe", "width", w));
  }
};

bool same_text(const char* a, const char* b) {
  return a != nullptr && b != nullptr && std::strcmp(a, b) == 0;
}

}  // namespace

TEST_CASE("a default ConfigStatus is ok", "[core][config]") {
  constexpr hosm::ConfigStatus s{};
  STATIC_REQUIRE(s.ok());
  STATIC_REQUIRE(static_cast<bool>(s));
  STATIC_REQUIRE(hosm::config::ok.ok());
  STATIC_REQUIRE(std::is_trivially_copyable_v<hosm::ConfigStatus>);
  CHECK(s.message() == "ok");
}

TEST_CASE("ConfigStatus::message names component, parameter, requirement and value",
          "[core][config]") {
  const hosm::ConfigStatus s = hosm::config::positive("SmoothPI", "alpha1", -1.0);
  REQUIRE_FALSE(s.ok());
  REQUIRE_FALSE(static_cast<bool>(s));
  CHECK(same_text(s.component, "SmoothPI"));
  CHECK(same_text(s.parameter, "alpha1"));
  CHECK(s.value == -1.0);
  CHECK(s.message() == "hosm::SmoothPI: parameter 'alpha1' must be finite and > 0, got -1");

  const hosm::ConfigStatus not_a_number = hosm::config::finite("Deadband", "width", std::nan(""));
  CHECK_THAT(not_a_number.message(), ContainsSubstring("hosm::Deadband") &&
                                  ContainsSubstring("'width'") && ContainsSubstring("nan"));
  // The value is printed with round-trip precision.
  const hosm::ConfigStatus precise = hosm::config::require(false, "X", "p", 0.1, "< 0");
  CHECK_THAT(precise.message(), ContainsSubstring("got 0.10000000000000001"));
}

TEMPLATE_TEST_CASE("positive, non_negative and finite accept and reject the right values",
                   "[core][config]", float, double) {
  using S = TestType;
  using L = std::numeric_limits<S>;
  const S nan = L::quiet_NaN();
  const S inf = L::infinity();

  CHECK(hosm::config::positive("C", "p", S(1e-30)).ok());
  CHECK(hosm::config::positive("C", "p", L::denorm_min()).ok());
  CHECK_FALSE(hosm::config::positive("C", "p", S(0)).ok());
  CHECK_FALSE(hosm::config::positive("C", "p", -S(0)).ok());
  CHECK_FALSE(hosm::config::positive("C", "p", S(-1)).ok());
  CHECK_FALSE(hosm::config::positive("C", "p", nan).ok());
  CHECK_FALSE(hosm::config::positive("C", "p", inf).ok());

  CHECK(hosm::config::non_negative("C", "p", S(0)).ok());
  CHECK(hosm::config::non_negative("C", "p", -S(0)).ok());
  CHECK(hosm::config::non_negative("C", "p", S(3)).ok());
  CHECK_FALSE(hosm::config::non_negative("C", "p", -L::denorm_min()).ok());
  CHECK_FALSE(hosm::config::non_negative("C", "p", nan).ok());
  CHECK_FALSE(hosm::config::non_negative("C", "p", inf).ok());

  CHECK(hosm::config::finite("C", "p", -L::max()).ok());
  CHECK(hosm::config::finite("C", "p", S(0)).ok());
  CHECK_FALSE(hosm::config::finite("C", "p", nan).ok());
  CHECK_FALSE(hosm::config::finite("C", "p", -inf).ok());

  const hosm::ConfigStatus s = hosm::config::positive("C", "p", S(-0.5));
  CHECK(s.value == -0.5);
}

TEST_CASE("require fails exactly when its condition is false", "[core][config]") {
  STATIC_REQUIRE(hosm::config::require(true, "C", "n", 3.0, ">= 1").ok());
  constexpr hosm::ConfigStatus bad = hosm::config::require(false, "C", "n", 0.0, ">= 1");
  STATIC_REQUIRE_FALSE(bad.ok());
  CHECK(bad.message() == "hosm::C: parameter 'n' must be >= 1, got 0");
}

TEST_CASE("first_error returns the first failing status, or ok", "[core][config]") {
  using hosm::config::first_error;
  using hosm::config::require;
  const auto good = require(true, "C", "good", 1.0, "x");
  const auto bad_a = require(false, "C", "a", 1.0, "x");
  const auto bad_b = require(false, "C", "b", 2.0, "x");

  CHECK(first_error().ok());
  CHECK(first_error(good).ok());
  CHECK(first_error(good, good, good).ok());
  CHECK(same_text(first_error(bad_a).parameter, "a"));
  CHECK(same_text(first_error(good, bad_a, bad_b).parameter, "a"));
  CHECK(same_text(first_error(good, bad_b, bad_a).parameter, "b"));
  CHECK(same_text(first_error(bad_b, good, bad_a).parameter, "b"));
  CHECK(first_error(good, bad_b, bad_a).value == 2.0);
  // Usable in constant expressions.
  constexpr auto folded =
      first_error(require(true, "C", "x", 0, ""), require(false, "C", "y", 7, ""));
  STATIC_REQUIRE(folded.value == 7.0);
}

TEST_CASE("enforce throws std::invalid_argument with the status message", "[core][config]") {
  CHECK_NOTHROW(hosm::enforce(hosm::config::ok));
  CHECK_NOTHROW(hosm::enforce(hosm::config::positive("C", "p", 2.0)));

  const hosm::ConfigStatus bad = hosm::config::positive("SmoothPI", "alpha0", -3.0);
  REQUIRE_THROWS_AS(hosm::enforce(bad), std::invalid_argument);
  REQUIRE_THROWS_WITH(hosm::enforce(bad), bad.message());
  REQUIRE_THROWS_MATCHES(hosm::enforce(bad), std::invalid_argument,
                         MessageMatches(ContainsSubstring("SmoothPI") &&
                                        ContainsSubstring("alpha0") &&
                                        ContainsSubstring("-3")));
}

TEST_CASE("a component's constructor rejects a bad parameter by name", "[core][config]") {
  REQUIRE_THROWS_MATCHES(hosm::SmoothPI<double>(-1.0, 5.0), std::invalid_argument,
                         MessageMatches(ContainsSubstring("SmoothPI") &&
                                        ContainsSubstring("'alpha1'") &&
                                        ContainsSubstring("got -1")));
  REQUIRE_THROWS_MATCHES(hosm::SmoothPI<double>(1.0, 0.0), std::invalid_argument,
                         MessageMatches(ContainsSubstring("'alpha0'") &&
                                        ContainsSubstring("got 0")));
}

TEST_CASE("try_make returns the error without throwing, or the component", "[core][config]") {
  SECTION("bad parameter: an error Result, nothing thrown") {
    auto made = hosm::try_make<hosm::SmoothPI<double>>(-1.0, 5.0);
    CHECK_NOTHROW(hosm::try_make<hosm::SmoothPI<double>>(-1.0, 5.0));
    REQUIRE_FALSE(made.ok());
    REQUIRE_FALSE(static_cast<bool>(made));
    CHECK(same_text(made.error().component, "SmoothPI"));
    CHECK(same_text(made.error().parameter, "alpha1"));
    CHECK(made.error().value == -1.0);
    CHECK_THAT(made.error().message(), ContainsSubstring("alpha1"));

    auto second = hosm::try_make<hosm::SmoothPI<double>>(1.0, std::nan(""));
    REQUIRE_FALSE(second.ok());
    CHECK(same_text(second.error().parameter, "alpha0"));
  }
  SECTION("good parameters: a value, built with them") {
    auto made = hosm::try_make<hosm::SmoothPI<double>>(0.05, 5.0);
    REQUIRE(made.ok());
    REQUIRE(static_cast<bool>(made));
    CHECK(made.error().ok());
    CHECK(made.value().alpha1() == 0.05);
    CHECK(made.value().alpha0() == 5.0);
    const hosm::SmoothPI<double> moved = made.value();
    CHECK(moved.alpha0() == 5.0);
  }
  SECTION("the check runs before the constructor") {
    Probe::constructed = 0;
    auto bad = hosm::try_make<Probe>(1.0, -2.0);
    REQUIRE_FALSE(bad.ok());
    CHECK(same_text(bad.error().parameter, "width"));
    CHECK(Probe::constructed == 0);
    auto good = hosm::try_make<Probe>(1.0, 0.0);
    REQUIRE(good.ok());
    CHECK(Probe::constructed == 1);
    CHECK(good.value().gain == 1.0);
  }
}

TEST_CASE("value() of an error Result throws the error instead of being undefined",
          "[core][config]") {
  auto made = hosm::try_make<hosm::SmoothPI<double>>(-1.0, 5.0);
  REQUIRE_FALSE(made.ok());
  const std::string message = "hosm::SmoothPI: parameter 'alpha1' must be finite and > 0, got -1";
  CHECK_THROWS_MATCHES(made.value(), std::invalid_argument, MessageMatches(Catch::Matchers::Equals(message)));
  const auto& as_const = made;
  CHECK_THROWS_AS(as_const.value(), std::invalid_argument);
  CHECK_THROWS_AS(std::move(made).value(), std::invalid_argument);

  // A Result built from an ok status still holds no value: value() fails all the same.
  hosm::Result<hosm::SmoothPI<double>> empty{hosm::config::ok};
  CHECK_FALSE(empty.ok());
  CHECK_FALSE(empty.error().ok());
  CHECK_THROWS_WITH(empty.value(), ContainsSubstring("hosm::Result"));
}
