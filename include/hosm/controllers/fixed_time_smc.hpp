#pragma once
/// @file
/// The first-order fixed-time sliding-mode law u = −k1·sig(σ)^α − k2·sig(σ)^β − k3·sign(σ),
/// 0 < α < 1 < β, whose settling time is bounded by a constant that does not depend on σ(0)
/// (Polyakov 2012, Lemma 1), with that bound as a method.
/// Equations: `docs/equations.md#fixed-time-smc`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/no_state.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"

#include <cmath>
#include <concepts>
#include <limits>

namespace hosm {

/// Fixed-time SMC for dσ/dt = u + f, |f| ≤ k3, channel by channel:
///
///     u = −k1·⌊σ⌉^α − k2·⌊σ⌉^β − k3·sign(σ),   k1, k2 > 0,  0 < α < 1 < β,  k3 ≥ 0.
///
/// Then d|σ|/dt ≤ −k1·|σ|^α − k2·|σ|^β, and by Polyakov, "Nonlinear feedback design for
/// fixed-time stabilization of linear control systems", IEEE TAC 57(8), 2012, Lemma 1 (with
/// its exponent k = 1), σ = 0 is reached from every σ(0) within
///
///     T_max = 1/(k1·(1 − α)) + 1/(k2·(β − 1))          (`settling_time_bound()`):
///
/// the β term brings |σ| from any σ(0) to 1 within 1/(k2(β−1)), the α term from 1 to 0 within
/// 1/(k1(1−α)). For α = 1 − 1/μ, β = 1 + 1/μ the time is known exactly (Parsegov, Polyakov &
/// Shcherbakov, "Nonlinear fixed-time control protocol for uniform allocation of agents on a
/// segment", CDC 2012; derived in the docs by z = |σ|^{1/μ}; k3 = 0, f = 0): μ/√(k1k2)·arctan(√(k2/k1)·|σ0|^{1/μ}) ≤
/// π·μ/(2√(k1·k2)) (`symmetric_settling_time_bound()`, defined for those exponents only).
/// k3 = 0 is allowed (no disturbance, or a disturbance dominated near 0 by the α term:
/// then σ stays in a band, not at 0).
///
/// Sampled (explicit: u_k from σ_k, held for T) the bound holds up to the band: σ reaches
/// |σ| ≲ T·(k1·b^α + k3 + |f|) around 0 and chatters there (the sign term and the infinite
/// slope of ⌊σ⌉^α at 0), and the β term needs k2·T·|σ0|^{β−1} small: the map
/// σ ↦ σ − T·k2·⌊σ⌉^β overshoots 0 for k2·T·|σ|^{β−1} > 1 and grows for > 2, i.e. from
/// |σ0| > `sampled_escape_radius(T)` the sampled loop diverges. check_stability()
/// (controllers/stability.hpp) reports that radius; the law does not reject any T.
/// Stateless; one update is two `pow` (one when α = ½: `sig`'s exact path) and a sign, the
/// same for every σ (subnormal σ flushed by `sig`). Models ControlLaw.
template <Signal V>
class FixedTimeSMC {
 public:
  /// The signal type: a scalar or a fixed-size Eigen vector, one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;

