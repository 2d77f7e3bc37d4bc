#pragma once
/// @file
/// Steady-state accuracy (`docs/equations.md#steady-state`: "max |σ(kT)| over the second half of the run,
/// t ∈ [tf/2, tf]") and the second-half rule every second-half measure shares.
///
/// Second-half rule. A trace of K samples x[k] is taken at t_k = k·T, k = 0..K−1, and the run
/// is said to last tf = K·T (the trace of a run of tf seconds holds K = tf/T samples, the hold
/// interval of the last one ending at tf). Its second half is the samples with t_k ≥ tf/2, i.e.
/// k·T ≥ K·T/2, i.e. the indices k ≥ ceil(K/2) = (K+1)/2 in integer arithmetic. It holds
/// floor(K/2) samples: the middle sample of an odd-length trace (t = (K−1)/2·T < tf/2) belongs
/// to the first half. The rule uses only integer indices, never a time comparison in floating
/// point, so it does not depend on T or on rounding.

#include "hosm/analysis/detail/validation.hpp"

#include <cmath>
#include <concepts>
#include <cstddef>
#include <ranges>
#include <span>
#include <string_view>
#include <type_traits>

namespace hosm::analysis {

/// The first index of the second half of a K-sample trace: ceil(K/2) (see the file comment).
/// K − second_half_begin(K) = floor(K/2) samples remain; none when K < 2.
[[nodiscard]] constexpr std::size_t second_half_begin(std::size_t sample_count) noexcept {
  return sample_count / 2 + sample_count % 2;
}

/// The samples of x with t_k ∈ [tf/2, tf], tf = K·T: x[ceil(K/2) .. K−1] (see the file
/// comment). A view into x, no copy; empty when x has fewer than 2 samples. Never throws: the
/// measures built on it check that the second half is not empty.
template <std::floating_point S>
[[nodiscard]] constexpr std::span<const S> second_half(std::span<const S> x) noexcept {
  return x.subspan(second_half_begin(x.size()));
}

/// max_k |x[k]| over the whole trace.
/// @throws std::invalid_argument if x is empty or holds a non-finite sample.
template <std::floating_point S>
[[nodiscard]] S max_abs(std::span<const S> x) {
  constexpr std::string_view fn = "max_abs";
  detail::require_min_size(fn, "x", x.size(), 1);
  detail::require_finite_samples(fn, "x", x);
  S result{0};
  for (const S v : x) result = std::fmax(result, std::fabs(v));
  return result;
}

/// Steady-state accuracy (`docs/equations.md#steady-state`): max |x[k]| over the second half of the trace,
/// t_k ∈ [tf/2, tf] (indices k ≥ ceil(K/2)). With x the recorded σ(kT) this is the paper's
/// sliding accuracy, expected O(T²) for second-order sliding.
/// @throws std::invalid_argument if x has fewer than 2 samples (empty second half) or holds a
///         non-finite sample (anywhere in the trace: a run that diverged has no steady state).
template <std::floating_point S>
[[nodiscard]] S max_abs_second_half(std::span<const S> x) {
  constexpr std::string_view fn = "max_abs_second_half";
  detail::require_min_size(fn, "x", x.size(), 2);
  detail::require_finite_samples(fn, "x", x);
  S result{0};
  for (const S v : second_half(x)) result = std::fmax(result, std::fabs(v));
  return result;
}

// Convenience overloads: any contiguous range of floating-point samples (std::vector,
// std::array, …), viewed as std::span<const S>.

/// second_half of an lvalue range (a borrowed range, so the returned view cannot dangle).
template <class R>
  requires detail::Trace<std::remove_cvref_t<R>> && std::ranges::borrowed_range<R>
[[nodiscard]] constexpr auto second_half(R&& x) noexcept {
  return second_half(detail::as_span(x));
}

/// max_abs of a contiguous range.
template <detail::Trace R>
[[nodiscard]] auto max_abs(const R& x) {
  return max_abs(detail::as_span(x));
}

/// max_abs_second_half of a contiguous range.
template <detail::Trace R>
[[nodiscard]] auto max_abs_second_half(const R& x) {
  return max_abs_second_half(detail::as_span(x));
}

}  // namespace hosm::analysis
