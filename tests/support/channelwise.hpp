#pragma once
// Checks shared by the tests of the channel kernels (hosm::ChannelwiseLaw,
// ChannelwiseObserver, ChannelwiseFilter): a component stepped through its whole-signal
// `output`/`advance` and a copy stepped through its per-channel kernels must agree bit for
// bit, output by output and state by state, over a σ sequence that crosses zero, has a
// zero channel, a tiny one and a large one.

#include <hosm/core/sample.hpp>
#include <hosm/core/signal.hpp>

#include <catch2/catch_test_macros.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

namespace hosm::test {

/// A law that hides its channel kernels: a LawSum of these, or a SampledController of
/// one, takes the whole-signal path (one pass over the channels per term), which is the
/// reference for the fused channel-by-channel path.
template <class Law>
struct WholeSignalOnly {
  using signal_type = typename Law::signal_type;
  Law law;
  signal_type output(const Sample<signal_type>& s) { return law.output(s); }
  void advance(const Sample<signal_type>& s, const signal_type& u) { law.advance(s, u); }
  void reset() { law.reset(); }
};

/// A 4-channel σ sequence of n samples: channel 0 decays through zero with a wobble,
/// channel 1 is exactly 0, channel 2 is tiny and alternates in sign, channel 3 is large.
template <class S>
std::vector<Eigen::Matrix<S, 4, 1>> kernel_sigmas(int n = 400) {
  using V = Eigen::Matrix<S, 4, 1>;
  std::vector<V> out;
  out.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double t = 1e-3 * k;
    V v;
    v << static_cast<S>(std::exp(-3.0 * t) * std::cos(40.0 * t)), S(0),
        static_cast<S>((k % 2 == 0 ? 1.0 : -1.0) * 1e-7 * (1.0 + 0.1 * k)),
        static_cast<S>(50.0 + 10.0 * std::sin(7.0 * t));
    out.push_back(v);
  }
  return out;
}

// HOSM_TEST_CHANNELWISE_MAX_ULPS: 0 (the default) compares bit for bit. A build with FMA
// contraction (-ffp-contract=fast, test_fp_contract_deadband in the cross-aarch64 preset)
// sets the number of ulps by which it lets the two paths differ (tests/CMakeLists.txt).
#ifndef HOSM_TEST_CHANNELWISE_MAX_ULPS
#define HOSM_TEST_CHANNELWISE_MAX_ULPS 0
#endif

/// The distance of a and b in units in the last place (0 for equal values, +0 and -0 too).
template <class S>
std::uint64_t ulp_distance(S a, S b) {
  if (a == b) return 0;
  using Bits = std::conditional_t<sizeof(S) == 4, std::uint32_t, std::uint64_t>;
  constexpr Bits sign = Bits{1} << (8 * sizeof(S) - 1);
  const auto ordered = [](S x) {  // sign-magnitude to one increasing unsigned line
    Bits bits;
    std::memcpy(&bits, &x, sizeof bits);
    return (bits & sign) != 0 ? static_cast<Bits>(~bits) : static_cast<Bits>(bits | sign);
  };
  const Bits ka = ordered(a);
  const Bits kb = ordered(b);
  return ka > kb ? ka - kb : kb - ka;
}

/// Bitwise equality of two signals (NaN never occurs in these sequences); within
/// HOSM_TEST_CHANNELWISE_MAX_ULPS ulps when that is set.
template <class V>
bool same_bits(const V& a, const V& b) {
  if constexpr (HOSM_TEST_CHANNELWISE_MAX_ULPS > 0) {
    for (int i = 0; i < channels_of<V>; ++i) {
      if (ulp_distance(channel(a, i), channel(b, i)) > HOSM_TEST_CHANNELWISE_MAX_ULPS) return false;
    }
    return true;
  }
  for (int i = 0; i < channels_of<V>; ++i) {
    if (!(channel(a, i) == channel(b, i)) ||
        std::signbit(channel(a, i)) != std::signbit(channel(b, i))) {
      return false;
    }
  }
  return true;
}

