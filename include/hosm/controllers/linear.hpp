#pragma once
/// @file
/// The linear term −k·σ of eqs. (14), (18), (19), "to compensate mostly for the initial
/// condition" (paper, Section VII).
/// Equations: `docs/equations.md#linear-term`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/no_state.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"

#include <concepts>

namespace hosm {

/// u = −k·σ, channel i with its own k_i (one per channel, or one for all). Stateless.
/// Precondition: k finite and > 0 (on every channel). Models ControlLaw.
template <Signal V>
class Linear {
 public:
  /// The signal type: a scalar or a fixed-size Eigen vector, one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;

  /// The gain k, for `gains()` / `set_gains()`.
  struct Gains {
    /// k > 0: one per channel, or one for all.
    Gain<V> k;
    /// k finite and > 0.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::positive("Linear", "k", k);
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// Stateless: the state is empty.
  using State = NoState;

  /// From the Gains aggregate; the same precondition.
  explicit Linear(const Gains& g) : Linear(g.k) {}
  /// Precondition: k finite and > 0 (else std::invalid_argument); one per channel, or one for
  /// all (`Linear<Eigen::Vector3d>{10.0}`).
  explicit Linear(Gain<V> k) : k_(k) { enforce(check(k)); }
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(Gain<V> k) noexcept {
    return Gains{k}.check();
  }

  /// u_k = −k·σ_k.
  [[nodiscard]] V output(const Sample<V>& s) const noexcept {
    return output_by_channel(*this, s);
  }
  /// Stateless: nothing to advance.
  void advance(const Sample<V>&, const V&) noexcept {}

  /// Channel i of `output` (ChannelwiseLaw).
  [[nodiscard]] scalar_type output_channel(const Sample<scalar_type>& s, int i) const noexcept {
    return -channel(k_, i) * s.sigma;
  }
  /// Stateless: nothing to advance.
  void advance_channel(const Sample<scalar_type>&, scalar_type, int) noexcept {}
  /// Stateless: nothing to reset.
  void reset() noexcept {}

  /// k (one per channel for a vector law).
  [[nodiscard]] Gain<V> gain() const noexcept { return k_; }

  /// The gain now.
  [[nodiscard]] Gains gains() const noexcept { return {k_}; }
  /// Replaces k when `g.check()` passes and returns its status; otherwise changes nothing.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) k_ = g.k;
    return status;
  }
  /// Stateless: the snapshot is empty.
  [[nodiscard]] State state() const noexcept { return {}; }
  /// Stateless: nothing to put back.
  void set_state(const State&) noexcept {}

 private:
  Gain<V> k_;
};

/// Deduces the scalar type from the gain.
template <std::floating_point S>
Linear(S) -> Linear<S>;

}  // namespace hosm
