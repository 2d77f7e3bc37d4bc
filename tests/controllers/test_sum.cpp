// Tests for hosm/controllers/sum.hpp: control laws added term by term (eqs. 11, 14, 18, 19).

#include <hosm/controllers/continuous_first_order.hpp>
#include <hosm/controllers/linear.hpp>
#include <hosm/controllers/smooth_pi.hpp>
#include <hosm/controllers/sum.hpp>
#include <hosm/controllers/super_twisting.hpp>
#include <hosm/core/concepts.hpp>
#include <hosm/paper/laws.hpp>

#include "../support/approx.hpp"
#include "../support/channelwise.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using hosm::LawSum;
using hosm::Linear;
using hosm::Sample;
using hosm::SmoothPI;
using hosm::SuperTwisting;
using hosm::test::close_to;

/// A term that returns a fixed value and logs every call into a shared journal.
struct Recorder {
  using signal_type = double;
  char name;
  double value;
  std::string* journal;
  std::vector<double>* applied;
  std::vector<std::int64_t>* indices;
  int resets = 0;

  double output(const Sample<double>&) {
    *journal += name;
    return value;
  }
  void advance(const Sample<double>& s, const double& u) {
    *journal += static_cast<char>(name - 'a' + 'A');
    applied->push_back(u);
    indices->push_back(s.index);
  }
  void reset() {
    *journal += '0';
    ++resets;
  }
};

static_assert(hosm::ControlLaw<Recorder>);

using L = Linear<double>;
using P = SmoothPI<double>;
using ST = SuperTwisting<double>;
using C = hosm::ContinuousFirstOrder<double>;

// a + b + c flattens into one LawSum; nested sums flatten too.
static_assert(std::is_same_v<decltype(L(1.0) + P(1.0, 1.0)), LawSum<L, P>>);
static_assert(std::is_same_v<decltype(L(1.0) + P(1.0, 1.0) + ST(1.0, 1.0)), LawSum<L, P, ST>>);
static_assert(std::is_same_v<decltype((L(1.0) + P(1.0, 1.0)) + (ST(1.0, 1.0) + C(1.0))),
                             LawSum<L, P, ST, C>>);
static_assert(std::is_same_v<decltype(hosm::sum(L(1.0))), LawSum<L>>);
static_assert(std::is_same_v<decltype(hosm::sum(L(1.0), hosm::sum(P(1.0, 1.0), C(1.0)))),
                             LawSum<L, P, C>>);
static_assert(LawSum<L, P, ST>::size == 3);
static_assert(hosm::ControlLaw<LawSum<L, P, ST>>);
static_assert(hosm::ControlLaw<LawSum<Linear<Eigen::Vector2d>, SmoothPI<Eigen::Vector2d>>>);

}  // namespace

TEST_CASE("LawSum: output is the sum of the terms, evaluated left to right",
          "[controllers][sum]") {
  // A user's own law lives outside namespace hosm, so ADL does not find hosm::operator+.
  using hosm::operator+;
  std::string journal;
  std::vector<double> applied;
  std::vector<std::int64_t> indices;
  auto law = Recorder{'a', 1.0, &journal, &applied, &indices} +
             Recorder{'b', 20.0, &journal, &applied, &indices} +
             Recorder{'c', 300.0, &journal, &applied, &indices};
  static_assert(decltype(law)::size == 3);
  const Sample<double> s{7, 0.007, 0.5, 1e-3};
  REQUIRE(law.output(s) == 321.0);
  REQUIRE(journal == "abc");
}

TEST_CASE("LawSum: advance hands every term the same sample and the TOTAL applied control",
          "[controllers][sum]") {
  std::string journal;
  std::vector<double> applied;
  std::vector<std::int64_t> indices;
  auto law = hosm::sum(Recorder{'a', 1.0, &journal, &applied, &indices},
                       Recorder{'b', 2.0, &journal, &applied, &indices},
                       Recorder{'c', 3.0, &journal, &applied, &indices});
  const Sample<double> s{11, 0.011, -0.25, 1e-3};
  const double u = law.output(s);
  const double saturated = u / 2.0;  // whatever the caller really applied
  law.advance(s, saturated);
  REQUIRE(journal == "abcABC");
  REQUIRE(applied == std::vector<double>{saturated, saturated, saturated});
  REQUIRE(indices == std::vector<std::int64_t>{11, 11, 11});
  law.reset();
  REQUIRE(journal == "abcABC000");
  REQUIRE(law.term<0>().resets == 1);
  REQUIRE(law.term<2>().resets == 1);
  REQUIRE(law.term<1>().value == 2.0);
}

TEMPLATE_TEST_CASE("LawSum: Linear + SmoothPI + SuperTwisting equals the terms added by hand",
                   "[controllers][sum]", float, double) {
  using S = TestType;
  auto law = Linear<S>(S(10)) + SmoothPI<S>(S(0.05), S(5)) + SuperTwisting<S>(S(1.05), S(1.4));
  Linear<S> a(S(10));
  SmoothPI<S> b(S(0.05), S(5));
  SuperTwisting<S> c(S(1.05), S(1.4));
  const std::array<S, 7> sigmas{S(1), S(-0.5), S(0), S(1e-6), S(-2), S(0.25), S(-1e-9)};
  for (std::size_t k = 0; k < sigmas.size(); ++k) {
    const Sample<S> s{static_cast<std::int64_t>(k), static_cast<S>(k) * S(1e-3), sigmas[k],
                      S(1e-3)};
    const S expected = S(S(a.output(s) + b.output(s)) + c.output(s));
    const S u = law.output(s);
    CAPTURE(k);
    REQUIRE_THAT(u, close_to(expected, S(16) * std::numeric_limits<S>::epsilon(),
                             S(16) * std::numeric_limits<S>::epsilon()));
    law.advance(s, u);
    a.advance(s, u);
    b.advance(s, u);
    c.advance(s, u);
  }
  REQUIRE(law.template term<1>().integral() == b.integral());
  REQUIRE(law.template term<2>().integral() == c.integral());
  law.reset();
  REQUIRE(law.template term<1>().integral() == S(0));
  REQUIRE(law.template term<2>().integral() == S(0));
}

