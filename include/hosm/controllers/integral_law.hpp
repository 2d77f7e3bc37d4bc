#pragma once
/// @file
/// The integral law family u = −k1·φ1(σ) − k2·∫φ2(σ)dτ, written once: the smooth PI law
/// (eq. 7), super-twisting (eq. 6) and the generalized super-twisting algorithm are its
/// instances, each given by a shape (its gains and its φ1, φ2).
/// Equations: `docs/equations.md#integral-law`, `docs/equations.md#anti-windup`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/integral_clamp.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"

#include <concepts>

namespace hosm {

/// A shape of the integral law family on the signal `Shape::signal_type` V (scalar type
/// `Shape::scalar_type` S): a `Shape::Gains` aggregate with `check()` and `==` (its gains one
/// per channel, or one for all: `Gain<V>`), the gains of channel i `Shape::k1(g, i)`,
/// `Shape::k2(g, i)` and the functions of channel i `Shape::phi1(g, i, σ_i)`,
/// `Shape::phi2(g, i, σ_i)`.
template <class Shape>
concept IntegralLawShape =
    Signal<typename Shape::signal_type> &&
    std::same_as<typename Shape::scalar_type, scalar_of<typename Shape::signal_type>> &&
    std::equality_comparable<typename Shape::Gains> &&
    requires(const typename Shape::Gains& g, int i, typename Shape::scalar_type x) {
      { g.check() } -> std::same_as<ConfigStatus>;
      { Shape::k1(g, i) } -> std::same_as<typename Shape::scalar_type>;
      { Shape::k2(g, i) } -> std::same_as<typename Shape::scalar_type>;
      { Shape::phi1(g, i, x) } -> std::same_as<typename Shape::scalar_type>;
      { Shape::phi2(g, i, x) } -> std::same_as<typename Shape::scalar_type>;
    };

/// The integral law u = −k1·φ1(σ) − k2·∫φ2(σ)dτ, channel by channel, forward Euler at T:
///     u_k = −k1·φ1(σ_k) − k2·I_k,   I_{k+1} = clamp(I_k + T·φ2(σ_k))
/// (`docs/equations.md#integral-law`). `Shape` gives the gains and φ1, φ2 (IntegralLawShape):
/// SmoothPIShape (eq. 7: φ1 = ⌊σ⌉^½, φ2 = ⌊σ⌉^⅓), SuperTwistingShape (eq. 6: φ2 = sign σ),
/// GeneralizedSuperTwistingShape (Moreno 2009). `Clamp` limits I (anti-windup); after each
/// update a subnormal I is flushed to ±0 (apply_clamp). Preconditions: `Gains::check()` and
/// `Clamp::check()` pass. Channel i uses the gains of channel i (one per channel, or one for
/// all). Models ControlLaw, ChannelwiseLaw, Tunable and Restorable.
template <Signal V, IntegralLawShape Shape, class Clamp = NoIntegralClamp>
  requires std::same_as<typename Shape::signal_type, V>
class IntegralLaw {
 public:
  /// The signal type: a scalar or a fixed-size Eigen vector, one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// The shape: gains and φ1, φ2.
  using shape_type = Shape;
  /// The anti-windup policy on I.
  using clamp_type = Clamp;
  /// The shape's gains, for `gains()` / `set_gains()`.
  using Gains = typename Shape::Gains;
  /// The state: I = ∫φ2(σ)dτ.
  struct State {
    /// I, the integral state.
    V integral;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// Preconditions: `check(gains, clamp)` passes (else std::invalid_argument naming the
  /// parameter); I starts at 0.
  explicit IntegralLaw(const Gains& gains, Clamp clamp = Clamp{}) : gains_(gains), clamp_(clamp) {
    enforce(check(gains, clamp));
  }
  /// The check the constructor enforces, without throwing (for try_make): the gains first,
  /// then the clamp.
  [[nodiscard]] static ConfigStatus check(const Gains& gains, const Clamp& clamp = Clamp{}) noexcept {
    return config::first_error(gains.check(), clamp.check());
  }

  /// u_k = −k1·φ1(σ_k) − k2·I_k.
  [[nodiscard]] V output(const Sample<V>& s) const noexcept { return output_by_channel(*this, s); }
  /// I_{k+1} = I_k + T·φ2(σ_k), then the clamp.
  void advance(const Sample<V>& s, const V& u_applied) noexcept {
    advance_by_channel(*this, s, u_applied);
  }

  /// Channel i of `output` (ChannelwiseLaw): −k1·φ1(σ_i) − k2·I_i.
  [[nodiscard]] scalar_type output_channel(const Sample<scalar_type>& s, int i) const noexcept {
    return -Shape::k1(gains_, i) * Shape::phi1(gains_, i, s.sigma) -
           Shape::k2(gains_, i) * channel(integral_, i);
  }
  /// Channel i of `advance`: I_i += T·φ2(σ_i), then the clamp.
  void advance_channel(const Sample<scalar_type>& s, scalar_type, int i) noexcept {
    scalar_type integral = channel(integral_, i) + s.period * Shape::phi2(gains_, i, s.sigma);
    apply_clamp(clamp_, integral);
    channel(integral_, i) = integral;
  }
  /// I = 0.
  void reset() noexcept { integral_ = zero_signal<V>(); }

  /// I = ∫φ2(σ)dτ, the integral state.
  [[nodiscard]] const V& integral() const noexcept { return integral_; }
  /// The anti-windup policy.
  [[nodiscard]] const Clamp& clamp() const noexcept { return clamp_; }

  /// The gains now.
  [[nodiscard]] Gains gains() const noexcept { return gains_; }
  /// Replaces the gains when `g.check()` passes and returns its status; otherwise changes
  /// nothing. The integral I is kept (the next output is −k1·φ1(σ) − k2·I with the new gains).
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) gains_ = g;
    return status;
  }
  /// A snapshot of the state.
  [[nodiscard]] State state() const noexcept { return {integral_}; }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept { integral_ = s.integral; }

 private:
  Gains gains_;
  Clamp clamp_;
  V integral_ = zero_signal<V>();
};

}  // namespace hosm
