#pragma once
/// @file
/// Discretization policies of the discontinuous laws, chosen at compile time:
/// `FirstOrderSMC<V, ImplicitEuler>`, `DiscreteSuperTwisting<V, ImplicitEuler>`. The default,
/// `ExplicitEuler`, is the one explicit-Euler tag of core/explicit_euler.hpp.
///
/// A sampled sliding-mode law that evaluates sign(σ_k) explicitly (forward Euler) chatters at
/// the sampling rate ("digital chattering"): the control jumps by its full gain from sample to
/// sample even when σ is already O(T). The implicit (backward-Euler) discretization of Acary &
/// Brogliato (2010) instead solves, at every sample, the one-step prediction of a nominal model
/// of the plant with the set-valued sign of the *next* sliding variable, which has a closed-form
/// solution for the laws here. The control then settles to the equivalent control, smooth in
/// time, and σ reaches its band in finitely many samples.
///
/// The nominal model. A controller does not know the disturbance f of dσ/dt = f + u, so the
/// per-sample solve needs a nominal prediction of σ_{k+1}:
///   - `ImplicitEuler`: the published schemes as they are (Acary & Brogliato 2010; Brogliato,
///     Polyakov & Efimov 2020): σ̃_{k+1} = σ_k + T·u_k, f taken as 0. Without a disturbance the
///     law is exact (σ = 0 after finitely many samples); with a disturbance the band is
///     |σ| ≈ T·|f|, O(T).
///   - `ImplicitEulerWithDisturbanceEstimate`: the same solve on σ̃_{k+1} = σ_k + T·(f̂_k + u_k),
///     with the one-step disturbance estimate f̂_k = (σ_k − σ_{k−1})/T − u_{k−1} that the ZOH
///     plant gives exactly for the previous interval (f̂_0 = 0). The residual is then
///     T·(f̄_k − f̄_{k−1}) = O(T²) for a Lipschitz f: second-order accuracy, still chattering-free.
///     This is the delayed-data disturbance estimate of the dead-beat sampled-data sliding
///     controllers the paper cites as refs. [8–10] (e.g. Su, Drakunov & Özgüner, "An O(T²)
///     boundary layer in sliding mode for sampled-data systems", IEEE TAC 45(3), 2000), here put
///     inside the implicit solve of both laws: a combination made by this library and validated
///     by its tests, not a published closed form for the super-twisting case. Being dead-beat, it
///     is not robust to unmodeled fast dynamics: behind the actuator of eq. (17) it chatters
///     (examples/law_comparison), where the plain `ImplicitEuler` does not.
///     It needs `advance` to see the control really applied (the SampledController protocol).
/// Equations: `docs/equations.md#implicit-euler`, `docs/equations.md#one-step-disturbance-estimate`.

#include "hosm/core/explicit_euler.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"

#include <concepts>

namespace hosm {

/// Backward (implicit) Euler on the nominal model σ̃_{k+1} = σ_k + T·u_k (f unknown, taken 0):
/// the set-valued sign of σ̃_{k+1} solved exactly each sample (Acary & Brogliato 2010).
struct ImplicitEuler {
  /// Solves the set-valued law at the predicted σ̃_{k+1}.
  static constexpr bool implicit = true;
  /// Nominal model without a disturbance estimate.
  static constexpr bool estimates_disturbance = false;
  /// The policy's name in CSV files and tables.
  static constexpr const char* name = "implicit_euler";
};

/// Backward Euler on σ̃_{k+1} = σ_k + T·(f̂_k + u_k), f̂_k = (σ_k − σ_{k−1})/T − u_{k−1}.
struct ImplicitEulerWithDisturbanceEstimate {
  /// Solves the set-valued law at the predicted σ̃_{k+1}.
  static constexpr bool implicit = true;
  /// Adds the one-step estimate f̂_k to the prediction.
  static constexpr bool estimates_disturbance = true;
  /// The policy's name in CSV files and tables.
  static constexpr const char* name = "implicit_euler_disturbance_estimate";
};

/// A discretization policy: one of the three above (or a user type with the same members).
template <class D>
concept Discretization = requires {
  { D::implicit } -> std::convertible_to<bool>;
  { D::estimates_disturbance } -> std::convertible_to<bool>;
};

/// The one-step disturbance estimate of `ImplicitEulerWithDisturbanceEstimate` for
/// dσ/dt = f + u under a zero-order hold: f̂_k = (σ_k − σ_{k−1})/T − u_{k−1}, the mean of f over
/// the previous sample interval (exact for the ZOH plant), channel by channel; f̂_0 = 0. For the
/// plain policies it is a no-op that always returns 0 (no state is kept).
template <Signal V, Discretization D>
class OneStepDisturbanceEstimate {
 public:
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;

  /// f̂_k from σ_k and the previous sample; 0 before the first advance.
  [[nodiscard]] V estimate(const Sample<V>& s) const noexcept {
    if constexpr (D::estimates_disturbance) {
      if (!has_previous_) return zero_signal<V>();
      return V(V(s.sigma - sigma_prev_) / s.period - u_prev_);
    } else {
      (void)s;
      return zero_signal<V>();
    }
  }
  /// Remember σ_k and the control applied over [t_k, t_{k+1}).
  void advance(const Sample<V>& s, const V& u_applied) noexcept {
    if constexpr (D::estimates_disturbance) {
      sigma_prev_ = s.sigma;
      u_prev_ = u_applied;
      has_previous_ = true;
    } else {
      (void)s;
      (void)u_applied;
    }
  }
  /// Forgets the previous sample (f̂ = 0 until the next advance).
  void reset() noexcept {
    sigma_prev_ = zero_signal<V>();
    u_prev_ = zero_signal<V>();
    has_previous_ = false;
  }

  /// A plain snapshot: σ_{k−1}, u_{k−1} and whether they exist (all 0 and false for the
  /// policies without an estimate).
  struct State {
    /// σ of the previous sample.
    V sigma_previous;
    /// The control applied at the previous sample.
    V u_previous;
    /// False before the first advance (then f̂ = 0).
    bool has_previous;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };
  /// The state now.
  [[nodiscard]] State state() const noexcept { return {sigma_prev_, u_prev_, has_previous_}; }
  /// Puts a state taken by `state()` back.
  void set_state(const State& s) noexcept {
    sigma_prev_ = s.sigma_previous;
    u_prev_ = s.u_previous;
    has_previous_ = s.has_previous;
  }

 private:
  V sigma_prev_ = zero_signal<V>();
  V u_prev_ = zero_signal<V>();
  bool has_previous_ = false;
};

}  // namespace hosm
