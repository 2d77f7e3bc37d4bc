// Tests for hosm/controllers/deadband.hpp: the deadband of eq. (18), σ_db = 0 for |σ| ≤ δ,
// else σ (a hard deadband, docs/equations.md#deadband), and Deadbanded<Term>.

#include <hosm/controllers/deadband.hpp>
#include <hosm/controllers/linear.hpp>
#include <hosm/controllers/smooth_pi.hpp>
#include <hosm/core/concepts.hpp>

#include "../support/approx.hpp"
#include "../support/channelwise.hpp"
#include "../support/reference.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_exception.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace {

using hosm::test::tiny;

using hosm::Deadband;
using hosm::Deadbanded;
using hosm::Sample;
using hosm::SmoothPI;
using hosm::test::close_to;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::MessageMatches;

/// A term that records the σ it is handed, to see what the deadband lets through.
struct SigmaSpy {
  using signal_type = double;
  std::vector<Sample<double>>* outputs;
  std::vector<Sample<double>>* advances;
  double output(const Sample<double>& s) {
    outputs->push_back(s);
    return 0.0;
  }
  void advance(const Sample<double>& s, const double&) { advances->push_back(s); }
  void reset() {}
};

static_assert(hosm::ControlLaw<Deadbanded<SmoothPI<double>>>);
static_assert(hosm::ControlLaw<Deadbanded<SmoothPI<Eigen::Vector2f>>>);

}  // namespace

TEMPLATE_TEST_CASE("Deadband: |sigma| <= width gives 0 (boundary included), else sigma",
                   "[controllers][deadband]", float, double) {
  using S = TestType;
  const S width = S(2.5e-6);
  const Deadband<S> db(width);
  REQUIRE(db.width() == width);
  const S inf = std::numeric_limits<S>::infinity();
  // Inside and on the boundary: zero.
  for (const S sigma : {S(0), -S(0), tiny<S>(), -tiny<S>(), S(1e-6), S(-1e-6), width, -width,
                        std::nextafter(width, S(0)), -std::nextafter(width, S(0))}) {
    CAPTURE(sigma);
    REQUIRE(db(sigma) == S(0));
  }
  // Just outside and far outside: σ itself, not a shifted value.
  for (const S sigma : {std::nextafter(width, inf), -std::nextafter(width, inf), S(3e-6),
                        S(-3e-6), S(1), S(-1), S(1e6)}) {
    CAPTURE(sigma);
    REQUIRE(db(sigma) == sigma);
  }
}

TEMPLATE_TEST_CASE("Deadband: width 0 is the identity", "[controllers][deadband]", float, double) {
  using S = TestType;
  const Deadband<S> db(S(0));
  for (const S sigma : {S(0), tiny<S>(), -tiny<S>(), std::numeric_limits<S>::denorm_min(),
                        S(2.5e-6), S(-7)}) {
    CAPTURE(sigma);
    REQUIRE(db(sigma) == sigma);
  }
}

TEST_CASE("Deadband: a NaN passes through, so a fault downstream still sees it",
          "[controllers][deadband]") {
  const Deadband<double> db(2.5e-6);
  REQUIRE(std::isnan(db(std::numeric_limits<double>::quiet_NaN())));
  REQUIRE(db(std::numeric_limits<double>::infinity()) == std::numeric_limits<double>::infinity());
}

TEST_CASE("Deadband: channel by channel on a vector signal", "[controllers][deadband][vector]") {
  const Deadband<double> db(2.5e-6);
  const Eigen::Vector4d sigma(1e-6, -3e-6, 2.5e-6, -0.5);
  const Eigen::Vector4d out = db(sigma);
  for (int i = 0; i < 4; ++i) {
    CAPTURE(i);
    REQUIRE(out[i] == db(sigma[i]));  // a selection: exact
  }
  REQUIRE(out == Eigen::Vector4d(0.0, -3e-6, 0.0, -0.5));
  // A float deadband applies to a float signal without a double round trip.
  const Deadband<float> dbf(2.5e-6f);
  REQUIRE(dbf(Eigen::Vector2f(2.5e-6f, 2.6e-6f)) == Eigen::Vector2f(0.0f, 2.6e-6f));
}

TEST_CASE("Deadbanded: the wrapped term sees sigma_db in output and advance, with the same "
          "index, time and period",
          "[controllers][deadband]") {
  std::vector<Sample<double>> outputs;
  std::vector<Sample<double>> advances;
  Deadbanded<SigmaSpy> term(SigmaSpy{&outputs, &advances}, Deadband<double>(1e-3));
  const Sample<double> inside{4, 0.004, -5e-4, 1e-3};
  const Sample<double> outside{5, 0.005, 2e-3, 1e-3};
  (void)term.output(inside);
  term.advance(inside, 1.0);
  (void)term.output(outside);
  term.advance(outside, 1.0);
  REQUIRE(outputs.size() == 2);
  REQUIRE(advances.size() == 2);
  REQUIRE(outputs[0].sigma == 0.0);
  REQUIRE(advances[0].sigma == 0.0);
  REQUIRE(outputs[1].sigma == 2e-3);
  REQUIRE(advances[1].sigma == 2e-3);
  for (const auto* seen : {&outputs, &advances}) {
    REQUIRE((*seen)[0].index == 4);
    REQUIRE((*seen)[0].time == 0.004);
    REQUIRE((*seen)[0].period == 1e-3);
    REQUIRE((*seen)[1].index == 5);
  }
  REQUIRE(term.deadband().width() == 1e-3);
}

