#pragma once
/// @file
/// The ideal finite-time law of eq. (3), for a known disturbance: u = −f(σ, t) − ρ·sig(σ)^½.
/// Equations: `docs/equations.md#eq-3`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/no_state.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"

#include <concepts>
#include <utility>

namespace hosm {

/// u = −f(σ_k, t_k) − ρ·|σ_k|^½·sign(σ_k) (eq. 3): cancels a disturbance that is known
/// exactly and leaves dσ/dt = −ρ·sig(σ)^½, which reaches σ = 0 in time 2·√|σ(0)|/ρ.
/// `KnownDisturbance` is a callable `f(const V& sigma, S t) -> V`. Precondition: ρ > 0.
/// Models ControlLaw.
template <Signal V, class KnownDisturbance>
class IdealFiniteTime {
 public:
  /// The signal type: a scalar or a fixed-size Eigen vector, one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;

  /// The gain ρ of eq. (3), for `gains()` / `set_gains()` (the known f is not a gain).
  struct Gains {
    /// ρ > 0: one per channel, or one for all.
    Gain<V> rho;
    /// ρ finite and > 0.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::positive("IdealFiniteTime", "rho", rho);
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// Stateless: the state is empty.
  using State = NoState;

  /// From the Gains aggregate and f; the same preconditions.
  IdealFiniteTime(const Gains& g, KnownDisturbance f)
      : IdealFiniteTime(g.rho, std::move(f)) {}
  /// Precondition: ρ finite and > 0 (else std::invalid_argument); `f` the known disturbance.
  IdealFiniteTime(Gain<V> rho, KnownDisturbance f) : rho_(rho), f_(std::move(f)) {
    enforce(check(rho, f_));
  }
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(Gain<V> rho, const KnownDisturbance&) noexcept {
    return Gains{rho}.check();
  }

  /// u_k = −f(σ_k, t_k) − ρ·sig(σ_k)^½.
  [[nodiscard]] V output(const Sample<V>& s) const noexcept {
    const V f = V(f_(s.sigma, s.time));
    const V& sigma = s.sigma;
    return generate_channels<V>([this, &f, &sigma](int i) noexcept {
      return -channel(f, i) - channel(rho_, i) * sig_half(channel(sigma, i));
    });
  }
  /// Stateless: nothing to advance.
  void advance(const Sample<V>&, const V&) noexcept {}
  /// Stateless: nothing to reset.
  void reset() noexcept {}

  /// ρ.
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
  KnownDisturbance f_;
};

/// Deduces the scalar type and the disturbance callable.
template <std::floating_point S, class F>
IdealFiniteTime(S, F) -> IdealFiniteTime<S, F>;

}  // namespace hosm
