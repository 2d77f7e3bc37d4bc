#pragma once
/// @file
/// The Routh–Hurwitz test of a monic polynomial, used where a configuration is accepted only
/// when a characteristic polynomial is Hurwitz: the coefficients of a LinearSurface and the
/// pole placement of the linear observers.
/// Infrastructure: no equation of the paper (Routh 1877; e.g. Ogata, Modern Control
/// Engineering, 5th ed., Section 5-6).

#include <array>
#include <cmath>
#include <cstddef>

namespace hosm {

/// The Routh array of s^M + a_1·s^(M−1) + … + a_M (`a[k − 1]` = a_k): 0 when every entry of
/// its first column is finite and > 0 (every root in the open left half-plane), otherwise the
/// index k = 1 … M of the first row (the row of s^(M−k)) whose first entry is not. Row 0 is
/// (1, a_2, a_4, …), row 1 is (a_1, a_3, …), and row k + 1 is built from rows k − 1 and k.
template <std::size_t M>
[[nodiscard]] int routh_failing_row(const std::array<double, M>& a) noexcept {
  constexpr std::size_t W = M / 2 + 1;
  std::array<double, W> r0{};
  std::array<double, W> r1{};
  for (std::size_t j = 0; j < W; ++j) {
    const std::size_t even = 2 * j;
    const std::size_t odd = 2 * j + 1;
    r0[j] = even == 0 ? 1.0 : (even <= M ? a[even - 1] : 0.0);
    r1[j] = odd <= M ? a[odd - 1] : 0.0;
  }
  for (std::size_t k = 0; k < M; ++k) {
    if (!(r1[0] > 0.0 && std::isfinite(r1[0]))) return static_cast<int>(k + 1);
    std::array<double, W> r2{};
    for (std::size_t j = 0; j + 1 < W; ++j) r2[j] = r0[j + 1] - r0[0] * r1[j + 1] / r1[0];
    r0 = r1;
    r1 = r2;
  }
  return 0;
}

/// True when s^M + a_1·s^(M−1) + … + a_M is Hurwitz (`routh_failing_row(a) == 0`).
template <std::size_t M>
[[nodiscard]] bool is_hurwitz(const std::array<double, M>& a) noexcept {
  return routh_failing_row(a) == 0;
}

}  // namespace hosm
