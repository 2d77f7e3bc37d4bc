#pragma once
/// @file
/// Sensor models between the plant's output and the controller of a `SampledDataLoop`: the
/// ideal sensor (the default, the paper's), quantization (encoder counts), bounded noise
/// (seeded, deterministic on every platform), a delay of D samples, and their composition.
/// Each is applied once per sample, at t_k, to y_k = plant.output(t_k, x(t_k)); none allocates
/// or throws in `measure`.
/// Equations: `docs/equations.md#sensor`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/signal.hpp"

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <utility>

namespace hosm {

/// A sensor for a measured output of type Y at times of type S: `s.measure(t_k, y_k)` returns
/// what the controller sees at sample k (and may update the sensor's own state: a noise
/// generator, a delay line); `s.reset()` returns it to its state before the first sample.
/// `measure` is called exactly once per sample, in sample order.
template <class Sn, class Y, class S>
concept Sensor = std::copyable<Sn> && requires(Sn& s, const Y& y, S t) {
  { s.measure(t, y) } -> std::convertible_to<Y>;
  s.reset();
};

/// The ideal sensor: the controller sees y_k exactly (bit for bit). Models Sensor for every
/// output type; the default of SampledDataLoop.
struct IdealSensor {
  /// y_k unchanged.
  template <class S, class Y>
  [[nodiscard]] constexpr Y measure(S, const Y& y) const noexcept {
    return y;
  }
  /// No state.
  constexpr void reset() const noexcept {}
};

/// How a Quantizer maps y/q to an integer count.
enum class QuantizerRounding {
  nearest,  ///< q·round(y/q): a mid-tread quantizer, error in [−q/2, q/2]
  floor     ///< q·floor(y/q): an incremental encoder's count, error in (−q, 0]
};

/// Quantization with step q on every channel: y_q = q·round(y/q) (or q·floor(y/q), the
/// count of an incremental encoder with q = 2π/counts per revolution). A non-finite channel
/// stays non-finite (the controller's fault policy sees it). Models Sensor on V.
template <Signal V>
class Quantizer {
 public:
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;

  /// Precondition: `check(step)` (else std::invalid_argument naming 'step').
  explicit Quantizer(scalar_type step, QuantizerRounding rounding = QuantizerRounding::nearest)
      : q_(step), rounding_(rounding) {
    enforce(check(step, rounding));
  }
  /// step finite and > 0.
  [[nodiscard]] static ConfigStatus check(scalar_type step,
                                          QuantizerRounding = QuantizerRounding::nearest) noexcept {
    return config::positive("Quantizer", "step", step);
  }

  /// q·round(y/q) (or q·floor(y/q)) channel by channel.
  template <class S>
  [[nodiscard]] V measure(S, const V& y) const noexcept {
    const scalar_type q = q_;
    if (rounding_ == QuantizerRounding::floor)
      return map_channels(y, [q](scalar_type v) noexcept { return q * std::floor(v / q); });
    return map_channels(y, [q](scalar_type v) noexcept { return q * std::round(v / q); });
  }
  /// No state.
  void reset() noexcept {}

  /// The step q.
  [[nodiscard]] scalar_type step() const noexcept { return q_; }
  /// The rounding rule.
  [[nodiscard]] QuantizerRounding rounding() const noexcept { return rounding_; }

 private:
  scalar_type q_;
  QuantizerRounding rounding_;
};

/// Additive bounded noise, uniform in [−a, a) on every channel, independent across channels
/// and samples: y + a·(2·r − 1) with r the next number of a splitmix64 generator (Steele, Lea
/// & Flood 2014) seeded with `seed`, so the sequence is the same on every platform and after
/// `reset()`. A drawn r uses the top 53 bits, r ∈ [0, 1). Models Sensor on V.
template <Signal V>
class BoundedNoise {
 public:
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;