TEST_CASE("LawSum: a vector signal gives the scalar result per channel",
          "[controllers][sum][vector]") {
  using V = Eigen::Vector2d;
  auto vec = Linear<V>(10.0) + SmoothPI<V>(0.05, 5.0);
  auto ch0 = Linear<double>(10.0) + SmoothPI<double>(0.05, 5.0);
  auto ch1 = Linear<double>(10.0) + SmoothPI<double>(0.05, 5.0);
  const std::array<V, 4> sigmas{V(1.0, -1e-300), V(-0.5, 0.0), V(0.0, 3.0), V(2e-6, -1e-6)};
  for (std::size_t k = 0; k < sigmas.size(); ++k) {
    const auto idx = static_cast<std::int64_t>(k);
    const Sample<V> s{idx, 0.0, sigmas[k], 1e-3};
    const Sample<double> s0{idx, 0.0, sigmas[k][0], 1e-3};
    const Sample<double> s1{idx, 0.0, sigmas[k][1], 1e-3};
    const V u = vec.output(s);
    CAPTURE(k);
    REQUIRE_THAT(u[0], close_to(ch0.output(s0), 1e-12, 1e-15));
    REQUIRE_THAT(u[1], close_to(ch1.output(s1), 1e-12, 1e-15));
    vec.advance(s, u);
    ch0.advance(s0, u[0]);
    ch1.advance(s1, u[1]);
  }
}

TEST_CASE("LawSum: constructible from a tuple, terms() exposes it", "[controllers][sum]") {
  LawSum<L, C> law(std::tuple<L, C>(L(2.0), C(4.0)));
  REQUIRE(std::get<0>(law.terms()).gain() == 2.0);
  REQUIRE(law.term<1>().rho() == 4.0);
  REQUIRE_THAT(law.output(Sample<double>{0, 0.0, 0.25, 1e-3}), close_to(-0.5 - 2.0));
}


TEMPLATE_TEST_CASE("LawSum: on a vector signal the fused channel-by-channel pass equals the "
                   "term-by-term pass bit for bit (eq. 14 terms)",
                   "[controllers][sum][vector][channelwise]", float, double) {
  using V = Eigen::Matrix<TestType, 4, 1>;
  using S = TestType;
  auto fused = hosm::paper::eq14_law<V>();
  STATIC_REQUIRE(decltype(fused)::channelwise);
  using Comp = hosm::paper::PaperCompensation<V>;
  auto per_term = hosm::sum(hosm::test::WholeSignalOnly<Linear<V>>{Linear<V>(S(10))},
                            hosm::test::WholeSignalOnly<SmoothPI<V>>{SmoothPI<V>(S(0.05), S(5))},
                            hosm::test::WholeSignalOnly<Comp>{hosm::paper::paper_compensation<V>()});
  STATIC_REQUIRE_FALSE(decltype(per_term)::channelwise);
  const auto sigmas = hosm::test::kernel_sigmas<S>();
  for (std::size_t k = 0; k < sigmas.size(); ++k) {
    const Sample<V> s{static_cast<std::int64_t>(k), S(1e-3) * static_cast<S>(k), sigmas[k],
                      S(1e-3)};
    const V u = fused.output(s);
    CAPTURE(k);
    REQUIRE(hosm::test::same_bits(u, per_term.output(s)));
    const V applied = V(S(0.9) * u);
    fused.advance(s, applied);
    per_term.advance(s, applied);
    const auto& a = fused.template term<2>();
    const auto& b = per_term.template term<2>().law;
    REQUIRE(hosm::test::same_bits(fused.template term<1>().integral(),
                                  per_term.template term<1>().law.integral()));
    REQUIRE(hosm::test::same_bits(a.estimate(), b.estimate()));
    REQUIRE(hosm::test::same_bits(a.observer().sigma_hat(), b.observer().sigma_hat()));
    REQUIRE(hosm::test::same_bits(a.filter().second().z1(), b.filter().second().z1()));
  }
}

TEST_CASE("LawSum: a sum with one term that has no channel kernel still works term by term",
          "[controllers][sum][vector][channelwise]") {
  using V = Eigen::Vector2d;
  auto mixed = Linear<V>(10.0) + hosm::ContinuousFirstOrder<V>(1.05);
  STATIC_REQUIRE_FALSE(decltype(mixed)::channelwise);
  const Sample<V> s{0, 0.0, V(0.5, -2.0), 1e-3};
  const V u = mixed.output(s);
  REQUIRE(u[0] == -10.0 * 0.5 + -1.05 * std::sqrt(0.5));
  REQUIRE(u[1] == -10.0 * -2.0 + 1.05 * std::sqrt(2.0));
}
