#pragma once
/// @file
/// Levant's super-twisting law, eq. (6): u = −ρ1·sig(σ)^½ − ρ0·∫sign(σ)dτ
/// (the paper's comparison law, eq. 19, adds −10σ).
/// Equations: `docs/equations.md#eq-6`, `docs/equations.md#eq-19`,
/// `docs/equations.md#integral-law`.

#include "hosm/controllers/integral_law.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/integral_clamp.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/signal.hpp"

#include <concepts>

namespace hosm {

/// The shape of eq. (6) in the integral law family: k1 = ρ1, k2 = ρ0, φ1(σ) = ⌊σ⌉^½,
/// φ2(σ) = sign σ, on the signal V.
template <Signal V>
struct SuperTwistingShape {
  /// The signal type.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// The gains (ρ1, ρ0) of eq. (6), for `gains()` / `set_gains()`.
  struct Gains {
    /// ρ1 > 0, the gain on sig(σ)^½: one per channel, or one for all.
    Gain<V> rho1;
    /// ρ0 > 0, the gain on ∫sign(σ)dτ: one per channel, or one for all.
    Gain<V> rho0;
    /// ρ1, ρ0 finite and > 0; the error names the first that is not.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::first_error(config::positive("SuperTwisting", "rho1", rho1),
                                 config::positive("SuperTwisting", "rho0", rho0));
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// k1 = ρ1 of channel i.
  [[nodiscard]] static scalar_type k1(const Gains& g, int i) noexcept { return channel(g.rho1, i); }
  /// k2 = ρ0 of channel i.
  [[nodiscard]] static scalar_type k2(const Gains& g, int i) noexcept { return channel(g.rho0, i); }
  /// φ1(σ) = ⌊σ⌉^½.
  [[nodiscard]] static scalar_type phi1(const Gains&, int, scalar_type sigma) noexcept {
    return sig_half(sigma);
  }
  /// φ2(σ) = sign σ.
  [[nodiscard]] static scalar_type phi2(const Gains&, int, scalar_type sigma) noexcept {
    return sign(sigma);
  }
};

/// u_k = −ρ1·|σ_k|^½·sign(σ_k) − ρ0·w_k,  w_{k+1} = w_k + T·sign(σ_k)  (eq. 6, forward Euler):
/// `IntegralLaw<V, SuperTwistingShape>`, w its integral. Sampled at period T it keeps σ in a
/// band O(T²) (second-order real sliding) but its control derivative chatters near the
/// Nyquist rate (Figs. 6–7).
/// Preconditions: ρ1, ρ0 > 0. `Clamp` limits w (anti-windup). Models ControlLaw.
template <Signal V, class Clamp = NoIntegralClamp>
class SuperTwisting : public IntegralLaw<V, SuperTwistingShape<V>, Clamp> {
  using Law = IntegralLaw<V, SuperTwistingShape<V>, Clamp>;

 public:
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;

  /// From the Gains aggregate; the same preconditions.
  explicit SuperTwisting(const typename Law::Gains& g, Clamp clamp = Clamp{}) : Law(g, clamp) {}
  /// Preconditions ρ1, ρ0 > 0 (else std::invalid_argument); `clamp` limits w. Each gain one
  /// per channel, or one for all.
  SuperTwisting(Gain<V> rho1, Gain<V> rho0, Clamp clamp = Clamp{})
      : Law({rho1, rho0}, clamp) {}
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(Gain<V> rho1, Gain<V> rho0,
                                          const Clamp& clamp = Clamp{}) noexcept {
    return Law::check({rho1, rho0}, clamp);
  }

  /// ρ1, the gain on sig(σ)^½ (one per channel for a vector law).
  [[nodiscard]] Gain<V> rho1() const noexcept { return this->gains().rho1; }
  /// ρ0, the gain on ∫sign(σ)dτ (one per channel for a vector law).
  [[nodiscard]] Gain<V> rho0() const noexcept { return this->gains().rho0; }
};

/// Deduces the scalar type from the gains.
template <std::floating_point S>
SuperTwisting(S, S) -> SuperTwisting<S>;
/// Deduces the scalar type and the clamp.
template <std::floating_point S, class Clamp>
SuperTwisting(S, S, Clamp) -> SuperTwisting<S, Clamp>;

}  // namespace hosm
