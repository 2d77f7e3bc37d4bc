// Tests of include/hosm/sim/loop_settings.hpp (issue 13): loop settings that the plain
// range checks accepted but that cannot work are rejected with a message saying why, by the
// SampledDataLoop constructor, try_make and check_horizon; and of
// include/hosm/controllers/stability.hpp: gains that make the sampled loop unstable are
// reported (not rejected).

#include <hosm/controllers/linear.hpp>
#include <hosm/controllers/sampled_controller.hpp>
#include <hosm/controllers/stability.hpp>
#include <hosm/core/config_error.hpp>
#include <hosm/paper/laws.hpp>
#include <hosm/plants/sliding_variable_plant.hpp>
#include <hosm/sim/loop_settings.hpp>
#include <hosm/sim/sampled_data_loop.hpp>

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_exception.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <climits>
#include <cmath>
#include <stdexcept>
#include <string>

using Catch::Matchers::ContainsSubstring;

namespace {

template <class S>
auto make_loop(S T, int substeps) {
  return hosm::SampledDataLoop(hosm::SlidingVariablePlant<S>(S(1)), hosm::paper::eq19<S>(T),
                               substeps);
}

template <class S>
std::string timing_message(S T, int substeps) {
  return hosm::check_loop_timing(T, substeps).message();
}

}  // namespace

TEMPLATE_TEST_CASE("substeps: a documented ceiling of 1e6 per sample", "[sim][loop_settings]",
                   float, double) {
  using S = TestType;
  CHECK(hosm::check_loop_timing(S(1e-3), 100).ok());
  CHECK_FALSE(hosm::check_loop_timing(S(1e-3), 0).ok());
  CHECK_FALSE(hosm::check_loop_timing(S(1e-3), INT_MAX).ok());
  CHECK_THAT(timing_message(S(1e-3), INT_MAX), ContainsSubstring("'substeps'") &&
                                                   ContainsSubstring("at most 1e6"));
  CHECK_THROWS_WITH(make_loop(S(1e-3), INT_MAX), ContainsSubstring("substeps"));
  using Loop = decltype(make_loop(S(1e-3), 1));
  const auto r = hosm::try_make<Loop>(hosm::SlidingVariablePlant<S>(S(1)),
                                      hosm::paper::eq19<S>(S(1e-3)), INT_MAX);
  CHECK_FALSE(r.ok());
  CHECK_FALSE(Loop::check(INT_MAX).ok());
  CHECK(Loop::check(1'000'000).ok());
}

TEST_CASE("T: a period the double states cannot resolve is rejected", "[sim][loop_settings]") {
  // T = 1e300 overflowed the states; T = 1e-300 left the plant still (x + tau*f == x).
  CHECK_FALSE(hosm::check_loop_timing(1e300, 100).ok());
  CHECK_THAT(timing_message(1e300, 100), ContainsSubstring("'sample_period'") &&
                                             ContainsSubstring("5.6e14 s in double"));
  CHECK_FALSE(hosm::check_loop_timing(1e-300, 100).ok());
  CHECK_THAT(timing_message(1e-300, 100),
             ContainsSubstring("'sample_period / substeps'") && ContainsSubstring("rounding"));
  CHECK_THROWS_AS(make_loop(1e300, 100), std::invalid_argument);
  CHECK_THROWS_AS(make_loop(1e-300, 1), std::invalid_argument);
  CHECK(hosm::check_loop_timing(1e-3, 1'000'000).ok());  // tau = 1e-9 s is fine in double
  CHECK(hosm::check_loop_timing(10.0, 1).ok());
}

TEST_CASE("T: a float loop with a sub-step lost in float rounding is rejected",
          "[sim][loop_settings]") {
  // 1e6 sub-steps of T = 1 ms: tau = 1e-9 s, and x + tau*f == x for |x| ~ 1 in float
  // (sigma(0.2 s) stayed at 1 where double gives 0.106).
  CHECK_FALSE(hosm::check_loop_timing(1e-3f, 1'000'000).ok());
  CHECK_THAT(timing_message(1e-3f, 1'000'000), ContainsSubstring("in float"));
  CHECK_THROWS_AS(make_loop(1e-3f, 1'000'000), std::invalid_argument);
  CHECK(hosm::check_loop_timing(1e-3f, 100).ok());  // the paper's settings in float
  CHECK_FALSE(hosm::check_loop_timing(1e7f, 1).ok());
}

