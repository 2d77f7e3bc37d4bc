#pragma once
/// @file
/// The super-twisting disturbance observer of eqs. (12) and (15).
/// Equations: `docs/equations.md#eq-12`, `docs/equations.md#eq-15`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/convergence.hpp"
#include "hosm/core/integral_clamp.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/signal.hpp"

#include <concepts>

namespace hosm {

/// Estimates f in dσ/dt = f + u from σ and the applied u (eq. 12; eq. 15 with ρ1 = 3, ρ0 = 4):
///   e = σ − σ̂,   f̂ = ρ1·|e|^½·sign(e) + ρ0·∫sign(e)dτ,   dσ̂/dt = f̂ + u.
/// Discrete form, forward Euler at T: f̂_k = ρ1·sig(e_k)^½ + ρ0·w_k, then
/// σ̂_{k+1} = σ̂_k + T·(f̂_k + u_k), w_{k+1} = w_k + T·sign(e_k).
/// f̂ reaches f in finite time when |df/dt| < ρ0 (up to O(T) under sampling); f̂ is
/// continuous but not smooth, hence the filter of eq. (16).
/// Channel i with its own ρ1, ρ0 (each one per channel, or one for all).
/// Preconditions: ρ1, ρ0 > 0. `Clamp` limits w (anti-windup).
///
/// Observer protocol (used by DisturbanceCompensation): `estimate(σ_k)` computes and caches
/// f̂_k from the prior state; `advance(σ_k, u_applied, T)` moves to sample k+1.
template <Signal V, class Clamp = NoIntegralClamp>
class SuperTwistingObserver {
 public:
  /// The signal type: a scalar or a fixed-size Eigen vector, one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;

  /// The gains (ρ1, ρ0) of eq. (12), for `gains()` / `set_gains()`.
  struct Gains {
    /// ρ1 > 0, the gain on sig(e)^½: one per channel, or one for all.
    Gain<V> rho1;
    /// ρ0 > 0, the gain on ∫sign(e)dτ; must exceed sup|df/dt|: one per channel, or one for all.
    Gain<V> rho0;
    /// ρ1, ρ0 finite and > 0; the error names the first that is not.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::first_error(config::positive("SuperTwistingObserver", "rho1", rho1),
                                 config::positive("SuperTwistingObserver", "rho0", rho0));
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The state: σ̂, w and the monitor's counters. (The e and f̂ that `estimate` caches for
  /// `advance` and for telemetry are recomputed at every estimate: not state.)
  struct State {
    /// σ̂, the observer's copy of σ.
    V sigma_hat;
    /// w = ∫sign(e)dτ.
    V integral;
    /// The convergence monitor's measure and counts.
    typename ConvergenceMonitor<V>::State monitor;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// From the Gains aggregate; the same preconditions.
  explicit SuperTwistingObserver(const Gains& g, Clamp clamp = Clamp{})
      : SuperTwistingObserver(g.rho1, g.rho0, clamp) {}
  /// Gains ρ1, ρ0 > 0 (else std::invalid_argument), required: they depend on the plant (ρ0 above
  /// sup|df/dt|, design::observer); eq. 15's 3 and 4 are paper::paper_observer. `clamp` limits w.
  SuperTwistingObserver(Gain<V> rho1, Gain<V> rho0, Clamp clamp = Clamp{})
      : rho1_(rho1), rho0_(rho0), clamp_(clamp) {
    enforce(check(rho1, rho0, clamp));
  }
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(Gain<V> rho1, Gain<V> rho0,
                                          const Clamp& clamp = Clamp{}) noexcept {
    return config::first_error(Gains{rho1, rho0}.check(), clamp.check());
  }

  /// f̂_k from the prior state and σ_k; cached for `advance` and for `estimate()`.
  [[nodiscard]] const V& estimate(const V& sigma) noexcept {
    for_each_channel<V>([&](int i) { (void)estimate_channel(channel(sigma, i), i); });
    return f_hat_;
  }

  /// Advance with σ_k and the control applied at sample k, after `estimate(σ_k)`.
  void advance(const V& sigma, const V& u_applied, scalar_type T) noexcept {
    for_each_channel<V>([&](int i) {
      advance_channel(channel(sigma, i), channel(u_applied, i), T, i);
    });
  }

