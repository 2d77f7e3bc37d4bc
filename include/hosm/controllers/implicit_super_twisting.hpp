#pragma once
/// @file
/// The implicit (backward-Euler) discretization of the super-twisting law (Brogliato, Polyakov &
/// Efimov 2020), solved in closed form at each sample, and `DiscreteSuperTwisting<V, D>`, which
/// picks the explicit `SuperTwisting` or this class at compile time.
/// Equations: `docs/equations.md#implicit-super-twisting`.

#include "hosm/controllers/discretization.hpp"
#include "hosm/controllers/super_twisting.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/integral_clamp.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"

#include <cmath>
#include <concepts>
#include <type_traits>

namespace hosm {

/// The per-sample solution of the implicit super-twisting step, one channel.
template <std::floating_point S>
struct ImplicitSuperTwistingStep {
  S sigma_next;  ///< σ̃_{k+1}, the nominal prediction of the next sliding variable
  S selection;   ///< s ∈ Sgn(σ̃_{k+1}), the value of the set-valued sign
};

/// Solves  σ̃ + T·ρ1·⌊σ̃⌉^½ + T²·ρ0·s = z,  s ∈ Sgn(σ̃)  for (σ̃, s) (Brogliato, Polyakov &
/// Efimov, "The implicit discretization of the super-twisting sliding-mode control algorithm",
/// IEEE Trans. Automatic Control, 2020: the implicit super-twisting step): if |z| ≤ T²ρ0 then σ̃ = 0 and
/// s = z/(T²ρ0); else s = sign z and r = |σ̃|^½ is the positive root of
/// r² + Tρ1·r − (|z| − T²ρ0) = 0, computed as r = 2(|z| − T²ρ0)/(Tρ1 + √(T²ρ1² + 4(|z| − T²ρ0)))
/// (no cancellation). Unique for T, ρ0, ρ1 > 0 (the left side is strictly monotone in σ̃).
template <std::floating_point S>
[[nodiscard]] inline ImplicitSuperTwistingStep<S> solve_implicit_super_twisting(S z, S T, S rho1,
                                                                                S rho0) noexcept {
  const S band = T * T * rho0;
  const S a = std::fabs(z);
  if (a <= band) return {S{0}, z / band};
  const S c = a - band;
  const S b = T * rho1;
  const S r = S{2} * c / (b + std::sqrt(b * b + S{4} * c));
  return {std::copysign(r * r, z), sign(z)};
}

/// Super-twisting, u = −ρ1·⌊σ⌉^½ − ρ0·∫s dτ with s ∈ Sgn(σ), discretized implicitly
/// (Brogliato, Polyakov & Efimov 2020): with v_k = −ρ0·w_k the closed loop of the nominal model
/// σ̃_{k+1} = σ_k + T·(f̂_k + u_k) is
///     σ̃_{k+1} = σ_k + T·(f̂_k − ρ1·⌊σ̃_{k+1}⌉^½ + v_{k+1}),   v_{k+1} = v_k − T·ρ0·s,
///     s ∈ Sgn(σ̃_{k+1}),
/// i.e. `solve_implicit_super_twisting(z = σ_k + T·(f̂_k + v_k))`; then
///     w_{k+1} = w_k + T·s,   u_k = −ρ1·⌊σ̃_{k+1}⌉^½ − ρ0·w_{k+1}.
/// Inside the band |z| ≤ T²ρ0 this is u_k = −σ_k/T − f̂_k: the control goes to the equivalent
/// control without switching, so it does not chatter.
/// `D` = ImplicitEuler: f̂ = 0, the published scheme; the band under a disturbance is
/// |σ| ≈ T·|f| (O(T)). `D` = ImplicitEulerWithDisturbanceEstimate: f̂_k from
/// OneStepDisturbanceEstimate and |σ| = O(T²) when |df/dt| < ρ0 (discretization.hpp).
/// Same gains and same meaning of w as `SuperTwisting`; `Clamp` limits w.
/// Channel i with its own ρ1, ρ0 (each one per channel, or one for all).
/// Preconditions: ρ1, ρ0 > 0. Models ControlLaw.
template <Signal V, class Clamp = NoIntegralClamp, Discretization D = ImplicitEuler>
  requires(D::implicit)
class ImplicitSuperTwisting {
 public:
  /// The signal type: a scalar or a fixed-size Eigen vector, one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// The implicit discretization policy (ImplicitEuler or ImplicitEulerWithDisturbanceEstimate).
  using discretization_type = D;

  /// The gains (ρ1, ρ0), the same as SuperTwisting's, for `gains()` / `set_gains()`.
  struct Gains {
    /// ρ1 > 0, the gain on sig(σ)^½: one per channel, or one for all.
    Gain<V> rho1;
    /// ρ0 > 0, the gain on the integral of the sign: one per channel, or one for all.
    Gain<V> rho0;
    /// ρ1, ρ0 finite and > 0; the error names the first that is not.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::first_error(config::positive("ImplicitSuperTwisting", "rho1", rho1),
                                 config::positive("ImplicitSuperTwisting", "rho0", rho0));
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The state: w and the one-step estimate's previous sample.
  struct State {
    /// w = ∫s dτ.
    V integral;
    /// σ_{k−1}, u_{k−1} of the one-step disturbance estimate (unused for ImplicitEuler).
    typename OneStepDisturbanceEstimate<V, D>::State estimate;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// From the Gains aggregate; the same preconditions.
  explicit ImplicitSuperTwisting(const Gains& g, Clamp clamp = Clamp{})
      : ImplicitSuperTwisting(g.rho1, g.rho0, clamp) {}
  /// Preconditions ρ1, ρ0 > 0 (else std::invalid_argument); `clamp` limits w.
  ImplicitSuperTwisting(Gain<V> rho1, Gain<V> rho0, Clamp clamp = Clamp{})
      : rho1_(rho1), rho0_(rho0), clamp_(clamp) {
    enforce(check(rho1, rho0, clamp));
  }
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(Gain<V> rho1, Gain<V> rho0,
                                          const Clamp& clamp = Clamp{}) noexcept {
    return config::first_error(Gains{rho1, rho0}.check(), clamp.check());
  }

