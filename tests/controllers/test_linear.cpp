// Tests for hosm/controllers/linear.hpp: the term u = −k·σ of eqs. (14), (18), (19).

#include <hosm/controllers/linear.hpp>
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
#include <limits>
#include <stdexcept>
#include <vector>

namespace {

using hosm::test::tiny;

using hosm::Linear;
using hosm::Sample;
using hosm::test::close_to;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::MessageMatches;

/// The smallest magnitude worth testing: ~1e-300 in double, the smallest normal float.
template <hosm::Signal V>
Sample<V> sample_at(const V& sigma, hosm::scalar_of<V> T = hosm::scalar_of<V>(1e-3),
                    std::int64_t k = 0) {
  return Sample<V>{k, static_cast<hosm::scalar_of<V>>(k) * T, sigma, T};
}

static_assert(hosm::ControlLaw<Linear<double>>);
static_assert(hosm::ControlLaw<Linear<float>>);
static_assert(hosm::ControlLaw<Linear<Eigen::Vector3d>>);

}  // namespace

TEMPLATE_TEST_CASE("Linear: u = -k*sigma at a table of points", "[controllers][linear]", float,
                   double) {
  using S = TestType;
  const std::array<S, 3> gains{S(10), S(0.5), S(3.25)};
  const std::array<S, 9> sigmas{S(0),     -S(0),    tiny<S>(), -tiny<S>(), S(1),
                                S(-2.5), S(1e-6), S(-1e3),   std::numeric_limits<S>::denorm_min()};
  for (const S k : gains) {
    Linear<S> law(k);
    REQUIRE(law.gain() == k);
    for (const S sigma : sigmas) {
      CAPTURE(k, sigma);
      const S expected = -(k * sigma);
      REQUIRE_THAT(law.output(sample_at(sigma)), close_to(expected));
      // Odd: the sign of u is opposite to the sign of σ.
      REQUIRE(law.output(sample_at(sigma)) * sigma <= S(0));
    }
  }
}

TEMPLATE_TEST_CASE("Linear: stateless, advance and reset change nothing", "[controllers][linear]",
                   float, double) {
  using S = TestType;
  Linear<S> law(S(10));
  const S before = law.output(sample_at(S(0.3)));
  for (int k = 0; k < 5; ++k) law.advance(sample_at(S(1), S(1e-3), k), S(7));
  REQUIRE(law.output(sample_at(S(0.3))) == before);
  law.reset();
  REQUIRE(law.output(sample_at(S(0.3))) == before);
  // The sample index, time and period play no role.
  REQUIRE(law.output(sample_at(S(0.3), S(0.1), 1000)) == before);
}

TEST_CASE("Linear: a vector signal gives the scalar result per channel",
          "[controllers][linear][vector]") {
  const Linear<Eigen::Vector2d> vec(4.0);
  const Linear<double> scalar(4.0);
  const Eigen::Vector2d sigma(0.75, -1e-300);
  const Eigen::Vector2d u = vec.output(sample_at(sigma));
  for (int i = 0; i < 2; ++i) {
    CAPTURE(i);
    REQUIRE_THAT(u[i], close_to(scalar.output(sample_at(sigma[i])), 1e-12, 1e-15));
  }
}

TEMPLATE_TEST_CASE("Linear: invalid gain k throws std::invalid_argument naming 'k'",
                   "[controllers][linear][config]", float, double) {
  using S = TestType;
  const std::array<S, 5> bad{S(0), -S(0), S(-1), std::numeric_limits<S>::quiet_NaN(),
                             std::numeric_limits<S>::infinity()};
  for (const S k : bad) {
    CAPTURE(k);
    REQUIRE_THROWS_MATCHES(Linear<S>(k), std::invalid_argument,
                           MessageMatches(ContainsSubstring("Linear") &&
                                          ContainsSubstring("'k'")));
    REQUIRE_FALSE(Linear<S>::check(k).ok());
    REQUIRE_FALSE(hosm::try_make<Linear<S>>(k).ok());
  }
  REQUIRE(Linear<S>::check(S(1)).ok());
  REQUIRE(hosm::try_make<Linear<S>>(S(1)).ok());
}

TEMPLATE_TEST_CASE("Linear: the channel kernel is channel i of the whole-signal law, bit for bit",
                   "[controllers][linear][channelwise]", float, double) {
  using V = Eigen::Matrix<TestType, 4, 1>;
  STATIC_REQUIRE(hosm::ChannelwiseLaw<Linear<V>>);
  STATIC_REQUIRE(hosm::ChannelwiseLaw<Linear<TestType>>);
  const Linear<V> law(TestType(10));
  hosm::test::require_law_kernels_match(law, law, [](const Linear<V>&) {
    return std::vector<V>{};
  });
}
