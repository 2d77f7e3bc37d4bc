// Tests for hosm/core/gain.hpp: per-channel gains (ChannelGains, Gain<V>, channel(g, i)), the
// config checks of a per-channel gain naming the bad channel, and ConfigStatus::message with
// and without a channel.

#include <hosm/core/config_error.hpp>
#include <hosm/core/gain.hpp>

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <Eigen/Core>

#include <concepts>
#include <limits>
#include <string>
#include <type_traits>

namespace {

using hosm::ChannelGains;
using hosm::ConfigStatus;
using hosm::Gain;

// A scalar law's gain is the plain scalar; a vector law's is one per channel.
static_assert(std::same_as<Gain<double>, double>);
static_assert(std::same_as<Gain<float>, float>);
static_assert(std::same_as<Gain<Eigen::Vector3d>, ChannelGains<Eigen::Vector3d>>);
static_assert(std::is_trivially_copyable_v<ChannelGains<Eigen::Vector3d>>);
static_assert(std::is_trivially_copyable_v<ChannelGains<Eigen::Vector4f>>);
static_assert(std::is_convertible_v<double, ChannelGains<Eigen::Vector3d>>);
static_assert(std::is_convertible_v<Eigen::Vector3d, ChannelGains<Eigen::Vector3d>>);
static_assert(hosm::GainType<float> && hosm::GainType<ChannelGains<Eigen::Vector3f>>);
static_assert(!hosm::GainType<Eigen::Vector3f>);

}  // namespace

TEMPLATE_TEST_CASE("ChannelGains: from one scalar every channel has it and from a vector each "
                   "channel has its own",
                   "[core][gain]", Eigen::Vector3f, Eigen::Vector3d) {
  using V = TestType;
  using S = hosm::scalar_of<V>;
  const ChannelGains<V> all = S(1.5);
  const ChannelGains<V> each = V(S(1), S(2), S(-3));
  for (int i = 0; i < 3; ++i) {
    CHECK(all[i] == S(1.5));
    CHECK(hosm::channel(all, i) == S(1.5));
  }
  CHECK(hosm::channel(each, 0) == S(1));
  CHECK(hosm::channel(each, 1) == S(2));
  CHECK(each[2] == S(-3));
  CHECK(each.values() == V(S(1), S(2), S(-3)));
  CHECK(hosm::gain_signal(each) == V(S(1), S(2), S(-3)));
  // From an Eigen expression.
  const ChannelGains<V> doubled = S(2) * V(S(1), S(2), S(3));
  CHECK(doubled[2] == S(6));
  // A default one is 0 everywhere (what value-initialization of a Gains aggregate gives).
  CHECK(ChannelGains<V>{}.values() == V::Zero());
  // A scalar Gain is the scalar, and channel() of it is the scalar on every channel.
  CHECK(hosm::channel(Gain<S>{S(4)}, 0) == S(4));
}

TEST_CASE("ChannelGains: == compares channel by channel", "[core][gain]") {
  using V = Eigen::Vector3d;
  const ChannelGains<V> a = V(1.0, 2.0, 3.0);
  CHECK(a == ChannelGains<V>(V(1.0, 2.0, 3.0)));
  CHECK_FALSE(a == ChannelGains<V>(V(1.0, 2.0, 3.5)));
  CHECK_FALSE(a == ChannelGains<V>(1.0));
  CHECK(ChannelGains<V>(2.0) == ChannelGains<V>(V(2.0, 2.0, 2.0)));
  const ChannelGains<V> nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(nan == nan);  // like the scalar gains: NaN equals nothing
}

TEST_CASE("config checks of a per-channel gain name the first bad channel",
          "[core][gain][config]") {
  using V = Eigen::Vector3d;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  using G = ChannelGains<V>;

  CHECK(hosm::config::positive("SmoothPI", "alpha1", G(V(1.0, 2.0, 3.0))).ok());
  CHECK(hosm::config::non_negative("PID", "ki", G(V(0.0, 2.0, 0.0))).ok());
  CHECK(hosm::config::finite("Law", "x", G(V(-1.0, 0.0, 1.0))).ok());

  const ConfigStatus ch0 = hosm::config::positive("SmoothPI", "alpha1", G(V(-1.0, 2.0, 0.0)));
  REQUIRE_FALSE(ch0.ok());
  CHECK(ch0.channel == 0);  // the first bad channel, not the last
  CHECK(ch0.value == -1.0);

  const ConfigStatus ch2 = hosm::config::positive("SmoothPI", "alpha1", G(V(1.0, 2.0, -1.0)));
  REQUIRE_FALSE(ch2.ok());
  CHECK(ch2.channel == 2);
  CHECK(std::string(ch2.parameter) == "alpha1");
  CHECK(ch2.message() ==
        "hosm::SmoothPI: parameter 'alpha1' (channel 2) must be finite and > 0, got -1");

  const ConfigStatus not_finite = hosm::config::non_negative("PID", "kd", G(V(0.0, nan, inf)));
  REQUIRE_FALSE(not_finite.ok());
  CHECK(not_finite.channel == 1);
  CHECK(not_finite.message().find("(channel 1) must be finite and >= 0, got nan") !=
        std::string::npos);

  const ConfigStatus infinite = hosm::config::finite("Law", "x", G(V(0.0, 1.0, -inf)));
  REQUIRE_FALSE(infinite.ok());
  CHECK(infinite.channel == 2);
  CHECK(infinite.message() == "hosm::Law: parameter 'x' (channel 2) must be finite, got -inf");

  // The same value given once for all channels: the first channel is named.
  const ConfigStatus all_bad = hosm::config::positive("Linear", "k", G(0.0));
  REQUIRE_FALSE(all_bad.ok());
  CHECK(all_bad.channel == 0);
}

TEST_CASE("config each_channel checks a relation channel by channel and names the channel",
          "[core][gain][config]") {
  using V = Eigen::Vector3d;
  const ChannelGains<V> r1 = V(3.0, 4.0, 1.0);
  const ChannelGains<V> r2 = V(1.0, 2.0, 2.0);
  const ConfigStatus status = hosm::config::each_channel<V>([&](int i) {
    return hosm::config::require(r1[i] > r2[i], "Twisting", "r1", r1[i], "> r2");
  });
  REQUIRE_FALSE(status.ok());
  CHECK(status.channel == 2);
  CHECK(status.message() == "hosm::Twisting: parameter 'r1' (channel 2) must be > r2, got 1");
  // On a scalar signal the status has no channel.
  const ConfigStatus scalar = hosm::config::each_channel<double>(
      [](int) { return hosm::config::require(false, "Twisting", "r1", 1.0, "> r2"); });
  CHECK(scalar.channel == -1);
}

TEST_CASE("ConfigStatus message with and without a channel", "[core][gain][config]") {
  ConfigStatus s{"SmoothPI", "alpha1", -1.0, "finite and > 0"};
  CHECK(s.channel == -1);
  CHECK(s.message() == "hosm::SmoothPI: parameter 'alpha1' must be finite and > 0, got -1");
  CHECK(hosm::config::positive("SmoothPI", "alpha1", -1.0).message() == s.message());
  s.channel = 2;
  CHECK(s.message() ==
        "hosm::SmoothPI: parameter 'alpha1' (channel 2) must be finite and > 0, got -1");
  CHECK(ConfigStatus{}.message() == "ok");
}
