#pragma once
/// @file
/// The paper's smooth nonlinear PI law, eq. (7): u = −α1·sig(σ)^½ − α0·∫sig(σ)^⅓dτ.
/// Equations: `docs/equations.md#eq-7`, `docs/equations.md#theorem`,
/// `docs/equations.md#integral-law`.

#include "hosm/controllers/integral_law.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/integral_clamp.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/signal.hpp"

#include <concepts>

namespace hosm {

/// The shape of eq. (7) in the integral law family: k1 = α1, k2 = α0, φ1(σ) = ⌊σ⌉^½,
/// φ2(σ) = ⌊σ⌉^⅓, on the signal V.
template <Signal V>
struct SmoothPIShape {
  /// The signal type.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// The gains (α1, α0) of eq. (7), for `gains()` / `set_gains()`.
  struct Gains {
    /// α1 > 0, the gain on sig(σ)^½: one per channel, or one for all.
    Gain<V> alpha1;
    /// α0 > 0, the gain on ∫sig(σ)^⅓dτ: one per channel, or one for all.
    Gain<V> alpha0;
    /// α1, α0 finite and > 0; the error names the first that is not.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::first_error(config::positive("SmoothPI", "alpha1", alpha1),
                                 config::positive("SmoothPI", "alpha0", alpha0));
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// k1 = α1 of channel i.
  [[nodiscard]] static scalar_type k1(const Gains& g, int i) noexcept { return channel(g.alpha1, i); }
  /// k2 = α0 of channel i.
  [[nodiscard]] static scalar_type k2(const Gains& g, int i) noexcept { return channel(g.alpha0, i); }
  /// φ1(σ) = ⌊σ⌉^½.
  [[nodiscard]] static scalar_type phi1(const Gains&, int, scalar_type sigma) noexcept {
    return sig_half(sigma);
  }
  /// φ2(σ) = ⌊σ⌉^⅓.
  [[nodiscard]] static scalar_type phi2(const Gains&, int, scalar_type sigma) noexcept {
    return sig_third(sigma);
  }
};

/// u_k = −α1·|σ_k|^½·sign(σ_k) − α0·I_k,  I_{k+1} = I_k + T·|σ_k|^⅓·sign(σ_k)
/// (eq. 7, forward Euler): `IntegralLaw<V, SmoothPIShape>`. Theorem (Section V): with f = 0
/// and α0, α1 > 0, σ and dσ/dt → 0 asymptotically; with x1 = σ, x2 = −α0·I the Lyapunov
/// function of eq. (9) is V = ¾·α0·|x1|^{4/3} + x2²/2, with dV/dt = −α0·α1·|x1|^{5/6}
/// (eq. 10). Put a Deadband in front (`Deadbanded`) for eq. (18). `Clamp` limits I
/// (anti-windup). Preconditions: α1, α0 > 0. Models ControlLaw.
template <Signal V, class Clamp = NoIntegralClamp>
class SmoothPI : public IntegralLaw<V, SmoothPIShape<V>, Clamp> {
  using Law = IntegralLaw<V, SmoothPIShape<V>, Clamp>;

 public:
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;

  /// From the Gains aggregate; the same preconditions.
  explicit SmoothPI(const typename Law::Gains& g, Clamp clamp = Clamp{}) : Law(g, clamp) {}
  /// Preconditions α1, α0 > 0 (else std::invalid_argument); `clamp` limits I. Each gain one
  /// per channel, or one for all.
  SmoothPI(Gain<V> alpha1, Gain<V> alpha0, Clamp clamp = Clamp{})
      : Law({alpha1, alpha0}, clamp) {}
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(Gain<V> alpha1, Gain<V> alpha0,
                                          const Clamp& clamp = Clamp{}) noexcept {
    return Law::check({alpha1, alpha0}, clamp);
  }

  /// x2 = −α0·I, the second state of the Theorem's proof (eq. 8), channel by channel.
  [[nodiscard]] V x2() const noexcept {
    const Gain<V> a0 = alpha0();
    const V& integral = this->integral();
    return generate_channels<V>(
        [&](int i) noexcept { return -channel(a0, i) * channel(integral, i); });
  }
  /// α1, the proportional gain on sig(σ)^½ (one per channel for a vector law).
  [[nodiscard]] Gain<V> alpha1() const noexcept { return this->gains().alpha1; }
  /// α0, the gain on ∫sig(σ)^⅓dτ (one per channel for a vector law).
  [[nodiscard]] Gain<V> alpha0() const noexcept { return this->gains().alpha0; }
};

/// Deduces the scalar type from the gains.
template <std::floating_point S>
SmoothPI(S, S) -> SmoothPI<S>;
/// Deduces the scalar type and the clamp.
template <std::floating_point S, class Clamp>
SmoothPI(S, S, Clamp) -> SmoothPI<S, Clamp>;

}  // namespace hosm
