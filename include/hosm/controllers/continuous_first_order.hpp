#pragma once
/// @file
/// The continuous first-order sliding-mode law of eq. (4): u = −ρ·sig(σ)^½.
/// Equations: `docs/equations.md#eq-4`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/no_state.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"

#include <concepts>

namespace hosm {

/// u = −ρ·|σ|^½·sign(σ) (eq. 4). With an unknown disturbance |f| ≤ L it only reaches a
/// boundary layer |σ| ≲ (L/ρ)², whatever T. Channel i with its own ρ_i (one per channel, or
/// one for all). Stateless. Precondition: ρ > 0. Models ControlLaw.
template <Signal V>
class ContinuousFirstOrder {
 public:
  /// The signal type: a scalar or a fixed-size Eigen vector, one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;

  /// The gain ρ of eq. (4), for `gains()` / `set_gains()`.
  struct Gains {
    /// ρ > 0: one per channel, or one for all.
    Gain<V> rho;
    /// ρ finite and > 0.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::positive("ContinuousFirstOrder", "rho", rho);
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// Stateless: the state is empty.
  using State = NoState;

  /// From the Gains aggregate; the same precondition.
  explicit ContinuousFirstOrder(const Gains& g) : ContinuousFirstOrder(g.rho) {}
  /// Precondition: ρ finite and > 0 (else std::invalid_argument).
  explicit ContinuousFirstOrder(Gain<V> rho) : rho_(rho) { enforce(check(rho)); }
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(Gain<V> rho) noexcept {
    return Gains{rho}.check();
  }

  /// u_k = −ρ·sig(σ_k)^½, channel by channel.
  [[nodiscard]] V output(const Sample<V>& s) const noexcept {
    if constexpr (std::floating_point<V>) {
      return V(-rho_ * sig_half(s.sigma));
    } else {
      const V& sigma = s.sigma;
      return generate_channels<V>(
          [this, &sigma](int i) noexcept { return -rho_[i] * sig_half(sigma[i]); });
    }
  }
  /// Stateless: nothing to advance.
  void advance(const Sample<V>&, const V&) noexcept {}
  /// Stateless: nothing to reset.
  void reset() noexcept {}

  /// ρ (one per channel for a vector law).
  [[nodiscard]] Gain<V> rho() const noexcept { return rho_; }

  /// The gain now.
  [[nodiscard]] Gains gains() const noexcept { return {rho_}; }
  /// Replaces ρ when `g.check()` passes and returns its status; otherwise changes nothing.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) rho_ = g.rho;
    return status;
  }
  /// Stateless: the snapshot is empty.
  [[nodiscard]] State state() const noexcept { return {}; }
  /// Stateless: nothing to put back.
  void set_state(const State&) noexcept {}

 private:
  Gain<V> rho_;
};

/// Deduces the scalar type from the gain.
template <std::floating_point S>
ContinuousFirstOrder(S) -> ContinuousFirstOrder<S>;

}  // namespace hosm
