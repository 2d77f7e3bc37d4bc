#pragma once
/// @file
/// Actuator saturation, applied between a controller's output and its advance, so that every
/// state of the controller (the disturbance observer's σ̂, the integrals) is advanced with the
/// control that really reached the plant.
/// Equations: docs/equations.md#anti-windup.

#include "hosm/core/concepts.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/signal.hpp"

#include <concepts>
#include <cstdint>
#include <utility>

namespace hosm {

/// u_sat = clamp(u, −limit, limit), channel by channel: an actuator that cannot deliver more
/// than `limit` (same units as u). A NaN channel stays NaN (SampledController's fault policy
/// then rejects it). Precondition: limit finite and > 0.
template <std::floating_point S>
class Saturation {
 public:
  using scalar_type = S;

  explicit Saturation(S limit) : limit_(limit) { enforce(check(limit)); }
  [[nodiscard]] static ConfigStatus check(S limit) noexcept {
    return config::positive("Saturation", "limit", limit);
  }

  template <Signal V>
  [[nodiscard]] V operator()(const V& u) const noexcept {
    const auto l = static_cast<scalar_of<V>>(limit_);
    return clamp_channels(u, -l, l);
  }

  [[nodiscard]] S limit() const noexcept { return limit_; }

 private:
  S limit_;
};

template <std::floating_point S>
Saturation(S) -> Saturation<S>;

/// A controller whose control is saturated: `output(σ)` returns sat(c.output(σ)) and
/// `advance(σ, u_applied)` advances c with sat(u_applied), so a loop that applies the output
/// as it is (SampledDataLoop) drives a saturating actuator and the controller's observer and
/// integrals see the saturated control. Pair it with an IntegralClamp on the integrating
/// terms against windup (see tests/reliability/test_anti_windup.cpp). Models Controller.
template <Controller C>
class Saturated {
 public:
  using controller_type = C;
  using scalar_type = typename C::scalar_type;
  using signal_type = typename C::signal_type;

  Saturated(C controller, Saturation<scalar_type> saturation)
      : controller_(std::move(controller)), saturation_(saturation) {}
  /// For try_make: both parts were validated when they were built.
  [[nodiscard]] static ConfigStatus check(const C&, const Saturation<scalar_type>&) noexcept {
    return config::ok;
  }

  [[nodiscard]] signal_type output(const signal_type& sigma) {
    return saturation_(controller_.output(sigma));
  }
  void advance(const signal_type& sigma, const signal_type& u_applied) {
    controller_.advance(sigma, saturation_(u_applied));
  }
  void reset() { controller_.reset(); }

  [[nodiscard]] scalar_type sample_period() const noexcept { return controller_.sample_period(); }
  [[nodiscard]] std::int64_t sample_index() const noexcept { return controller_.sample_index(); }

  /// The wrapped controller, read-only (its law, states and fault counters).
  [[nodiscard]] const C& controller() const noexcept { return controller_; }
  [[nodiscard]] const Saturation<scalar_type>& saturation() const noexcept { return saturation_; }

 private:
  C controller_;
  Saturation<scalar_type> saturation_;
};

template <class C, class S>
Saturated(C, Saturation<S>) -> Saturated<C>;

/// `saturated(controller, limit)`: the controller with |u| ≤ limit on every channel.
template <Controller C>
[[nodiscard]] Saturated<C> saturated(C controller, typename C::scalar_type limit) {
  return Saturated<C>(std::move(controller), Saturation<typename C::scalar_type>(limit));
}

}  // namespace hosm