  /// The gains and exponents, for `gains()` / `set_gains()`.
  struct Gains {
    /// k1 > 0, the gain on ⌊σ⌉^α: one per channel, or one for all.
    Gain<V> k1;
    /// k2 > 0, the gain on ⌊σ⌉^β: one per channel, or one for all.
    Gain<V> k2;
    /// k3 ≥ 0, the gain on sign σ (≥ sup|f| for the disturbed case): one per channel, or one for all.
    Gain<V> k3;
    /// α ∈ (0, 1): one per channel, or one for all.
    Gain<V> alpha;
    /// β > 1: one per channel, or one for all.
    Gain<V> beta;
    /// k1, k2 finite and > 0, k3 finite and ≥ 0, 0 < α < 1, 1 < β < ∞; the error names the
    /// first that is not.
    [[nodiscard]] ConfigStatus check() const noexcept {
      constexpr const char* c = "FixedTimeSMC";
      return config::first_error(
          config::positive(c, "k1", k1), config::positive(c, "k2", k2),
          config::non_negative(c, "k3", k3),
          config::each_channel<V>([this](int i) {
            const scalar_type a = channel(alpha, i);
            return config::require(a > scalar_type{0} && a < scalar_type{1}, c, "alpha",
                                   static_cast<double>(a), "in (0, 1)");
          }),
          config::each_channel<V>([this](int i) {
            const scalar_type b = channel(beta, i);
            return config::require(b > scalar_type{1} && std::isfinite(b), c, "beta",
                                   static_cast<double>(b), "finite and > 1");
          }));
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// Stateless: the state is empty.
  using State = NoState;

  /// From the Gains aggregate; the same preconditions.
  explicit FixedTimeSMC(const Gains& g) : g_(g) { enforce(g_.check()); }
  /// Preconditions as in `Gains::check` (else std::invalid_argument naming the parameter).
  FixedTimeSMC(Gain<V> k1, Gain<V> k2, Gain<V> k3, Gain<V> alpha,
               Gain<V> beta)
      : g_{k1, k2, k3, alpha, beta} {
    enforce(g_.check());
  }
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(Gain<V> k1, Gain<V> k2, Gain<V> k3,
                                          Gain<V> alpha, Gain<V> beta) noexcept {
    return Gains{k1, k2, k3, alpha, beta}.check();
  }

  /// u_k = −k1·⌊σ_k⌉^α − k2·⌊σ_k⌉^β − k3·sign(σ_k), channel by channel.
  [[nodiscard]] V output(const Sample<V>& s) const noexcept {
    const Gains& g = g_;
    const V& sigma = s.sigma;
    return generate_channels<V>([&g, &sigma](int i) noexcept {
      const scalar_type x = channel(sigma, i);
      return -channel(g.k1, i) * sig(x, channel(g.alpha, i)) -
             channel(g.k2, i) * sig(x, channel(g.beta, i)) - channel(g.k3, i) * sign(x);
    });
  }
  /// Stateless: nothing to advance.
  void advance(const Sample<V>&, const V&) noexcept {}
  /// Stateless: nothing to reset.
  void reset() noexcept {}

  /// T_max = 1/(k1(1 − α)) + 1/(k2(β − 1)) [s], Polyakov 2012, Lemma 1: σ = 0 from every
  /// σ(0) within it (continuous time, |f| ≤ k3). For per-channel gains, the worst (largest)
  /// channel's.
  [[nodiscard]] scalar_type settling_time_bound() const noexcept {
    return worst_channel([this](int i) noexcept { return settling_time_bound(i); });
  }
  /// T_max of channel i, from channel i's gains.
  [[nodiscard]] scalar_type settling_time_bound(int i) const noexcept {
    return scalar_type{1} / (channel(g_.k1, i) * (scalar_type{1} - channel(g_.alpha, i))) +
           scalar_type{1} / (channel(g_.k2, i) * (channel(g_.beta, i) - scalar_type{1}));
  }
  /// π·μ/(2√(k1k2)) [s] when α = 1 − 1/μ and β = 1 + 1/μ (α + β = 2 to within 1e−6 relative),
  /// the exact supremum of the settling time over σ(0) (k3 = 0, f = 0; Parsegov, Polyakov &
  /// Shcherbakov 2012); NaN for other exponents.
  /// For per-channel gains, the worst (largest) channel's, NaN when any channel's is.
  [[nodiscard]] scalar_type symmetric_settling_time_bound() const noexcept {
    return worst_channel([this](int i) noexcept { return symmetric_settling_time_bound(i); });
  }
  /// The same for channel i, from channel i's gains.
  [[nodiscard]] scalar_type symmetric_settling_time_bound(int i) const noexcept {
    const scalar_type alpha = channel(g_.alpha, i);
    const scalar_type beta = channel(g_.beta, i);
    const scalar_type mu = scalar_type{1} / (beta - scalar_type{1});
    const bool symmetric =
        std::fabs(alpha + beta - scalar_type{2}) <= scalar_type(1e-6) * scalar_type{2};
    const scalar_type pi = scalar_type(3.14159265358979323846);
    const scalar_type k1k2 = channel(g_.k1, i) * channel(g_.k2, i);
    return symmetric ? pi * mu / (scalar_type{2} * std::sqrt(k1k2))
                     : std::numeric_limits<scalar_type>::quiet_NaN();
  }
  /// (2/(k2·T))^{1/(β−1)}: beyond this |σ| the β term alone makes the explicit sampled map
  /// σ ↦ σ − T·k2·⌊σ⌉^β grow (|σ_{k+1}| > |σ_k|), so from |σ0| above it the sampled loop at
  /// period T diverges; below (1/(k2·T))^{1/(β−1)} the β term does not overshoot 0.
  /// For per-channel gains, the worst (smallest) channel's.
  [[nodiscard]] scalar_type sampled_escape_radius(scalar_type T) const noexcept {
    scalar_type worst = sampled_escape_radius(T, 0);
    for (int i = 1; i < channels_of<V>; ++i) {
      const scalar_type r = sampled_escape_radius(T, i);
      worst = r < worst ? r : worst;
    }
    return worst;
  }
  /// The escape radius of channel i, from channel i's gains.
  [[nodiscard]] scalar_type sampled_escape_radius(scalar_type T, int i) const noexcept {
    return std::pow(scalar_type{2} / (channel(g_.k2, i) * T),
                    scalar_type{1} / (channel(g_.beta, i) - scalar_type{1}));
  }

  /// The gains now.
  [[nodiscard]] Gains gains() const noexcept { return g_; }
  /// Replaces the gains when `g.check()` passes and returns its status; otherwise changes
  /// nothing.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) g_ = g;
    return status;
  }
  /// The empty state.
  [[nodiscard]] State state() const noexcept { return {}; }
  /// Nothing to restore.
  void set_state(const State&) noexcept {}

 private:
  /// The largest bound(i) over the channels, NaN when any is NaN (bound(0) for a scalar).
  template <class F>
  [[nodiscard]] static scalar_type worst_channel(F&& bound) noexcept {
    scalar_type worst = bound(0);
    for (int i = 1; i < channels_of<V>; ++i) {
      const scalar_type b = bound(i);
      worst = (std::isnan(b) || b > worst) ? b : worst;
    }
    return worst;
  }

  Gains g_;
};

/// Deduces the scalar type from the gains.
template <std::floating_point S>
FixedTimeSMC(S, S, S, S, S) -> FixedTimeSMC<S>;

}  // namespace hosm
