#pragma once
/// @file
/// Boundary-layer first-order sliding-mode control: the classical chattering fixes that the
/// paper's introduction cites, u = −ρ·sat(σ/ε) (Slotine & Li 1991 §7.3; Utkin, Guldner & Shi
/// 1999, the paper's refs. [1, 5]) and u = −ρ·σ/(|σ| + ε) (the sigmoid of Edwards & Spurgeon
/// 1998, the paper's ref. [6]).
/// Equations: `docs/equations.md#boundary-layer`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/no_state.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"

#include <cmath>
#include <concepts>

namespace hosm {

/// Shape sat(σ/ε) = max(−1, min(1, σ/ε)): linear with slope 1/ε inside the layer |σ| ≤ ε,
/// ±1 outside (Slotine & Li 1991).
struct SaturationLayer {
  /// The shape's name in CSV files and tables.
  static constexpr const char* name = "saturation";
  /// sat(σ/ε).
  template <std::floating_point S>
  [[nodiscard]] static S shape(S sigma, S epsilon) noexcept {
    const S x = sigma / epsilon;
    return x > S{1} ? S{1} : (x < S{-1} ? S{-1} : x);
  }
};

/// Shape σ/(|σ| + ε): smooth except at nothing, → ±1 as |σ| → ∞, slope 1/ε at 0
/// (Edwards & Spurgeon 1998).
struct SigmoidLayer {
  /// The shape's name in CSV files and tables.
  static constexpr const char* name = "sigmoid";
  /// σ/(|σ| + ε).
  template <std::floating_point S>
  [[nodiscard]] static S shape(S sigma, S epsilon) noexcept {
    return sigma / (std::fabs(sigma) + epsilon);
  }
};

/// u = −ρ·Shape(σ, ε), channel by channel: the discontinuous first-order law −ρ·sign(σ)
/// with the sign replaced by a continuous approximation of layer width ε [units of σ].
/// Trades exact sliding for convergence into the layer: for dσ/dt = f + u with |f| ≤ F < ρ, σ
/// enters |σ| ≤ ε in finite time and settles where ρ·Shape(σ, ε) balances f, i.e.
/// |σ| ≲ ε·F/ρ (SaturationLayer) or ε·F/(ρ − F) (SigmoidLayer). Inside the layer the law is the linear
/// gain ρ/ε, so a sampled loop needs ρ·T/ε < 2 (forward-Euler stability of dσ/dt = −(ρ/ε)σ)
/// to avoid a sampling-rate oscillation. Channel i with its own ρ_i, ε_i (each one per
/// channel, or one for all). Stateless.
/// Preconditions: ρ > 0, ε > 0. Models ControlLaw.
template <Signal V, class Shape = SaturationLayer>
class BoundaryLayer {
 public:
  /// The signal type: a scalar or a fixed-size Eigen vector, one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// The continuous replacement of sign (SaturationLayer or SigmoidLayer).
  using shape_type = Shape;

  /// The gain ρ and the layer half-width ε, for `gains()` / `set_gains()`.
  struct Gains {
    /// ρ > 0 (units of u): one per channel, or one for all.
    Gain<V> rho;
    /// ε > 0 (units of σ): one per channel, or one for all.
    Gain<V> epsilon;
    /// ρ, ε finite and > 0; the error names the first that is not.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::first_error(config::positive("BoundaryLayer", "rho", rho),
                                 config::positive("BoundaryLayer", "epsilon", epsilon));
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// Stateless: the state is empty.
  using State = NoState;

  /// From the Gains aggregate; the same preconditions.
  explicit BoundaryLayer(const Gains& g) : BoundaryLayer(g.rho, g.epsilon) {}
  /// Preconditions ρ, ε > 0 (else std::invalid_argument).
  BoundaryLayer(Gain<V> rho, Gain<V> epsilon) : rho_(rho), epsilon_(epsilon) {
    enforce(check(rho, epsilon));
  }
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(Gain<V> rho, Gain<V> epsilon) noexcept {
    return Gains{rho, epsilon}.check();
  }

  /// u_k = −ρ·Shape(σ_k, ε), channel by channel.
  [[nodiscard]] V output(const Sample<V>& s) const noexcept {
    const V& sigma = s.sigma;
    return generate_channels<V>([this, &sigma](int i) noexcept {
      return -channel(rho_, i) * Shape::shape(channel(sigma, i), channel(epsilon_, i));
    });
  }
  /// Stateless: nothing to advance.
  void advance(const Sample<V>&, const V&) noexcept {}
  /// Stateless: nothing to reset.
  void reset() noexcept {}

  /// ρ, the gain (units of u; one per channel for a vector law).
  [[nodiscard]] Gain<V> rho() const noexcept { return rho_; }
  /// ε, the layer half-width (units of σ; one per channel for a vector law).
  [[nodiscard]] Gain<V> epsilon() const noexcept { return epsilon_; }

  /// The gains now.
  [[nodiscard]] Gains gains() const noexcept { return {rho_, epsilon_}; }
  /// Replaces ρ and ε when `g.check()` passes and returns its status; otherwise changes nothing.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) {
      rho_ = g.rho;
      epsilon_ = g.epsilon;
    }
    return status;
  }
  /// Stateless: the snapshot is empty.
  [[nodiscard]] State state() const noexcept { return {}; }
  /// Stateless: nothing to put back.
  void set_state(const State&) noexcept {}

 private:
  Gain<V> rho_;
  Gain<V> epsilon_;
};

/// Deduces the scalar type from the gains (saturation shape).
template <std::floating_point S>
BoundaryLayer(S, S) -> BoundaryLayer<S>;

}  // namespace hosm
