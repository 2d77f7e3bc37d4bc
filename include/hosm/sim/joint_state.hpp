#pragma once
/// @file
/// The continuous state that the sub-step integrator advances: plant and actuator together.
/// Equations: `docs/equations.md#integrators`.

#include "hosm/core/concepts.hpp"

#include <concepts>

namespace hosm {

/// The state of a system without continuous dynamics of its own (an ideal actuator).
/// A zero-dimensional vector space: every operation is a no-op.
struct NoState {
  friend constexpr NoState operator+(NoState, NoState) noexcept { return {}; }
  template <std::floating_point S>
  friend constexpr NoState operator*(S, NoState) noexcept {
    return {};
  }
  friend constexpr bool operator==(NoState, NoState) noexcept { return true; }
};

/// Plant state and actuator state, integrated jointly on each sub-step.
template <class XP, class XA>
struct JointState {
  /// The plant's state.
  XP plant;
  /// The actuator's state.
  XA actuator;

  friend JointState operator+(const JointState& a, const JointState& b) {
    return {XP(a.plant + b.plant), XA(a.actuator + b.actuator)};
  }
  template <std::floating_point S>
  friend JointState operator*(S h, const JointState& a) {
    return {XP(h * a.plant), XA(h * a.actuator)};
  }
};

}  // namespace hosm
