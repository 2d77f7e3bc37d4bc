#pragma once
/// @file
/// The classical first-order sliding-mode law u = −ρ·sign(σ) (Utkin 1977), with its
/// discretization chosen at compile time: explicit (the digital-chattering baseline) or implicit
/// (Acary & Brogliato 2010, chattering-free).
/// Equations: docs/equations.md#first-order-smc, docs/equations.md#implicit-euler.

#include "hosm/controllers/discretization.hpp"
#include "hosm/core/config_error.hpp"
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
/// In every case |u_k| ≤ ρ. Stateless except for the estimate. Precondition: ρ > 0.
/// Models ControlLaw.
template <Signal V, Discretization D = ExplicitEuler>
class FirstOrderSMC {
 public:
  using signal_type = V;
  using scalar_type = scalar_of<V>;
  using discretization_type = D;

  explicit FirstOrderSMC(scalar_type rho) : rho_(rho) { enforce(check(rho)); }
  [[nodiscard]] static ConfigStatus check(scalar_type rho) noexcept {
    return config::positive("FirstOrderSMC", "rho", rho);
  }

  [[nodiscard]] V output(const Sample<V>& s) const noexcept {
    if constexpr (!D::implicit) {
      return V(-rho_ * sign(s.sigma));
    } else {
      const V z = V(s.sigma + s.period * estimate_.estimate(s));
      const scalar_type band = rho_ * s.period;
      const scalar_type rho = rho_;
      const scalar_type T = s.period;
      return map_channels(z, [band, rho, T](scalar_type x) noexcept {
        return std::fabs(x) <= band ? -x / T : -rho * sign(x);
      });
    }
  }
  void advance(const Sample<V>& s, const V& u_applied) noexcept {
    estimate_.advance(s, u_applied);
  }
  void reset() noexcept { estimate_.reset(); }

  [[nodiscard]] scalar_type rho() const noexcept { return rho_; }

 private:
  scalar_type rho_;
  OneStepDisturbanceEstimate<V, D> estimate_{};
};

template <std::floating_point S>
FirstOrderSMC(S) -> FirstOrderSMC<S>;

}  // namespace hosm
