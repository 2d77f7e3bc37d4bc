#pragma once
/// @file
/// The continuous first-order sliding-mode law of eq. (4): u = −ρ·sig(σ)^½.
/// Equations: docs/equations.md#eq-4.

#include "hosm/core/config_error.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"

#include <concepts>

namespace hosm {

/// u = −ρ·|σ|^½·sign(σ) (eq. 4). With an unknown disturbance |f| ≤ L it only reaches a
/// boundary layer |σ| ≲ (L/ρ)², whatever T. Stateless. Precondition: ρ > 0. Models ControlLaw.
template <Signal V>
class ContinuousFirstOrder {
 public:
  using signal_type = V;
  using scalar_type = scalar_of<V>;

  explicit ContinuousFirstOrder(scalar_type rho) : rho_(rho) { enforce(check(rho)); }
  [[nodiscard]] static ConfigStatus check(scalar_type rho) noexcept {
    return config::positive("ContinuousFirstOrder", "rho", rho);
  }

  [[nodiscard]] V output(const Sample<V>& s) const noexcept {
    return V(-rho_ * sig_half(s.sigma));
  }
  void advance(const Sample<V>&, const V&) noexcept {}
  void reset() noexcept {}

  [[nodiscard]] scalar_type rho() const noexcept { return rho_; }

 private:
  scalar_type rho_;
};

template <std::floating_point S>
ContinuousFirstOrder(S) -> ContinuousFirstOrder<S>;

}  // namespace hosm
