// Tests of include/hosm/core/sample.hpp: what a control law sees at one sample instant, and
// channel i of it.

#include <hosm/core/sample.hpp>

#include <catch2/catch_test_macros.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <type_traits>

TEST_CASE("Sample: zero-initialised by default", "[core][sample]") {
  const hosm::Sample<Eigen::Vector3d> s;
  CHECK(s.index == 0);
  CHECK(s.time == 0.0);
  CHECK(s.sigma == Eigen::Vector3d::Zero());
  CHECK(s.period == 0.0);
}

TEST_CASE("channel_sample: the same k, t_k and T with channel i of sigma", "[core][sample]") {
  const hosm::Sample<Eigen::Vector3f> s{42, 0.042F, Eigen::Vector3f(1.5F, -2.5F, 0.0F), 1e-3F};
  for (int i = 0; i < 3; ++i) {
    CAPTURE(i);
    const auto c = hosm::channel_sample(s, i);
    STATIC_REQUIRE(std::is_same_v<decltype(c), const hosm::Sample<float>>);
    CHECK(c.index == 42);
    CHECK(c.time == 0.042F);
    CHECK(c.sigma == s.sigma[i]);
    CHECK(c.period == 1e-3F);
  }
  // A scalar sample is its own channel 0.
  const hosm::Sample<double> d{std::int64_t{7}, 0.7, -0.25, 0.1};
  const auto c = hosm::channel_sample(d, 0);
  CHECK(c.index == 7);
  CHECK(c.time == 0.7);
  CHECK(c.sigma == -0.25);
  CHECK(c.period == 0.1);
}
