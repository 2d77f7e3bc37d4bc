#pragma once
/// @file
/// The continuous twisting algorithm (Torres-González, Fridman & Moreno 2015), with dσ/dt from
/// a robust exact differentiator.
/// Equations: `docs/equations.md#continuous-twisting`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/integral_clamp.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"
#include "hosm/core/tuning.hpp"
#include "hosm/differentiators/levant_differentiator.hpp"

#include <cmath>
#include <concepts>
#include <utility>

namespace hosm {

/// The continuous twisting algorithm (V. Torres-González, L. Fridman, J. A. Moreno,
/// "Continuous twisting algorithm", 54th IEEE CDC, 2015; Lyapunov design in Torres-González,
/// Sanchez, Fridman & Moreno, Automatica 80, 2017), for x1 = σ of relative degree two,
/// d²σ/dt² = u + Δ(t) with |dΔ/dt| ≤ L:
///     u = −k1·⌊σ⌉^⅓ − k2·⌊dσ/dt⌉^½ + η,   dη/dt = −k3·sign(σ) − k4·sign(dσ/dt).
/// A continuous control that reaches σ = dσ/dt = 0 in finite time and η → −Δ (a third-order
/// sliding mode, so under sampling σ = O(T³) with exact dσ/dt). Gains scale with L as
/// k1 = c1·L^⅔, k2 = c2·L^½, k3 = c3·L, k4 = c4·L; `for_lipschitz(L)` uses
/// (c1, c2, c3, c4) = (25, 15, 2.3, 1.1), the set used in the CTA literature's examples
/// (k3 > k4 is required). Note: the search available to this library did not give the paper's
/// text, so these constants are as recalled from it and are validated here by simulation only
/// (tests/controllers/test_continuous_twisting.cpp), not against the published stability region.
///
/// Discrete form (forward Euler at T): u_k = −k1·⌊σ_k⌉^⅓ − k2·⌊ŝ_k⌉^½ + η_k,
/// η_{k+1} = clamp(η_k − T·(k3·sign σ_k + k4·sign ŝ_k)), ŝ_k the `Diff` estimate of dσ/dt at t_k
/// (prior state), then `advance` feeds σ_k to the differentiator. For the relative-degree-one
/// plant dσ/dt = f + u, use `Integrated<ContinuousTwisting<…>>` (Δ = df/dt, L ≥ sup|d²f/dt²|).
/// Channel i with its own k1 … k4 (each one per channel, or one for all).
/// Preconditions: k1, k2 > 0, k3 > k4 > 0 (on every channel). Models ControlLaw.
template <Signal V, DerivativeEstimator Diff = LevantDifferentiator<V, 1>,
          class Clamp = NoIntegralClamp>
  requires std::same_as<typename Diff::signal_type, V>
class ContinuousTwisting {
 public:
  /// The signal type: a scalar or a fixed-size Eigen vector, one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// The estimator of dσ/dt (a DerivativeEstimator).
  using differentiator_type = Diff;

  /// The gains (k1, k2, k3, k4).
  struct Gains {
    /// Gain on sig(σ)^⅓: one per channel, or one for all.
    Gain<V> k1;
    /// Gain on sig(dσ/dt)^½: one per channel, or one for all.
    Gain<V> k2;
    /// Gain on sign(σ) in dη/dt (k3 > k4): one per channel, or one for all.
    Gain<V> k3;
    /// Gain on sign(dσ/dt) in dη/dt: one per channel, or one for all.
    Gain<V> k4;
    /// k1, k2, k4 finite and > 0, k3 finite and > k4 (channel by channel); the error names the
    /// first that is not.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::first_error(
          config::positive("ContinuousTwisting", "k1", k1),
          config::positive("ContinuousTwisting", "k2", k2),
          config::positive("ContinuousTwisting", "k4", k4),
          config::finite("ContinuousTwisting", "k3", k3),
          config::each_channel<V>([this](int i) {
            return config::require(channel(k3, i) > channel(k4, i), "ContinuousTwisting", "k3",
                                   static_cast<double>(channel(k3, i)), "> k4");
          }));
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The state: η and the differentiator's (`Diff::State`; state() and set_state() need one).
  struct State {
    /// η, the integral term.
    V integral;
    /// The differentiator's estimates and monitor.
    typename Diff::State differentiator;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// (k1, k2, k3, k4) = (25·L^⅔, 15·L^½, 2.3·L, 1.1·L) for the bound L on |dΔ/dt| (one per
  /// channel, or one for all: channel i's gains from channel i's L).
  [[nodiscard]] static Gains for_lipschitz(Gain<V> L) noexcept {
    const auto gain = [&L](auto f) noexcept -> Gain<V> {
      if constexpr (std::floating_point<V>) {
        return f(L);
      } else {
        return generate_channels<V>([&](int i) noexcept { return f(L[i]); });
      }
    };
    using S = scalar_type;
    return {gain([](S l) noexcept { return S(25) * std::cbrt(l * l); }),
            gain([](S l) noexcept { return S(15) * std::sqrt(l); }),
            gain([](S l) noexcept { return S(2.3) * l; }),
            gain([](S l) noexcept { return S(1.1) * l; })};
  }

