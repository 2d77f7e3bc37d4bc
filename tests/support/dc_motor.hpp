#pragma once
// The DC motor of issue 12: J·θ'' = −b·θ' + τ + d(t), state (θ, ω = θ'), input τ, measured
// output the full state. Models hosm::Plant.
#include <Eigen/Core>

#include <cmath>
#include <concepts>

namespace hosm::test {

template <std::floating_point S>
struct DcMotor {
  using scalar_type = S;
  using state_type = Eigen::Matrix<S, 2, 1>;
  using input_type = S;
  using output_type = state_type;
  S inertia{1};   ///< J
  S friction{0};  ///< b

  /// The load disturbance d(t) = 0.5·sin 2t + 0.2.
  [[nodiscard]] static S disturbance(S t) noexcept { return S(0.5) * std::sin(S(2) * t) + S(0.2); }
  [[nodiscard]] state_type initial_state() const noexcept { return state_type::Zero(); }
  [[nodiscard]] state_type derivative(S t, const state_type& x, S tau) const noexcept {
    return state_type(x[1], (-friction * x[1] + tau + disturbance(t)) / inertia);
  }
  [[nodiscard]] output_type output(S, const state_type& x) const noexcept { return x; }
};

}  // namespace hosm::test
