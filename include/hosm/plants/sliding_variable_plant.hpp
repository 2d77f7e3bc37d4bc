#pragma once
/// @file
/// The paper's plant, eq. (1): the dynamics of one sliding variable, dσ/dt = f(σ, t) + u_act.
/// Equations: `docs/equations.md#eq-1`, `docs/equations.md#disturbance`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/signal.hpp"

#include <cmath>
#include <concepts>
#include <utility>

namespace hosm {

/// The disturbance of every simulation in the paper (Section II, `docs/equations.md#disturbance`):
/// f(σ, t) = exp(σ) − 1 + sin t, channel by channel. [choice] "eσ –1" read as e^σ − 1,
/// which vanishes at σ = 0. |df/dt| = |e^σ·dσ/dt + cos t|, about 1 near σ = 0.
struct PaperDisturbance {
  /// e^σ − 1 + sin t, channel by channel.
  template <Signal V>
  [[nodiscard]] V operator()(const V& sigma, scalar_of<V> t) const noexcept {
    const scalar_of<V> s = std::sin(t);
    return map_channels(sigma, [s](auto x) noexcept { return std::exp(x) - decltype(x){1} + s; });
  }
};

/// No disturbance, f = 0 (the setting of the Theorem, Section V).
struct ZeroDisturbance {
  /// 0.
  template <Signal V>
  [[nodiscard]] V operator()(const V&, scalar_of<V>) const noexcept {
    return zero_signal<V>();
  }
};

/// dσ/dt = f(σ, t) + u_act (eq. 1), with σ measured exactly. `Disturbance` is any callable
/// `f(const V& sigma, S t) -> V`. σ(0) is a parameter (the paper's scenarios use σ(0) = 1).
/// Models Plant.
template <Signal V, class Disturbance = PaperDisturbance>
class SlidingVariablePlant {
 public:
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// σ, the plant's state.
  using state_type = V;
  /// u_act.
  using input_type = V;
  /// σ, measured exactly.
  using output_type = V;

  /// Precondition: every channel of sigma0 finite (else std::invalid_argument).
  explicit SlidingVariablePlant(V sigma0 = constant_signal<V>(scalar_type{1}),
                                Disturbance f = Disturbance{})
      : sigma0_(sigma0), f_(std::move(f)) {
    enforce(check(sigma0));
  }

  /// The check of σ(0) (every channel finite) the constructor enforces, without throwing.
  [[nodiscard]] static ConfigStatus check(const V& sigma0, const Disturbance& = {}) noexcept {
    for (int i = 0; i < channels_of<V>; ++i) {
      const ConfigStatus s = config::finite("SlidingVariablePlant", "sigma0", channel(sigma0, i));
      if (!s.ok()) return s;
    }
    return config::ok;
  }

  /// σ(0).
  [[nodiscard]] V initial_state() const noexcept { return sigma0_; }
  /// dσ/dt = f(σ, t) + u_act (eq. 1).
  [[nodiscard]] V derivative(scalar_type t, const V& sigma, const V& u_act) const noexcept {
    return V(f_(sigma, t) + u_act);
  }
  /// σ: the state is measured exactly.
  [[nodiscard]] V output(scalar_type, const V& sigma) const noexcept { return sigma; }

  /// f(σ, t), the "equivalent control" term the observer estimates.
  [[nodiscard]] V disturbance(scalar_type t, const V& sigma) const noexcept { return f_(sigma, t); }

 private:
  V sigma0_;
  Disturbance f_;
};

/// σ(0) given: the paper's disturbance.
template <std::floating_point S>
SlidingVariablePlant(S) -> SlidingVariablePlant<S, PaperDisturbance>;
/// σ(0) and a disturbance callable given.
template <std::floating_point S, class F>
SlidingVariablePlant(S, F) -> SlidingVariablePlant<S, F>;

}  // namespace hosm
