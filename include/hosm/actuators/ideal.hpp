#pragma once
/// @file
/// The ideal actuator: the held command is applied as it is (Figs. 1–3 and 6–7 of the paper).
/// Equations: docs/equations.md#eq-17 (the ideal actuator is the case without eq. 17).

#include "hosm/core/signal.hpp"
#include "hosm/sim/joint_state.hpp"

namespace hosm {

/// u_act = u_held, no dynamics. Models Actuator.
template <Signal V>
struct IdealActuator {
  using scalar_type = scalar_of<V>;
  using state_type = NoState;
  using input_type = V;
  using output_type = V;

  [[nodiscard]] constexpr state_type initial_state() const noexcept { return {}; }
  [[nodiscard]] constexpr state_type derivative(scalar_type, state_type,
                                                const V&) const noexcept {
    return {};
  }
  [[nodiscard]] constexpr V output(state_type, const V& u_held) const noexcept { return u_held; }
};

}  // namespace hosm
