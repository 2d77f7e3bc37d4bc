#pragma once
/// @file
/// References for tracking: y_ref(t) and its derivatives, as a sliding surface needs them
/// (e = y − y_ref, σ built from e, ė, …, e^(r−1); LinearSurface).
/// Equations: `docs/equations.md#tracking-reference`.

#include <array>
#include <cmath>
#include <concepts>

namespace hosm {

/// A reference: `r.template derivatives<N>(t)` is {y_ref(t), ẏ_ref(t), …, y_ref^(N−1)(t)}.
template <class Ref, class S, int N>
concept Reference = std::floating_point<S> && requires(const Ref& r, S t) {
  { r.template derivatives<N>(t) } -> std::same_as<std::array<S, N>>;
};

/// y_ref = value, every derivative 0 (regulation to a set point).
template <std::floating_point S>
struct ConstantReference {
  /// The set point y_ref.
  S value{0};
  /// {value, 0, …, 0}: y_ref and its first N − 1 derivatives at any t.
  template <int N>
  [[nodiscard]] std::array<S, N> derivatives(S) const noexcept {
    std::array<S, N> d{};
    d[0] = value;
    return d;
  }
};

/// y_ref = offset + amplitude·sin(ω·t + phase); y_ref^(j) = amplitude·ω^j·sin(ω·t + phase + j·π/2).
template <std::floating_point S>
struct SineReference {
  /// Amplitude A of the sine.
  S amplitude{1};
  /// Angular frequency ω [rad/s].
  S omega{1};
  /// Phase φ [rad].
  S phase{0};
  /// Constant offset added to y_ref (not to its derivatives).
  S offset{0};
  /// {y_ref(t), ẏ_ref(t), …, y_ref^(N−1)(t)} at time t [s].
  template <int N>
  [[nodiscard]] std::array<S, N> derivatives(S t) const noexcept {
    const S s = std::sin(omega * t + phase);
    const S c = std::cos(omega * t + phase);
    const S cycle[4] = {s, c, -s, -c};
    std::array<S, N> d{};
    S scale = amplitude;
    for (int j = 0; j < N; ++j) {
      d[static_cast<std::size_t>(j)] = scale * cycle[j % 4];
      scale *= omega;
    }
    d[0] += offset;
    return d;
  }
};

}  // namespace hosm
