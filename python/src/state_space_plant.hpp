#pragma once
/// @file
/// A single-input single-output linear state-space plant for the Python loops:
/// dx/dt = A·x + B·(u_act + f(σ, t)), σ = C·x, with a matched disturbance f from
/// hosm::paper::DisturbanceFamily. The state has at most `max_states` entries and lives in
/// fixed storage (Eigen's MaxRows), so a loop step allocates nothing.
///
/// With n = 1, A = 0, B = 1, C = 1 it is the paper's plant (1), dσ/dt = f(σ, t) + u_act,
/// to the last bit (python/tests/test_loops.py). D (direct feedthrough) must be zero: the
/// sampled-data loop reads σ_k before it computes u_k (sim/sampled_data_loop.hpp).

#include "hosm/core/config_error.hpp"
#include "hosm/paper/batch.hpp"

#include <Eigen/Core>

#include <cmath>

namespace hosm::python {

class StateSpacePlant {
 public:
  static constexpr int max_states = 16;
  using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, max_states, 1>;
  using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, max_states,
                            max_states>;
  using scalar_type = double;
  using state_type = Vec;
  using input_type = double;
  using output_type = double;

  StateSpacePlant(Mat A, Vec B, Vec C, Vec x0, paper::DisturbanceFamily f)
      : A_(std::move(A)), B_(std::move(B)), C_(std::move(C)), x0_(std::move(x0)), f_(f) {
    enforce(check(A_, B_, C_, x0_, f_));
  }

  [[nodiscard]] static ConfigStatus check(const Mat& A, const Vec& B, const Vec& C, const Vec& x0,
                                          const paper::DisturbanceFamily& f) noexcept {
    const auto all_finite = [](const auto& m) { return m.allFinite(); };
    return config::first_error(
        config::require(all_finite(A), "StateSpacePlant", "A", 0.0, "finite"),
        config::require(all_finite(B), "StateSpacePlant", "B", 0.0, "finite"),
        config::require(all_finite(C), "StateSpacePlant", "C", 0.0, "finite"),
        config::require(all_finite(x0), "StateSpacePlant", "x0", 0.0, "finite"), f.check());
  }

  [[nodiscard]] int states() const noexcept { return static_cast<int>(x0_.size()); }
  [[nodiscard]] Vec initial_state() const noexcept { return x0_; }
  [[nodiscard]] Vec derivative(double t, const Vec& x, double u_act) const noexcept {
    return Vec(A_.lazyProduct(x) + B_ * (f_(output(t, x), t) + u_act));
  }
  [[nodiscard]] double output(double, const Vec& x) const noexcept { return C_.dot(x); }
  /// f(σ, t), the matched disturbance (what the paper's observer estimates).
  [[nodiscard]] double disturbance(double t, double sigma) const noexcept { return f_(sigma, t); }

  [[nodiscard]] const Mat& A() const noexcept { return A_; }
  [[nodiscard]] const Vec& B() const noexcept { return B_; }
  [[nodiscard]] const Vec& C() const noexcept { return C_; }
  [[nodiscard]] const Vec& x0() const noexcept { return x0_; }

 private:
  Mat A_;
  Vec B_;
  Vec C_;
  Vec x0_;
  paper::DisturbanceFamily f_;
};

}  // namespace hosm::python