  /// u_k = −ρ1·sig(σ̃_{k+1})^½ − ρ0·w_{k+1}, from the implicit solve at sample k.
  [[nodiscard]] V output(const Sample<V>& s) const noexcept {
    const Solution x = solve(s);
    return generate_channels<V>([this, &x](int i) noexcept {
      return -channel(rho1_, i) * sig_half(channel(x.sigma_next, i)) -
             channel(rho0_, i) * channel(x.w_next, i);
    });
  }

  /// w_{k+1} from the implicit solve; the one-step estimate (if any) records σ_k and u_applied.
  void advance(const Sample<V>& s, const V& u_applied) noexcept {
    w_ = solve(s).w_next;
    estimate_.advance(s, u_applied);
  }

  /// σ̃_{k+1}, the nominal prediction of the next sliding variable at sample s (0 inside the
  /// band): what the implicit step drives σ to.
  [[nodiscard]] V predicted_sigma(const Sample<V>& s) const noexcept { return solve(s).sigma_next; }

  /// w = 0; the one-step estimate forgets the previous sample.
  void reset() noexcept {
    w_ = zero_signal<V>();
    estimate_.reset();
  }

  /// w = ∫s dτ, the integral state (v = −ρ0·w).
  [[nodiscard]] const V& integral() const noexcept { return w_; }
  /// ρ1, the gain on sig(σ)^½.
  [[nodiscard]] Gain<V> rho1() const noexcept { return rho1_; }
  /// ρ0, the gain on the integral of the sign.
  [[nodiscard]] Gain<V> rho0() const noexcept { return rho0_; }

  /// The gains now.
  [[nodiscard]] Gains gains() const noexcept { return {rho1_, rho0_}; }
  /// Replaces the gains when `g.check()` passes and returns its status; otherwise changes
  /// nothing. w and the one-step estimate are kept.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) {
      rho1_ = g.rho1;
      rho0_ = g.rho0;
    }
    return status;
  }
  /// A snapshot of the state.
  [[nodiscard]] State state() const noexcept { return {w_, estimate_.state()}; }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept {
    w_ = s.integral;
    estimate_.set_state(s.estimate);
  }

 private:
  struct Solution {
    V sigma_next;
    V w_next;
  };

  /// z = σ_k + T·(f̂_k + v_k), v_k = −ρ0·w_k; then the closed-form step per channel.
  [[nodiscard]] Solution solve(const Sample<V>& s) const noexcept {
    const scalar_type T = s.period;
    const V f_hat = V(estimate_.estimate(s));
    const V z = generate_channels<V>([&](int i) noexcept {
      return channel(s.sigma, i) +
             T * (channel(f_hat, i) - channel(rho0_, i) * channel(w_, i));
    });
    Solution x{zero_signal<V>(), w_};
    for (int i = 0; i < channels_of<V>; ++i) {
      const auto step =
          solve_implicit_super_twisting(channel(z, i), T, channel(rho1_, i), channel(rho0_, i));
      channel(x.sigma_next, i) = step.sigma_next;
      channel(x.w_next, i) += T * step.selection;
    }
    x.w_next = clamp_(x.w_next);
    return x;
  }

  Gain<V> rho1_;
  Gain<V> rho0_;
  Clamp clamp_;
  V w_ = zero_signal<V>();
  OneStepDisturbanceEstimate<V, D> estimate_{};
};

/// Deduces the scalar type from the gains (ImplicitEuler).
template <std::floating_point S>
ImplicitSuperTwisting(S, S) -> ImplicitSuperTwisting<S>;
/// Deduces the scalar type and the clamp (ImplicitEuler).
template <std::floating_point S, class Clamp>
ImplicitSuperTwisting(S, S, Clamp) -> ImplicitSuperTwisting<S, Clamp>;

namespace detail {
template <Signal V, class D, class Clamp, bool Implicit = D::implicit>
struct discrete_super_twisting {
  using type = SuperTwisting<V, Clamp>;
};
template <Signal V, class D, class Clamp>
struct discrete_super_twisting<V, D, Clamp, true> {
  using type = ImplicitSuperTwisting<V, Clamp, D>;
};
}  // namespace detail

/// Super-twisting with its discretization chosen at compile time, one constructor
/// (ρ1, ρ0, clamp) for all: `DiscreteSuperTwisting<V>` (= ExplicitEuler) is the existing
/// `SuperTwisting<V, Clamp>`, `DiscreteSuperTwisting<V, ImplicitEuler>` is
/// `ImplicitSuperTwisting<V, Clamp, ImplicitEuler>`.
template <Signal V, Discretization D = ExplicitEuler, class Clamp = NoIntegralClamp>
using DiscreteSuperTwisting = typename detail::discrete_super_twisting<V, D, Clamp>::type;

}  // namespace hosm