TEMPLATE_TEST_CASE("Deadbanded<SmoothPI>: the u1 of eq. (18), inside the band only -alpha0*I "
                   "remains and I holds",
                   "[controllers][deadband]", float, double) {
  using S = TestType;
  const S T = S(1e-3);
  const S width = S(2.5e-6);
  Deadbanded wrapped{SmoothPI<S>(S(0.01), S(1)), Deadband<S>(width)};
  SmoothPI<S> plain(S(0.01), S(1));
  // Outside the band: identical to the unwrapped law.
  for (const S sigma : {S(0.5), S(-3e-6), S(1e-4)}) {
    const Sample<S> s{0, S(0), sigma, T};
    REQUIRE(wrapped.output(s) == plain.output(s));
    wrapped.advance(s, S(0));
    plain.advance(s, S(0));
    REQUIRE(wrapped.term().integral() == plain.integral());
  }
  const S I = wrapped.term().integral();
  REQUIRE(I != S(0));
  // Inside the band (boundary included): u = −α0·I, and the integral does not move.
  for (const S sigma : {S(0), S(1e-6), -width, width}) {
    CAPTURE(sigma);
    const Sample<S> s{0, S(0), sigma, T};
    REQUIRE_THAT(wrapped.output(s), close_to(S(-S(1) * I)));
    wrapped.advance(s, S(0));
    REQUIRE(wrapped.term().integral() == I);
  }
  wrapped.reset();
  REQUIRE(wrapped.term().integral() == S(0));
}

TEST_CASE("Deadbanded: a vector signal gives the scalar result per channel",
          "[controllers][deadband][vector]") {
  Deadbanded vec{SmoothPI<Eigen::Vector2d>(0.01, 1.0), Deadband<double>(2.5e-6)};
  Deadbanded ch0{SmoothPI<double>(0.01, 1.0), Deadband<double>(2.5e-6)};
  Deadbanded ch1{SmoothPI<double>(0.01, 1.0), Deadband<double>(2.5e-6)};
  const std::array<Eigen::Vector2d, 4> sigmas{
      Eigen::Vector2d(1e-6, -0.2), Eigen::Vector2d(0.3, 2e-6), Eigen::Vector2d(-2.5e-6, 1e-5),
      Eigen::Vector2d(-4e-6, 0.0)};
  for (std::size_t k = 0; k < sigmas.size(); ++k) {
    const auto idx = static_cast<std::int64_t>(k);
    const Sample<Eigen::Vector2d> s{idx, 0.0, sigmas[k], 1e-3};
    const Sample<double> s0{idx, 0.0, sigmas[k][0], 1e-3};
    const Sample<double> s1{idx, 0.0, sigmas[k][1], 1e-3};
    const Eigen::Vector2d u = vec.output(s);
    CAPTURE(k);
    REQUIRE_THAT(u[0], close_to(ch0.output(s0), 1e-12, 1e-15));
    REQUIRE_THAT(u[1], close_to(ch1.output(s1), 1e-12, 1e-15));
    vec.advance(s, u);
    ch0.advance(s0, u[0]);
    ch1.advance(s1, u[1]);
  }
  REQUIRE_THAT(vec.term().integral()[0], close_to(ch0.term().integral(), 1e-12, 1e-15));
  REQUIRE_THAT(vec.term().integral()[1], close_to(ch1.term().integral(), 1e-12, 1e-15));
}

TEMPLATE_TEST_CASE("Deadband: invalid width (negative, NaN, Inf) throws naming 'width'",
                   "[controllers][deadband][config]", float, double) {
  using S = TestType;
  for (const S bad : {S(-1e-6), S(-1), std::numeric_limits<S>::quiet_NaN(),
                      std::numeric_limits<S>::infinity(), -std::numeric_limits<S>::infinity()}) {
    CAPTURE(bad);
    REQUIRE_THROWS_MATCHES(Deadband<S>(bad), std::invalid_argument,
                           MessageMatches(ContainsSubstring("Deadband") &&
                                          ContainsSubstring("'width'")));
    REQUIRE_FALSE(Deadband<S>::check(bad).ok());
    REQUIRE_FALSE(hosm::try_make<Deadband<S>>(bad).ok());
  }
  REQUIRE(Deadband<S>::check(S(0)).ok());
  REQUIRE(Deadband<S>::check(S(2.5e-6)).ok());
}

TEMPLATE_TEST_CASE("Deadbanded: the channel kernels see sigma_db like the whole-signal term, bit "
                   "for bit",
                   "[controllers][deadband][channelwise]", float, double) {
  using V = Eigen::Matrix<TestType, 4, 1>;
  using Term = Deadbanded<SmoothPI<V>>;
  STATIC_REQUIRE(hosm::ChannelwiseLaw<Term>);
  // Width 1e-6: channel 2 (|σ| ~ 1e-7 … 5e-6) goes in and out of the deadband.
  const Term law(SmoothPI<V>(TestType(0.01), TestType(1)), Deadband<TestType>(TestType(1e-6)));
  hosm::test::require_law_kernels_match(
      law, law, [](const Term& t) { return std::vector<V>{t.term().integral()}; });
}
