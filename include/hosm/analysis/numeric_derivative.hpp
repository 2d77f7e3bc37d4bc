#pragma once
/// @file
/// The numeric control derivative the paper plots (`docs/equations.md#numeric-derivative`):
/// u̇[k] = (u[k+1] − u[k]) / T.

#include "hosm/analysis/detail/validation.hpp"

#include <concepts>
#include <cstddef>
#include <span>
#include <string_view>
#include <type_traits>
#include <vector>

namespace hosm::analysis {

namespace detail {

/// The forward difference without argument checks (u.size() ≥ 1, sample_period > 0).
template <std::floating_point S>
[[nodiscard]] std::vector<S> numeric_derivative_unchecked(std::span<const S> u, S sample_period) {
  std::vector<S> du(u.size() - 1);
  for (std::size_t k = 0; k + 1 < u.size(); ++k) du[k] = (u[k + 1] - u[k]) / sample_period;
  return du;
}

}  // namespace detail

/// The paper's numeric control derivative (`docs/equations.md#numeric-derivative`): the K − 1 forward
/// differences u̇[k] = (u[k+1] − u[k]) / T, k = 0..K−2, of a trace u[k] = u(k·T). u̇[k] is
/// attributed to t_k = k·T, so the second-half rule applies to it as to any trace. As an
/// estimate of du/dt(t_k) it is first-order accurate (error T/2·|ü|); it is second-order
/// accurate at the midpoint t_k + T/2. Under a zero-order hold it is exactly the slope of the
/// piecewise-linear interpolant of the held commands, which is what the paper plots.
/// @param sample_period T in seconds, finite and > 0.
/// @throws std::invalid_argument if u has fewer than 2 samples, holds a non-finite sample, or
///         sample_period is not finite and > 0.
/// @param u the control trace u[k] = u(k·T), at least 2 samples.
template <std::floating_point S>
[[nodiscard]] std::vector<S> numeric_derivative(std::span<const S> u,
                                                std::type_identity_t<S> sample_period) {
  constexpr std::string_view fn = "numeric_derivative";
  detail::require_min_size(fn, "u", u.size(), 2);
  detail::require_finite_samples(fn, "u", u);
  detail::require_positive(fn, "sample_period", sample_period);
  return detail::numeric_derivative_unchecked(u, sample_period);
}

/// numeric_derivative of a contiguous range (std::vector, std::array, …).
template <detail::Trace R>
[[nodiscard]] auto numeric_derivative(const R& u, detail::trace_value_t<R> sample_period) {
  return numeric_derivative(detail::as_span(u), sample_period);
}

}  // namespace hosm::analysis
