#pragma once
/// @file
/// Estimation error (`docs/equations.md#estimation-error`: "max |f(σ, t) − f̂_smooth| over the
/// second half").

#include "hosm/analysis/detail/validation.hpp"
#include "hosm/analysis/steady_state.hpp"

#include <cmath>
#include <concepts>
#include <cstddef>
#include <span>
#include <string_view>

namespace hosm::analysis {

/// Estimation error (`docs/equations.md#estimation-error`): max_k |f[k] − f_hat[k]| over the second half of
/// the traces, indices k ≥ ceil(K/2) (the rule of steady_state.hpp). f is the true disturbance
/// f(σ(kT), kT) recorded alongside its estimate f_hat = f̂_smooth at the same samples.
/// @throws std::invalid_argument if f has fewer than 2 samples, f_hat's length differs from
///         f's, or either holds a non-finite sample.
template <std::floating_point S>
[[nodiscard]] S max_abs_error_second_half(std::span<const S> f, std::span<const S> f_hat) {
  constexpr std::string_view fn = "max_abs_error_second_half";
  detail::require_min_size(fn, "f", f.size(), 2);
  detail::require_same_size(fn, "f", f.size(), "f_hat", f_hat.size());
  detail::require_finite_samples(fn, "f", f);
  detail::require_finite_samples(fn, "f_hat", f_hat);
  S result{0};
  for (std::size_t k = second_half_begin(f.size()); k < f.size(); ++k)
    result = std::fmax(result, std::fabs(f[k] - f_hat[k]));
  return result;
}

/// max_abs_error_second_half of two contiguous ranges of the same sample type.
template <detail::Trace R1, detail::Trace R2>
  requires std::same_as<detail::trace_value_t<R1>, detail::trace_value_t<R2>>
[[nodiscard]] auto max_abs_error_second_half(const R1& f, const R2& f_hat) {
  return max_abs_error_second_half(detail::as_span(f), detail::as_span(f_hat));
}

}  // namespace hosm::analysis
