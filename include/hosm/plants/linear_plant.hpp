#pragma once
/// @file
/// A scalar linear plant dx/dt = a·x + b·u, whose zero-order-hold discretization is known in
/// closed form; the reference for the loop's hold and integrator tests.
/// Equations: the hold of `docs/equations.md#zoh`, checked against an exact solution.

#include "hosm/core/config_error.hpp"
#include "hosm/core/signal.hpp"

#include <cmath>

namespace hosm {

/// dx/dt = a·x + b·u_act, σ = x, channel by channel. Exact ZOH step:
/// x[k+1] = e^{aT}·x[k] + (e^{aT} − 1)/a · b·u[k]. Models Plant.
template <Signal V>
class LinearPlant {
 public:
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// x.
  using state_type = V;
  /// u_act.
  using input_type = V;
  /// σ = x.
  using output_type = V;

  /// Preconditions: a, b and every channel of x0 finite (else std::invalid_argument).
  LinearPlant(scalar_type a, scalar_type b, V x0) : a_(a), b_(b), x0_(x0) {
    enforce(check(a, b, x0));
  }

  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(scalar_type a, scalar_type b, const V& x0) noexcept {
    ConfigStatus s = config::first_error(config::finite("LinearPlant", "a", a),
                                         config::finite("LinearPlant", "b", b));
    for (int i = 0; s.ok() && i < channels_of<V>; ++i)
      s = config::finite("LinearPlant", "x0", channel(x0, i));
    return s;
  }

  /// x(0) = x0.
  [[nodiscard]] V initial_state() const noexcept { return x0_; }
  /// dx/dt = a·x + b·u.
  [[nodiscard]] V derivative(scalar_type, const V& x, const V& u) const noexcept {
    return V(a_ * x + b_ * u);
  }
  /// σ = x.
  [[nodiscard]] V output(scalar_type, const V& x) const noexcept { return x; }

  /// The exact zero-order-hold transition over one period T.
  [[nodiscard]] V exact_zoh_step(const V& x, const V& u, scalar_type T) const noexcept {
    const scalar_type e = std::exp(a_ * T);
    // expm1: (e^{aT} − 1)/a without cancellation when a·T is small.
    const scalar_type g = a_ == scalar_type{0} ? T : std::expm1(a_ * T) / a_;
    return V(e * x + (g * b_) * u);
  }

 private:
  scalar_type a_;
  scalar_type b_;
  V x0_;
};

}  // namespace hosm