  /// Channel i of `estimate` (ChannelwiseObserver): e_i = σ_i − σ̂_i,
  /// f̂_i = ρ1·sig(e_i)^½ + ρ0·w_i, both cached.
  scalar_type estimate_channel(scalar_type sigma, int i) noexcept {
    const scalar_type e = flush_subnormal(scalar_type(sigma - channel(sigma_hat_, i)));
    const scalar_type f_hat = channel(rho1_, i) * sig_half(e) + channel(rho0_, i) * channel(w_, i);
    channel(error_, i) = e;
    channel(f_hat_, i) = f_hat;
    return f_hat;
  }
  /// Channel i of `advance`: σ̂_i += T·(f̂_i + u_i), w_i += T·sign(e_i), then the clamp.
  void advance_channel(scalar_type, scalar_type u_applied, scalar_type T, int i) noexcept {
    channel(sigma_hat_, i) =
        flush_subnormal(scalar_type(channel(sigma_hat_, i) + T * (channel(f_hat_, i) + u_applied)));
    scalar_type w = channel(w_, i) + T * sign(channel(error_, i));
    apply_clamp(clamp_, w);
    channel(w_, i) = w;
    monitor_.record(std::fabs(channel(error_, i)), i);
  }

  /// σ̂ = w = 0, and the cached e and f̂ = 0.
  void reset() noexcept {
    monitor_.reset();
    sigma_hat_ = zero_signal<V>();
    w_ = zero_signal<V>();
    error_ = zero_signal<V>();
    f_hat_ = zero_signal<V>();
  }

  /// f̂ of the last `estimate`.
  [[nodiscard]] const V& estimate() const noexcept { return f_hat_; }
  /// σ̂, the observer's copy of σ.
  [[nodiscard]] const V& sigma_hat() const noexcept { return sigma_hat_; }
  /// e = σ − σ̂ of the last `estimate`.
  [[nodiscard]] const V& error() const noexcept { return error_; }
  /// w = ∫sign(e)dτ.
  [[nodiscard]] const V& integral() const noexcept { return w_; }
  /// ρ1, the gain on sig(e)^½.
  [[nodiscard]] Gain<V> rho1() const noexcept { return rho1_; }

  /// Plain telemetry: f̂, σ̂, e = σ − σ̂ (of the last estimate) and w = ∫sign(e)dτ.
  struct Telemetry {
    V estimate;  ///< f̂
    V sigma_hat;  ///< σ̂
    V error;  ///< e = σ − σ̂
    V integral;  ///< w = ∫sign(e)dτ
    /// The convergence monitor (set_convergence_rule): max |σ_k − σ̂_k| over the channels and
    /// the samples within the band, and converged().
    ConvergenceTelemetry<scalar_type> convergence;
  };
  /// The telemetry of the last estimate.
  [[nodiscard]] Telemetry telemetry() const noexcept {
    return {f_hat_, sigma_hat_, error_, w_, monitor_.telemetry()};
  }
  /// ρ0, the gain on ∫sign(e)dτ; must exceed sup|df/dt|.
  [[nodiscard]] Gain<V> rho0() const noexcept { return rho0_; }

  /// The gains now.
  [[nodiscard]] Gains gains() const noexcept { return {rho1_, rho0_}; }
  /// Replaces the gains when `g.check()` passes and returns its status; otherwise changes
  /// nothing. σ̂ and w are kept.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) {
      rho1_ = g.rho1;
      rho0_ = g.rho0;
    }
    return status;
  }
  /// A snapshot of the state.
  [[nodiscard]] State state() const noexcept {
    return {sigma_hat_, w_, monitor_.state()};
  }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept {
    sigma_hat_ = s.sigma_hat;
    w_ = s.integral;
    monitor_.set_state(s.monitor);
  }

  /// Convergence monitor (core/convergence.hpp): the measure is the output error
  /// |σ_k − σ̂_k| of each sample the observer advanced with; it has converged when that stayed
  /// within `rule.tolerance` for `rule.hold_samples` samples (hosm::design::observer gives
  /// the tolerance for the stated bounds). Without a rule, converged() is false. Read it in
  /// `telemetry().convergence`.
  void set_convergence_rule(const ConvergenceRule<scalar_type>& rule) noexcept {
    monitor_.set_rule(rule);
  }

 private:
  Gain<V> rho1_;
  Gain<V> rho0_;
  Clamp clamp_;
  V sigma_hat_ = zero_signal<V>();
  V w_ = zero_signal<V>();
  V error_ = zero_signal<V>();
  V f_hat_ = zero_signal<V>();
  ConvergenceMonitor<V> monitor_{};
};

/// Deduces the scalar type from the gains.
template <std::floating_point S>
SuperTwistingObserver(S, S) -> SuperTwistingObserver<S>;
/// Deduces the scalar type and the clamp.
template <std::floating_point S, class Clamp>
SuperTwistingObserver(S, S, Clamp) -> SuperTwistingObserver<S, Clamp>;

}  // namespace hosm