  /// Precondition: `check(amplitude, seed)` (else std::invalid_argument naming 'amplitude').
  explicit BoundedNoise(scalar_type amplitude, std::uint64_t seed = 1)
      : a_(amplitude), seed_(seed), state_(seed) {
    enforce(check(amplitude, seed));
  }
  /// amplitude finite and ≥ 0 (0: no noise, y unchanged).
  [[nodiscard]] static ConfigStatus check(scalar_type amplitude, std::uint64_t = 1) noexcept {
    return config::non_negative("BoundedNoise", "amplitude", amplitude);
  }

  /// y + a·(2r − 1), one r per channel (channel 0 first).
  template <class S>
  [[nodiscard]] V measure(S, const V& y) noexcept {
    return map_channels(y, [this](scalar_type v) noexcept {
      const double r = static_cast<double>(next() >> 11) * 0x1p-53;
      return v + a_ * static_cast<scalar_type>(2.0 * r - 1.0);
    });
  }
  /// Back to the seed: the same sequence again.
  void reset() noexcept { state_ = seed_; }

  /// The amplitude a.
  [[nodiscard]] scalar_type amplitude() const noexcept { return a_; }
  /// The seed.
  [[nodiscard]] std::uint64_t seed() const noexcept { return seed_; }

 private:
  std::uint64_t next() noexcept {  // splitmix64
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

  scalar_type a_;
  std::uint64_t seed_;
  std::uint64_t state_;
};

/// A delay of D samples: at sample k the controller sees y_{k−D}; for k < D, when that sample
/// does not exist, it sees y_0 (the sensor holds its first reading). D = 0 is the ideal
/// sensor. The delay line is a fixed std::array of D values. Models Sensor on Y.
template <class Y, int D>
  requires(D >= 0 && D <= 100000)
class SampleDelay {
 public:
  /// The delay in samples.
  static constexpr int delay = D;

  /// y_{k−D} (y_0 for k < D), then y_k enters the line.
  template <class S>
  [[nodiscard]] Y measure(S, const Y& y) noexcept {
    if constexpr (D == 0) {
      return y;
    } else {
      if (!filled_) {
        line_.fill(y);
        filled_ = true;
      }
      Y out = line_[head_];
      line_[head_] = y;
      head_ = head_ + 1 == line_.size() ? 0 : head_ + 1;
      return out;
    }
  }
  /// Empties the line: the next reading is held again.
  void reset() noexcept {
    filled_ = false;
    head_ = 0;
  }

 private:
  std::array<Y, static_cast<std::size_t>(D)> line_{};
  std::size_t head_ = 0;
  bool filled_ = false;
};

/// Sensors applied in order, the first to y_k, each next one to the previous one's reading:
/// `sensor_chain(BoundedNoise<double>(1e-4, 7), Quantizer<double>(q), SampleDelay<double, 1>{})`
/// is a noisy position quantized by an encoder and read one sample late. Models Sensor when
/// every part does.
template <class... Sensors>
class SensorChain {
 public:
  /// The parts, first applied first.
  explicit SensorChain(Sensors... parts) : parts_(std::move(parts)...) {}

  /// The reading through every part in order.
  template <class S, class Y>
  [[nodiscard]] Y measure(S t, const Y& y) noexcept {
    return apply_from<0>(t, y);
  }
  /// Resets every part.
  void reset() noexcept {
    std::apply([](auto&... p) { (p.reset(), ...); }, parts_);
  }
  /// Part I.
  template <std::size_t I>
  [[nodiscard]] const auto& part() const noexcept {
    return std::get<I>(parts_);
  }

 private:
  template <std::size_t I, class S, class Y>
  Y apply_from(S t, const Y& y) noexcept {
    if constexpr (I == sizeof...(Sensors)) {
      return y;
    } else {
      return apply_from<I + 1>(t, static_cast<Y>(std::get<I>(parts_).measure(t, y)));
    }
  }

  std::tuple<Sensors...> parts_;
};

/// `sensor_chain(s1, s2, …)`: see SensorChain.
template <class... Sensors>
[[nodiscard]] SensorChain<Sensors...> sensor_chain(Sensors... parts) {
  return SensorChain<Sensors...>(std::move(parts)...);
}

}  // namespace hosm
