#pragma once
/// @file
/// Per-channel gains: a gain of a component on a vector signal is one value per channel, or
/// one value for all of them (issue 12: "every gain accepts a scalar or one gain per channel").
/// A scalar component's gain stays the plain scalar it is (`Gain<double>` is `double`), so the
/// scalar laws' code, and their numbers, are unchanged.
/// Equations: `docs/equations.md#per-channel-gains` (each channel of eq. 1 with its own gains).

#include "hosm/core/config_error.hpp"
#include "hosm/core/signal.hpp"

#include <Eigen/Core>

#include <array>
#include <concepts>
#include <cstddef>
#include <type_traits>

namespace hosm {

/// One gain per channel of the vector signal V (a fixed-size Eigen column vector): channel i
/// of the component uses `(*this)[i]`. Built implicitly from one scalar (every channel that
/// value: `Gains{.k = 1.5}` and `Linear<Eigen::Vector3d>{10.0}` keep meaning "the same on
/// every channel") or from a V (one value per channel). Trivially copyable (the gains are held
/// as a plain array: an Eigen vector is not trivially copyable), allocates nothing.
template <Signal V>
class ChannelGains {
 public:
  /// The signal whose channels the gains are for.
  using signal_type = V;
  /// The scalar type of one gain.
  using scalar_type = scalar_of<V>;

  /// Every channel 0 (an invalid gain for most components; for aggregates' value-initialization).
  constexpr ChannelGains() noexcept = default;
  /// Every channel the same gain.
  constexpr ChannelGains(scalar_type all) noexcept {  // NOLINT(google-explicit-constructor)
    for (auto& g : values_) g = all;
  }
  /// One gain per channel: channel i gets per_channel[i].
  ChannelGains(const V& per_channel) noexcept {  // NOLINT(google-explicit-constructor)
    for (int i = 0; i < channels; ++i) values_[index(i)] = per_channel[i];
  }
  /// One gain per channel from an Eigen expression of V's size (e.g. `2.0 * v`).
  template <class Derived>
    requires(!std::same_as<Derived, V>)
  ChannelGains(const Eigen::MatrixBase<Derived>& per_channel) noexcept  // NOLINT(google-explicit-constructor)
      : ChannelGains(V(per_channel)) {}

  /// The gain of channel i (0 ≤ i < channels_of<V>).
  [[nodiscard]] constexpr scalar_type operator[](int i) const noexcept { return values_[index(i)]; }
  /// All the gains as a V, channel i in row i (a copy).
  [[nodiscard]] V values() const noexcept {
    V v;
    for (int i = 0; i < channels; ++i) v[i] = values_[index(i)];
    return v;
  }

  /// Channel by channel equality.
  friend constexpr bool operator==(const ChannelGains& a, const ChannelGains& b) noexcept {
    for (int i = 0; i < channels; ++i)
      if (!(a[i] == b[i])) return false;
    return true;
  }

 private:
  static constexpr int channels = channels_of<V>;
  [[nodiscard]] static constexpr std::size_t index(int i) noexcept {
    return static_cast<std::size_t>(i);
  }
  std::array<scalar_type, static_cast<std::size_t>(channels)> values_{};
};

namespace detail {
template <class W>
inline constexpr bool is_channel_gains = false;
template <class V>
inline constexpr bool is_channel_gains<ChannelGains<V>> = true;
}  // namespace detail

/// A gain type: a floating-point scalar or per-channel gains (`ChannelGains<V>`).
template <class W>
concept GainType = std::floating_point<W> || detail::is_channel_gains<W>;

/// The type of one gain of a component on signal V: V itself for a scalar signal, one gain
/// per channel (`ChannelGains<V>`, built from a scalar or a V) for a vector signal.
template <Signal V>
using Gain = std::conditional_t<std::floating_point<V>, V, ChannelGains<V>>;

/// The gain of channel i, next to signal.hpp's `channel(v, i)`: a channel kernel writes
/// `channel(g.k, i)` for a scalar law (where it is g.k) and a vector law alike.
template <Signal V>
[[nodiscard]] inline scalar_of<V> channel(const ChannelGains<V>& g, int i) noexcept {
  return g[i];
}

/// The gains as a signal (channel i = the gain of channel i), for whole-vector expressions:
/// the scalar itself for a scalar signal.
template <Signal V>
  requires std::floating_point<V>
[[nodiscard]] constexpr V gain_signal(V g) noexcept {
  return g;
}
/// The same for per-channel gains: their values().
template <Signal V>
[[nodiscard]] inline V gain_signal(const ChannelGains<V>& g) noexcept {
  return g.values();
}

namespace config {

/// Runs `check_channel(i)` (a ConfigStatus) for every channel i of V and returns the first
/// failure, with its channel index for a vector V (−1 for a scalar, whose message is then the
/// one without a channel). How relations between gains (e.g. "r1 > r2") are checked channel
/// by channel.
template <Signal V, class F>
[[nodiscard]] inline ConfigStatus each_channel(F&& check_channel) noexcept {
  for (int i = 0; i < channels_of<V>; ++i) {
    ConfigStatus status = check_channel(i);
    if (!status.ok()) {
      if constexpr (!std::floating_point<V>) status.channel = i;
      return status;
    }
  }
  return ok;
}

/// Fails unless every channel is finite and > 0; names the first bad channel.
template <Signal V>
[[nodiscard]] inline ConfigStatus positive(const char* component, const char* parameter,
                                              const ChannelGains<V>& value) noexcept {
  return each_channel<V>([&](int i) { return positive(component, parameter, value[i]); });
}

/// Fails unless every channel is finite and >= 0; names the first bad channel.
template <Signal V>
[[nodiscard]] inline ConfigStatus non_negative(const char* component, const char* parameter,
                                                  const ChannelGains<V>& value) noexcept {
  return each_channel<V>([&](int i) { return non_negative(component, parameter, value[i]); });
}

/// Fails unless every channel is finite; names the first bad channel.
template <Signal V>
[[nodiscard]] inline ConfigStatus finite(const char* component, const char* parameter,
                                            const ChannelGains<V>& value) noexcept {
  return each_channel<V>([&](int i) { return finite(component, parameter, value[i]); });
}

}  // namespace config

}  // namespace hosm
