#pragma once
/// @file
/// Levant's nested arbitrary-order sliding-mode controller (Levant 2003), r = 1 … 5.
/// Equations and sources: `docs/equations.md#nested-hosm`.

#include "hosm/controllers/arbitrary_order_hosm.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>

namespace hosm {

/// Φ of the nested r-sliding controller (A. Levant, "Higher-order sliding modes,
/// differentiation and output-feedback control", Int. J. Control 76(9/10), 2003):
///     φ_{0,r} = σ,   N_{1,r} = |σ|^{(r−1)/r},
///     N_{i,r} = (|σ|^{q/r} + |σ̇|^{q/(r−1)} + … + |σ^{(i−1)}|^{q/(r−i+1)})^{(r−i)/q},
///     φ_{i,r} = σ^{(i)} + β_i·N_{i,r}·sign(φ_{i−1,r}),   i = 1 … r − 1,
///     Φ = sign(φ_{r−1,r}),   u = −α·Φ,
/// with q = lcm(1, …, r) (Levant's examples: q = 2, 6, 12, 60 for r = 2 … 5).
///
/// Computed without overflow: with a_j = |σ^{(j)}|^{1/(r−j)} (the homogeneous size of each
/// derivative) and m = max_j a_j, N_{i,r} = m^{r−i}·(Σ_{j<i} (a_j/m)^q)^{(r−i)/q}; every
/// ratio is ≤ 1, so (a_j/m)^60 cannot overflow in float, and m = 0 (all zero) gives N = 0
/// through a select, never 0/0.
struct NestedForm {
  /// The law's name in configuration errors.
  static constexpr const char* name = "NestedHOSM";

  /// Φ = sign(φ_{r−1,r}) at x = (σ, σ̇, …, σ^{(r−1)}).
  template <int R, std::floating_point S>
  [[nodiscard]] static S shape(const std::array<S, R>& x,
                               const std::array<S, R - 1>& beta) noexcept {
    constexpr int q = detail::lcm_up_to(R);
    // N_{i,r} = m^{r−i}·(Σ_{j<i} (a_j/m)^q)^{(r−i)/q}, a_j = |σ^{(j)}|^{1/(r−j)}, with m the
    // largest a_j of the level (j < i), kept as a running maximum: the sum is rescaled when m
    // grows. Every ratio is ≤ 1 and m^{r−i} ≤ max_j max(|σ^{(j)}|, 1), so nothing overflows for
    // finite σ^{(j)}; and N_{i,r} depends only on its own level's a_j, so a huge higher
    // derivative cannot zero a lower level's N (a single m over all levels did, in float).
    S m{0};    // max_{j<i} a_j
    S sum{0};  // Σ_{j<i} (a_j/m)^q
    S phi = x[0];
    for (int i = 1; i < R; ++i) {
      const S a = std::pow(std::fabs(flush_subnormal(x[static_cast<std::size_t>(i - 1)])),
                           S{1} / static_cast<S>(R - i + 1));
      const S grown = std::max(m, a);
      const S scale = grown > S{0} ? grown : S{1};
      sum = flush_subnormal(sum * detail::int_pow<q>(m / scale)) +
            flush_subnormal(detail::int_pow<q>(a / scale));
      m = grown;
      const S n = int_power(scale, R - i) * std::pow(sum, static_cast<S>(R - i) / static_cast<S>(q));
      phi = x[static_cast<std::size_t>(i)] + beta[static_cast<std::size_t>(i - 1)] * n * sign(phi);
    }
    return sign(phi);
  }

 private:
  template <std::floating_point S>
  [[nodiscard]] static S int_power(S x, int n) noexcept {
    S p{1};
    for (int k = 0; k < n; ++k) p *= x;
    return p;
  }
};

/// Levant's nested r-sliding controller u = −α·sign(φ_{r−1,r}) (`NestedForm`), for a sliding
/// variable of relative degree r = 1 … 5: σ^{(r)} = h + g·u, |h| ≤ C, 0 < K_m ≤ g ≤ K_M.
/// With β_1 … β_{r−1} chosen for the order (`levant_gains<NestedHOSM<…>>(α)`, r ≤ 4),
/// α large enough gives an r-sliding mode σ = σ̇ = … = σ^{(r−1)} = 0 in finite time;
/// sampled at period T with exact
/// derivatives (or the homogeneous differentiator), |σ^{(i)}| = O(T^{r−i}) (Levant 2003,
/// 2005 "Homogeneity approach", Automatica 41). α is not given by the theory in closed form:
/// tune it for the C, K_m, K_M of the plant (larger than C/K_m at least).
///
/// `Diff` (default: Levant's differentiator of order r − 1) estimates σ̇ … σ^{(r−1)} from
/// the samples of σ; `control(…)` is the full-state form. See `ArbitraryOrderHOSM`.
template <Signal V, int R, DerivativeEstimator Diff = hosm_differentiator_t<V, R>>
using NestedHOSM = ArbitraryOrderHOSM<NestedForm, V, R, Diff>;

}  // namespace hosm
