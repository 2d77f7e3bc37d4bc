#pragma once
/// @file
/// The classical first-order sliding-mode law u = −ρ·sign(σ) (Utkin 1977), with its
/// discretization chosen at compile time: explicit (the digital-chattering baseline) or implicit
/// (Acary & Brogliato 2010, chattering-free).
/// Equations: `docs/equations.md#first-order-smc`, `docs/equations.md#implicit-euler`.

#include "hosm/controllers/discretization.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"

#include <cmath>
#include <concepts>

namespace hosm {

/// First-order SMC, u ∈ −ρ·Sgn(σ), for dσ/dt = f + u with |f| < ρ.
///
/// - `ExplicitEuler` (default): u_k = −ρ·sign(σ_k). Sampled, σ stays in a band O(T) but u
///   switches between ±ρ at up to the sampling rate (digital chattering).
/// - `ImplicitEuler` (Acary & Brogliato 2010, "Implicit Euler numerical scheme and
///   chattering-free implementation of sliding mode systems", Systems & Control Letters 59(5)): the
///   set-valued law is evaluated at the predicted σ̃_{k+1} = σ_k + T·u_k, i.e.
///   u_k ∈ −ρ·Sgn(σ_k + T·u_k), whose unique solution is the projection
///       u_k = −ρ·sat(σ_k / (ρ·T)),   sat(x) = max(−1, min(1, x)):
///   u_k = −σ_k/T when |σ_k| ≤ ρT (σ̃_{k+1} = 0, the discrete equivalent control), else
///   −ρ·sign(σ_k). Without a disturbance σ reaches 0 exactly after ⌈|σ_0|/(ρT)⌉ samples;
///   with one, |σ| ≲ T·|f| and u is the (smooth) delayed equivalent control −f̄_{k−1}.
/// - `ImplicitEulerWithDisturbanceEstimate`: the same projection of (σ_k + T·f̂_k), f̂_k from
///   OneStepDisturbanceEstimate: |σ| = O(T²) (see discretization.hpp).
/// In every case |u_k| ≤ ρ. Channel i with its own ρ_i (one per channel, or one for all).
/// Stateless except for the estimate. Precondition: ρ > 0.
/// Models ControlLaw.
template <Signal V, Discretization D = ExplicitEuler>
class FirstOrderSMC {
 public:
  /// The signal type: a scalar or a fixed-size Eigen vector, one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// The discretization policy (ExplicitEuler, ImplicitEuler, ImplicitEulerWithDisturbanceEstimate).
  using discretization_type = D;

  /// The switching gain ρ, for `gains()` / `set_gains()`.
  struct Gains {
    /// ρ > 0 (units of u): one per channel, or one for all.
    Gain<V> rho;
    /// ρ finite and > 0.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::positive("FirstOrderSMC", "rho", rho);
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The state: the one-step estimate's previous sample (kept but unused by ExplicitEuler and
  /// ImplicitEuler).
  struct State {
    /// σ_{k−1}, u_{k−1} of the one-step disturbance estimate.
    typename OneStepDisturbanceEstimate<V, D>::State estimate;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// From the Gains aggregate; the same precondition.
  explicit FirstOrderSMC(const Gains& g) : FirstOrderSMC(g.rho) {}
  /// Precondition: ρ finite and > 0 (else std::invalid_argument).
  explicit FirstOrderSMC(Gain<V> rho) : rho_(rho) { enforce(check(rho)); }
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(Gain<V> rho) noexcept {
    return Gains{rho}.check();
  }

  /// Explicit: −ρ·sign(σ_k); implicit: the projection −ρ·sat((σ_k + T·f̂_k)/(ρT)), f̂_k = 0 for ImplicitEuler.
  [[nodiscard]] V output(const Sample<V>& s) const noexcept {
    if constexpr (!D::implicit) {
      if constexpr (std::floating_point<V>) {
        return V(-rho_ * sign(s.sigma));
      } else {
        const V& sigma = s.sigma;
        return generate_channels<V>(
            [this, &sigma](int i) noexcept { return -rho_[i] * sign(sigma[i]); });
      }
    } else {
      const V z = V(s.sigma + s.period * estimate_.estimate(s));
      const scalar_type T = s.period;
      return generate_channels<V>([this, &z, T](int i) noexcept {
        const scalar_type rho = channel(rho_, i);
        const scalar_type band = rho * T;
        const scalar_type x = channel(z, i);
        return std::fabs(x) <= band ? -x / T : -rho * sign(x);
      });
    }
  }
  /// Records σ_k and u_applied for the one-step estimate (nothing for the other policies).
  void advance(const Sample<V>& s, const V& u_applied) noexcept {
    estimate_.advance(s, u_applied);
  }
  /// Forgets the one-step estimate's previous sample.
  void reset() noexcept { estimate_.reset(); }

  /// ρ, the switching gain (units of u; one per channel for a vector law).
  [[nodiscard]] Gain<V> rho() const noexcept { return rho_; }

  /// The gain now.
  [[nodiscard]] Gains gains() const noexcept { return {rho_}; }
  /// Replaces ρ when `g.check()` passes and returns its status; otherwise changes nothing
  /// (the one-step estimate is kept).
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) rho_ = g.rho;
    return status;
  }
  /// A snapshot of the state.
  [[nodiscard]] State state() const noexcept { return {estimate_.state()}; }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept { estimate_.set_state(s.estimate); }

 private:
  Gain<V> rho_;
  OneStepDisturbanceEstimate<V, D> estimate_{};
};

/// Deduces the scalar type from the gain (ExplicitEuler).
template <std::floating_point S>
FirstOrderSMC(S) -> FirstOrderSMC<S>;

}  // namespace hosm