/// Runs `whole` through output/advance and `by_channel` (a copy of the same law) through
/// output_channel/advance_channel on every sample; `states(law)` returns the states to
/// compare (a std::vector of signals). The applied control is the law's own output
/// scaled by 0.9, so that an observer sees a u different from its own share.
template <class Law, class States>
void require_law_kernels_match(Law whole, Law by_channel, States states, double T = 1e-3) {
  using V = typename Law::signal_type;
  using S = scalar_of<V>;
  const auto sigmas = kernel_sigmas<S>();
  for (std::size_t k = 0; k < sigmas.size(); ++k) {
    const Sample<V> s{static_cast<std::int64_t>(k), static_cast<S>(T * static_cast<double>(k)),
                      sigmas[k], static_cast<S>(T)};
    const V u_whole = whole.output(s);
    V u_channels;
    for (int i = 0; i < channels_of<V>; ++i) {
      u_channels[i] = by_channel.output_channel(channel_sample(s, i), i);
    }
    CAPTURE(k);
    REQUIRE(same_bits(u_whole, u_channels));
    const V applied = V(S(0.9) * u_whole);
    whole.advance(s, applied);
    for (int i = 0; i < channels_of<V>; ++i) {
      by_channel.advance_channel(channel_sample(s, i), applied[i], i);
    }
    const auto a = states(whole);
    const auto b = states(by_channel);
    REQUIRE(a.size() == b.size());
    for (std::size_t j = 0; j < a.size(); ++j) {
      CAPTURE(j);
      REQUIRE(same_bits(a[j], b[j]));
    }
  }
}

/// The same for a filter: `advance(x)` against `advance_channel(x_i)`, input x = σ.
template <class F, class States>
void require_filter_kernels_match(F whole, F by_channel, States states, double T = 1e-3) {
  using V = typename F::signal_type;
  using S = scalar_of<V>;
  const auto xs = kernel_sigmas<S>();
  for (std::size_t k = 0; k < xs.size(); ++k) {
    CAPTURE(k);
    V y_channels;
    for (int i = 0; i < channels_of<V>; ++i) y_channels[i] = by_channel.output_channel(i);
    REQUIRE(same_bits(V(whole.output()), y_channels));
    whole.advance(xs[k], static_cast<S>(T));
    for (int i = 0; i < channels_of<V>; ++i) {
      by_channel.advance_channel(xs[k][i], static_cast<S>(T), i);
    }
    const auto a = states(whole);
    const auto b = states(by_channel);
    for (std::size_t j = 0; j < a.size(); ++j) {
      CAPTURE(j);
      REQUIRE(same_bits(a[j], b[j]));
    }
  }
}

/// The same for a disturbance observer: `estimate(σ)`/`advance(σ, u)` against the channel
/// kernels, with u = −σ (a stabilising control, so σ̂ and f̂ stay bounded).
template <class O, class States>
void require_observer_kernels_match(O whole, O by_channel, States states, double T = 1e-3) {
  using V = typename O::signal_type;
  using S = scalar_of<V>;
  const auto sigmas = kernel_sigmas<S>();
  for (std::size_t k = 0; k < sigmas.size(); ++k) {
    CAPTURE(k);
    const V& sigma = sigmas[k];
    const V f_whole = whole.estimate(sigma);
    V f_channels;
    for (int i = 0; i < channels_of<V>; ++i) {
      f_channels[i] = by_channel.estimate_channel(sigma[i], i);
    }
    REQUIRE(same_bits(f_whole, f_channels));
    const V u = V(-sigma);
    whole.advance(sigma, u, static_cast<S>(T));
    for (int i = 0; i < channels_of<V>; ++i) {
      by_channel.advance_channel(sigma[i], u[i], static_cast<S>(T), i);
    }
    const auto a = states(whole);
    const auto b = states(by_channel);
    for (std::size_t j = 0; j < a.size(); ++j) {
      CAPTURE(j);
      REQUIRE(same_bits(a[j], b[j]));
    }
  }
}

}  // namespace hosm::test
