#pragma once
/// @file
/// The state of a component without continuous dynamics of its own (an ideal actuator, a
/// static controller, the `State` of a stateless control law): the zero-dimensional vector
/// space.
/// Equations: `docs/equations.md#integrators`.

#include <concepts>

namespace hosm {

/// The state of a system without continuous dynamics of its own (an ideal actuator; the
/// `State` of a stateless law such as Linear or DiscreteLQR, for state()/set_state()).
/// A zero-dimensional vector space: every operation is a no-op.
struct NoState {
  friend constexpr NoState operator+(NoState, NoState) noexcept { return {}; }
  template <std::floating_point S>
  friend constexpr NoState operator*(S, NoState) noexcept {
    return {};
  }
  friend constexpr bool operator==(NoState, NoState) noexcept { return true; }
};

}  // namespace hosm
