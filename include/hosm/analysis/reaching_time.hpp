#pragma once
/// @file
/// Reaching (settling) time of a trace into a band around zero: when σ reaches the sliding
/// accuracy it then keeps (the transient before the steady state, `docs/equations.md#reaching-time`).

#include "hosm/analysis/detail/validation.hpp"

#include <cmath>
#include <concepts>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <type_traits>

namespace hosm::analysis {

/// The reaching time of x into the band |x| ≤ band: t_k = k·T for the smallest k such that
/// |x[j]| ≤ band for every j ≥ k (the band is closed). It is the last entry into the band,
/// not the first: a trace that enters, leaves and re-enters reaches at the re-entry. 0 when the
/// whole trace is inside the band; std::nullopt when it never settles, i.e. the last sample is
/// outside the band. A trace can only say that x stayed in the band until its last sample: a
/// reaching time close to the end of the trace is weak evidence of settling. t_k is computed as
/// k·T from the integer index, never accumulated.
/// @param sample_period T in seconds, finite and > 0.
/// @param band the half-width of the band, finite and > 0, in the units of x.
/// @throws std::invalid_argument if x is empty or holds a non-finite sample, or if
///         sample_period or band is not finite and > 0.
/// @param x the trace x[k] = x(k·T), at least 1 sample.
template <std::floating_point S>
[[nodiscard]] std::optional<S> reaching_time(std::span<const S> x,
                                             std::type_identity_t<S> sample_period,
                                             std::type_identity_t<S> band) {
  constexpr std::string_view fn = "reaching_time";
  detail::require_min_size(fn, "x", x.size(), 1);
  detail::require_finite_samples(fn, "x", x);
  detail::require_positive(fn, "sample_period", sample_period);
  detail::require_positive(fn, "band", band);
  std::size_t k = x.size();
  while (k > 0 && std::fabs(x[k - 1]) <= band) --k;
  if (k == x.size()) return std::nullopt;
  return static_cast<S>(k) * sample_period;
}

/// reaching_time of a contiguous range.
template <detail::Trace R>
[[nodiscard]] auto reaching_time(const R& x, detail::trace_value_t<R> sample_period,
                                 detail::trace_value_t<R> band) {
  return reaching_time(detail::as_span(x), sample_period, band);
}

}  // namespace hosm::analysis