TEMPLATE_TEST_CASE("horizon: 2^62 periods, t_k precision and a run-length ceiling",
                   "[sim][loop_settings]", float, double) {
  using S = TestType;
  auto loop = make_loop(S(1e-3), 100);
  // tf = 2^62 T was accepted and `run` never returned.
  const S huge = std::ldexp(S(1e-3), 62);
  CHECK_FALSE(loop.check_horizon(huge).ok());
  CHECK_THROWS_AS(loop.samples_until(huge), std::invalid_argument);
  CHECK_THROWS_AS(loop.run(huge), std::invalid_argument);
  CHECK(loop.check_horizon(S(3600)).ok());  // the hour-long run, float included
  if constexpr (sizeof(S) == sizeof(float)) {
    // 1e4 s at T = 1 ms is 1e7 samples: t_k = k*T in float rounds by more than T.
    CHECK_FALSE(loop.check_horizon(S(1e4)).ok());
    CHECK_THAT(loop.check_horizon(S(1e4)).message(), ContainsSubstring("8.4e6"));
  } else {
    CHECK(loop.check_horizon(S(1e4)).ok());
    // 1e6 s at T = 1 ms, 100 sub-steps: 1e11 sub-steps is the ceiling, 1e11 + is not.
    CHECK(loop.check_horizon(S(1e6)).ok());
    CHECK_FALSE(loop.check_horizon(S(1.001e6)).ok());
    CHECK_THAT(loop.check_horizon(S(1.001e6)).message(), ContainsSubstring("1e11"));
  }
}

TEST_CASE("check_stability reports a linear gain with k*T >= 2, and accepts the paper's",
          "[sim][loop_settings][stability]") {
  // Linear{1e6} at T = 1 ms (k*T = 1000) and the paper's -10 sigma at T = 10 s were accepted
  // silently; they still are (a user may want them), but they are reported.
  const hosm::StabilityReport fast = hosm::check_stability(hosm::Linear<double>(1e6), 1e-3);
  REQUIRE_FALSE(fast.stable());
  CHECK_THAT(fast.warnings.front(), ContainsSubstring("k*T = 1000") &&
                                        ContainsSubstring("unstable"));
  CHECK_FALSE(hosm::check_stability(hosm::paper::eq14_law<double>(), 10.0).stable());
  CHECK_FALSE(hosm::check_stability(hosm::paper::eq18_law<double>(), 0.25).stable());
  CHECK(hosm::check_stability(hosm::paper::eq14_law<double>(), 1e-3).stable());
  CHECK(hosm::check_stability(hosm::paper::eq19_law<float>(), 1e-3).stable());
  // 1 <= k*T < 2: stable but overshooting, also reported.
  const auto overshoot = hosm::check_stability(hosm::Linear<double>(10.0), 0.15);
  REQUIRE(overshoot.warnings.size() == 1);
  CHECK_THAT(overshoot.warnings.front(), ContainsSubstring("overshoots"));
  // The edges, with k*T exact in binary: k*T = 2 is unstable (|1 - k*T| = 1 never decays),
  // k*T = 1 overshoots, just below 1 is silent.
  const auto at_two = hosm::check_stability(hosm::Linear<double>(4.0), 0.5);
  REQUIRE(at_two.warnings.size() == 1);
  CHECK_THAT(at_two.warnings.front(), ContainsSubstring("unstable"));
  const auto at_one = hosm::check_stability(hosm::Linear<double>(2.0), 0.5);
  REQUIRE(at_one.warnings.size() == 1);
  CHECK_THAT(at_one.warnings.front(), ContainsSubstring("overshoots"));
  CHECK(hosm::check_stability(hosm::Linear<double>(1.75), 0.5).stable());
  // The controller overload uses the controller's own period; and nothing is rejected.
  const auto c = hosm::sampled(hosm::Linear<double>(1e6), 1e-3);
  CHECK_FALSE(hosm::check_stability(c).stable());
  CHECK(hosm::check_stability(hosm::sampled(hosm::Linear<double>(10.0), 1e-3)).stable());
}
