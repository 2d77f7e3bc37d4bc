#pragma once
/// @file
/// Unmodeled actuator dynamics: a cascade of first-order lags, u_act(s) = u(s) / (μ·s + 1)^n.
/// With n = 2 and μ = 0.001 s this is the paper's eq. (17) (Figs. 4–5 and 8–9).
/// Equations: `docs/equations.md#eq-17`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/signal.hpp"

#include <array>
#include <cstddef>

namespace hosm {

/// The n lag outputs of a LagCascade, x_0 (first lag) … x_{n−1} (u_act). A vector space.
template <Signal V, std::size_t N>
struct LagStates {
  /// x[0] … x[N−1]: the outputs of the lags in series.
  std::array<V, N> x{};

  friend LagStates operator+(const LagStates& a, const LagStates& b) {
    LagStates r;
    for (std::size_t i = 0; i < N; ++i) r.x[i] = a.x[i] + b.x[i];
    return r;
  }
  friend LagStates operator*(scalar_of<V> h, const LagStates& a) {
    LagStates r;
    for (std::size_t i = 0; i < N; ++i) r.x[i] = h * a.x[i];
    return r;
  }
};

/// n identical first-order lags in series, time constant μ [s], placed after the zero-order
/// hold: μ·dx_0/dt = u_held − x_0, μ·dx_i/dt = x_{i−1} − x_i, u_act = x_{n−1}.
/// Every lag starts at 0 (`docs/equations.md#initial-conditions`). Models Actuator.
template <Signal V, std::size_t N>
class LagCascade {
  static_assert(N >= 1, "hosm::LagCascade needs at least one lag");

 public:
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// The N lag outputs.
  using state_type = LagStates<V, N>;
  /// The held command u_held.
  using input_type = V;
  /// u_act, the last lag's output.
  using output_type = V;
  /// N, the number of lags.
  static constexpr std::size_t lags = N;

  /// Precondition: time_constant finite and > 0 (else std::invalid_argument).
  explicit LagCascade(scalar_type time_constant) : mu_(time_constant) {
    enforce(check(time_constant));
  }

  /// The check of time_constant (finite, > 0) that the constructor enforces, without throwing.
  [[nodiscard]] static ConfigStatus check(scalar_type time_constant) noexcept {
    return config::positive("LagCascade", "time_constant", time_constant);
  }

  /// μ [s].
  [[nodiscard]] scalar_type time_constant() const noexcept { return mu_; }

  /// Every lag at 0.
  [[nodiscard]] state_type initial_state() const noexcept {
    state_type s;
    s.x.fill(zero_signal<V>());
    return s;
  }

  /// μ·dx_0/dt = u_held − x_0, μ·dx_i/dt = x_{i−1} − x_i.
  [[nodiscard]] state_type derivative(scalar_type, const state_type& xa,
                                      const V& u_held) const noexcept {
    const scalar_type rate = scalar_type{1} / mu_;
    state_type d;
    d.x[0] = rate * V(u_held - xa.x[0]);
    for (std::size_t i = 1; i < N; ++i) d.x[i] = rate * V(xa.x[i - 1] - xa.x[i]);
    return d;
  }

  /// u_act = x_{N−1}.
  [[nodiscard]] V output(const state_type& xa, const V&) const noexcept { return xa.x[N - 1]; }

 private:
  scalar_type mu_;
};

/// The paper's actuator, eq. (17): u_act(s) = u(s) / (μ·s + 1)², μ = 0.001 s by default.
template <Signal V>
class SecondOrderLag : public LagCascade<V, 2> {
 public:
  /// Eq. (17): two lags of time constant μ (default 0.001 s).
  explicit SecondOrderLag(scalar_of<V> time_constant = scalar_of<V>(0.001))
      : LagCascade<V, 2>(time_constant) {}
};

}  // namespace hosm
