#pragma once
/// @file
/// Moreno's generalized super-twisting algorithm (GSTA): super-twisting with added linear terms.
/// Equations: `docs/equations.md#generalized-super-twisting`, `docs/equations.md#integral-law`.

#include "hosm/controllers/integral_law.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/integral_clamp.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/signal.hpp"

#include <concepts>

namespace hosm {

/// The shape of the generalized super-twisting algorithm in the integral law family:
/// φ1(σ) = μ1·⌊σ⌉^½ + μ2·σ, φ2(σ) = (μ1²/2)·sign σ + (3/2)·μ1·μ2·⌊σ⌉^½ + μ2²·σ, on the
/// signal V.
template <Signal V>
struct GeneralizedSuperTwistingShape {
  /// The signal type.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// The gains (k1, k2, μ1, μ2), for `gains()` / `set_gains()`; each one per channel, or one
  /// for all.
  struct Gains {
    /// k1 > 0, the gain on φ1: one per channel, or one for all.
    Gain<V> k1;
    /// k2 > 0, the gain on ∫φ2: one per channel, or one for all.
    Gain<V> k2;
    /// μ1 > 0, the weight of ⌊σ⌉^½ in φ1: one per channel, or one for all.
    Gain<V> mu1;
    /// μ2 ≥ 0, the weight of σ in φ1: one per channel, or one for all.
    Gain<V> mu2;
    /// k1, k2, μ1 finite and > 0, μ2 finite and ≥ 0; the error names the first that is not.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::first_error(config::positive("GeneralizedSuperTwisting", "k1", k1),
                                 config::positive("GeneralizedSuperTwisting", "k2", k2),
                                 config::positive("GeneralizedSuperTwisting", "mu1", mu1),
                                 config::non_negative("GeneralizedSuperTwisting", "mu2", mu2));
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// k1 of channel i.
  [[nodiscard]] static scalar_type k1(const Gains& g, int i) noexcept { return channel(g.k1, i); }
  /// k2 of channel i.
  [[nodiscard]] static scalar_type k2(const Gains& g, int i) noexcept { return channel(g.k2, i); }
  /// φ1(σ) = μ1·⌊σ⌉^½ + μ2·σ, with channel i's μ1, μ2.
  [[nodiscard]] static scalar_type phi1(const Gains& g, int i, scalar_type sigma) noexcept {
    return channel(g.mu1, i) * sig_half(sigma) + channel(g.mu2, i) * sigma;
  }
  /// φ2(σ) = (μ1²/2)·sign σ + (3/2)·μ1·μ2·⌊σ⌉^½ + μ2²·σ, with channel i's μ1, μ2.
  [[nodiscard]] static scalar_type phi2(const Gains& g, int i, scalar_type sigma) noexcept {
    using S = scalar_type;
    const S mu1 = channel(g.mu1, i);
    const S mu2 = channel(g.mu2, i);
    return (mu1 * mu1 / S{2}) * sign(sigma) + (S{1.5} * mu1 * mu2) * sig_half(sigma) +
           (mu2 * mu2) * sigma;
  }
};

/// The generalized super-twisting algorithm (J. A. Moreno, "A linear framework for the robust
/// stability analysis of a generalized super-twisting algorithm", 6th Int. Conf. on Electrical
/// Engineering, Computing Science and Automatic Control (CCE), 2009; also Moreno & Osorio 2012):
///     u = −k1·φ1(σ) − k2·∫φ2(σ)dτ,
///     φ1(σ) = μ1·⌊σ⌉^½ + μ2·σ,
///     φ2(σ) = φ1′(σ)·φ1(σ) = (μ1²/2)·sign(σ) + (3/2)·μ1·μ2·⌊σ⌉^½ + μ2²·σ.
/// μ2 = 0, μ1 = 1 is the super-twisting law with ρ1 = k1, ρ0 = k2/2. The linear terms make the
/// convergence fast far from σ = 0 and add robustness to perturbations growing linearly in σ
/// (Moreno 2009); near σ = 0 the ⌊σ⌉^½ and sign terms dominate, so the sampled accuracy is the
/// super-twisting one, O(T²). Gains: with |df/dt| ≤ C the super-twisting limit λ = k1·μ1,
/// α = k2·μ1²/2 should satisfy Levant's (1998) sufficient condition α > C,
/// λ² ≥ 4C·(α + C)/(α − C); Moreno's (2009) quadratic-Lyapunov (LMI) conditions are the
/// general ones. Discrete form: u_k = −k1·φ1(σ_k) − k2·I_k, I_{k+1} = clamp(I_k + T·φ2(σ_k)).
/// `IntegralLaw<V, GeneralizedSuperTwistingShape>`.
/// Preconditions: k1, k2, μ1 > 0, μ2 ≥ 0. Models ControlLaw.
template <Signal V, class Clamp = NoIntegralClamp>
class GeneralizedSuperTwisting
    : public IntegralLaw<V, GeneralizedSuperTwistingShape<V>, Clamp> {
  using Shape = GeneralizedSuperTwistingShape<V>;
  using Law = IntegralLaw<V, Shape, Clamp>;

 public:
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;

  /// From the Gains aggregate; the same preconditions.
  explicit GeneralizedSuperTwisting(const typename Law::Gains& g, Clamp clamp = Clamp{})
      : Law(g, clamp) {}
  /// Preconditions k1, k2, μ1 > 0, μ2 ≥ 0 (else std::invalid_argument); `clamp` limits I.
  /// Each gain one per channel, or one for all.
  GeneralizedSuperTwisting(Gain<V> k1, Gain<V> k2, Gain<V> mu1, Gain<V> mu2,
                           Clamp clamp = Clamp{})
      : Law({k1, k2, mu1, mu2}, clamp) {}
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(Gain<V> k1, Gain<V> k2, Gain<V> mu1, Gain<V> mu2,
                                          const Clamp& clamp = Clamp{}) noexcept {
    return Law::check({k1, k2, mu1, mu2}, clamp);
  }

  /// φ1(σ) = μ1·⌊σ⌉^½ + μ2·σ, channel by channel.
  [[nodiscard]] V phi1(const V& sigma) const noexcept {
    const auto g = this->gains();
    return generate_channels<V>(
        [&g, &sigma](int i) noexcept { return Shape::phi1(g, i, channel(sigma, i)); });
  }
  /// φ2(σ) = (μ1²/2)·sign σ + (3/2)·μ1·μ2·⌊σ⌉^½ + μ2²·σ, channel by channel.
  [[nodiscard]] V phi2(const V& sigma) const noexcept {
    const auto g = this->gains();
    return generate_channels<V>(
        [&g, &sigma](int i) noexcept { return Shape::phi2(g, i, channel(sigma, i)); });
  }

  /// k1, the gain on φ1 (one per channel for a vector law).
  [[nodiscard]] Gain<V> k1() const noexcept { return this->gains().k1; }
  /// k2, the gain on ∫φ2.
  [[nodiscard]] Gain<V> k2() const noexcept { return this->gains().k2; }
  /// μ1, the weight of ⌊σ⌉^½ in φ1.
  [[nodiscard]] Gain<V> mu1() const noexcept { return this->gains().mu1; }
  /// μ2, the weight of σ in φ1.
  [[nodiscard]] Gain<V> mu2() const noexcept { return this->gains().mu2; }
};

/// Deduces the scalar type from the gains.
template <std::floating_point S>
GeneralizedSuperTwisting(S, S, S, S) -> GeneralizedSuperTwisting<S>;
/// Deduces the scalar type and the clamp.
template <std::floating_point S, class Clamp>
GeneralizedSuperTwisting(S, S, S, S, Clamp) -> GeneralizedSuperTwisting<S, Clamp>;

}  // namespace hosm