  /// Preconditions k1, k2 > 0, k3 > k4 > 0 (else std::invalid_argument); `clamp` limits η.
  ContinuousTwisting(Gains gains, Diff differentiator, Clamp clamp = Clamp{})
      : g_(gains), diff_(std::move(differentiator)), clamp_(clamp) {
    enforce(check(gains, clamp));
  }
  /// The gain check the constructor enforces, without throwing.
  [[nodiscard]] static ConfigStatus check(const Gains& g, const Clamp& clamp = Clamp{}) noexcept {
    return config::first_error(g.check(), clamp.check());
  }
  /// The constructor's argument list check, for `try_make<ContinuousTwisting>(...)`.
  [[nodiscard]] static ConfigStatus check(const Gains& g, const Diff&,
                                          const Clamp& clamp = Clamp{}) noexcept {
    return check(g, clamp);
  }

  /// u_k = −k1·sig(σ_k)^⅓ − k2·sig(ŝ_k)^½ + η_k, ŝ_k the differentiator's prior estimate.
  [[nodiscard]] V output(const Sample<V>& s) const noexcept {
    const V sd = V(diff_.derivative(1));
    const V& sigma = s.sigma;
    return generate_channels<V>([this, &sigma, &sd](int i) noexcept {
      return -channel(g_.k1, i) * sig_third(channel(sigma, i)) -
             channel(g_.k2, i) * sig_half(channel(sd, i)) + channel(eta_, i);
    });
  }
  /// η_{k+1} = η_k − T·(k3·sign σ_k + k4·sign ŝ_k); feeds σ_k to the differentiator.
  void advance(const Sample<V>& s, const V&) noexcept {
    const V sd = V(diff_.derivative(1));
    const V& sigma = s.sigma;
    const scalar_type T = s.period;
    eta_ = clamp_(generate_channels<V>([this, &sigma, &sd, T](int i) noexcept {
      return channel(eta_, i) - T * (channel(g_.k3, i) * sign(channel(sigma, i)) +
                                     channel(g_.k4, i) * sign(channel(sd, i)));
    }));
    diff_.advance(s.sigma, s.period);
  }
  /// Resets the differentiator; η = 0.
  void reset() noexcept {
    diff_.reset();
    eta_ = zero_signal<V>();
  }

  /// η, the discontinuous integral term (→ −Δ in the sliding mode).
  [[nodiscard]] const V& integral() const noexcept { return eta_; }
  /// The estimate of dσ/dt at the current sample.
  [[nodiscard]] V sigma_dot() const noexcept { return V(diff_.derivative(1)); }
  /// The gains now.
  [[nodiscard]] Gains gains() const noexcept { return g_; }
  /// Replaces the gains when `g.check()` passes and returns its status; otherwise changes
  /// nothing. η and the differentiator's state are kept.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) g_ = g;
    return status;
  }
  /// A snapshot of the state.
  [[nodiscard]] State state() const noexcept
    requires Restorable<Diff>
  {
    return {eta_, diff_.state()};
  }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept
    requires Restorable<Diff>
  {
    eta_ = s.integral;
    diff_.set_state(s.differentiator);
  }
  /// The differentiator.
  [[nodiscard]] const Diff& differentiator() const noexcept { return diff_; }

 private:
  Gains g_;
  Diff diff_;
  Clamp clamp_;
  V eta_ = zero_signal<V>();
};

}  // namespace hosm
