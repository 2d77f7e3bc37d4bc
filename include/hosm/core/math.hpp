#pragma once
/// @file
/// The small math core of sliding-mode control: `sign` and the signed power
/// `sig(x)^p = |x|^p · sign(x)` (`docs/equations.md#notation`), for scalars and, channel by channel,
/// for fixed-size Eigen vectors.
///
/// Subnormal numbers (0 < |x| < the smallest normal, e.g. 1e-310 in double, 1e-40 in float)
/// cost an x86-64 core a microcode assist of ~100 cycles per operation that reads or
/// produces one, which made one update up to 32× slower in sliding mode, where σ lives near
/// 0. hosm cannot set the FPU's flush-to-zero mode for its users, so it flushes inside the
/// components instead (flush_subnormal): the signed powers sig_* flush their argument,
/// SampledController flushes σ_k before the law sees it, and every integrating state
/// (apply_clamp, core/integral_clamp.hpp) and the observer's and filters' error states are
/// flushed after each update. A subnormal is then ±0: a change of < 2.3e-308 (double) or
/// 1.2e-38 (float) in the value, far below any sensor's resolution, and for the signed
/// powers |x|^p with p < 1 below 1.5e-154 (p = ½), never a change of the law's behaviour.
/// `sign` is left as it is (its cost does not depend on x, and sign(x) for a subnormal x
/// is still ±1 when it is called directly).

#include "hosm/core/signal.hpp"

#include <cmath>
#include <concepts>
#include <limits>
#include <type_traits>

namespace hosm {

/// sign(x) with sign(0) = 0 (`docs/equations.md#notation`). NaN maps to 0; the result is exactly
/// +1, −1 or +0.
///
/// Written so that the only branch is "x ≠ 0" (almost always taken) and the ±1 comes from
/// x's sign bit: in sliding mode the sign of an observer or filter error flips from
/// sample to sample, which a branch on "x > 0" cannot predict once many channels are
/// updated in turn.
template <std::floating_point S>
[[nodiscard]] constexpr S sign(S x) noexcept {
  if (std::is_constant_evaluated()) {  // std::fabs and std::copysign are constexpr in C++23 only
    return x > S{0} ? S{1} : (x < S{0} ? S{-1} : S{0});
  }
  return std::fabs(x) > S{0} ? std::copysign(S{1}, x) : S{0};
}

/// x, or a zero with x's sign when x is subnormal (0 < |x| < numeric_limits<S>::min()).
/// Zeros, normal numbers, ±Inf and NaN pass unchanged (see the file comment).
template <std::floating_point S>
[[nodiscard]] inline S flush_subnormal(S x) noexcept {
  return std::fabs(x) < std::numeric_limits<S>::min() ? std::copysign(S{0}, x) : x;
}

/// |x|^½ · sign(x), exact through `sqrt` (the term of eqs. 3, 4, 6, 7, 12–19).
template <std::floating_point S>
[[nodiscard]] inline S sig_half(S x) noexcept {
  x = flush_subnormal(x);
  return std::copysign(std::sqrt(std::fabs(x)), x);
}

namespace detail {
/// std::cbrt(x) after flush_subnormal, at the cost of a cbrt of a normal number for every x:
/// the C library returns ±0 at once but takes its full path for other values, which made an
/// update in a deadband (σ_db = 0) cheaper than one outside it. ±0 (and a flushed subnormal)
/// is handed to cbrt as 1 and the result replaced by the zero, with its sign.
template <std::floating_point S>
[[nodiscard]] inline S flushed_cbrt(S x) noexcept {
  x = flush_subnormal(x);
  const bool zero = x == S{0};
  const S c = std::cbrt(zero ? S{1} : x);
  return zero ? x : c;
}
}  // namespace detail

/// |x|^⅓ · sign(x) = cbrt(x) exactly (the integrand of eq. 7).
template <std::floating_point S>
[[nodiscard]] inline S sig_third(S x) noexcept {
  return detail::flushed_cbrt(x);
}

/// |x|^⅔ · sign(x) = cbrt(x)² · sign(x) (the manifold integrand of eq. 16).
template <std::floating_point S>
[[nodiscard]] inline S sig_two_thirds(S x) noexcept {
  const S c = detail::flushed_cbrt(x);
  return c * std::fabs(c);
}

/// |x|^p · sign(x) for any p > 0, continuous in x. Takes the exact paths for
/// p ∈ {1, ½, ⅓, ⅔}; any other exponent goes through `pow`.
template <std::floating_point S>
[[nodiscard]] inline S sig(S x, S p) noexcept {
  x = flush_subnormal(x);
  if (p == S{1}) return x;
  if (p == S{0.5}) return sig_half(x);
  if (p == S{1} / S{3}) return sig_third(x);
  if (p == S{2} / S{3}) return sig_two_thirds(x);
  return std::pow(std::fabs(x), p) * sign(x);
}

/// Channel-wise flush_subnormal.
template <Signal V>
  requires(!std::floating_point<V>)
[[nodiscard]] inline V flush_subnormal(const V& v) noexcept {
  return map_channels(v, [](auto x) noexcept { return flush_subnormal(x); });
}

/// Channel-wise sign of a signal.
template <Signal V>
  requires(!std::floating_point<V>)
[[nodiscard]] inline V sign(const V& v) noexcept {
  return map_channels(v, [](auto x) noexcept { return sign(x); });
}

/// Channel-wise |x|^½ · sign(x).
template <Signal V>
  requires(!std::floating_point<V>)
[[nodiscard]] inline V sig_half(const V& v) noexcept {
  return map_channels(v, [](auto x) noexcept { return sig_half(x); });
}

/// Channel-wise |x|^⅓ · sign(x).
template <Signal V>
  requires(!std::floating_point<V>)
[[nodiscard]] inline V sig_third(const V& v) noexcept {
  return map_channels(v, [](auto x) noexcept { return sig_third(x); });
}

/// Channel-wise |x|^⅔ · sign(x).
template <Signal V>
  requires(!std::floating_point<V>)
[[nodiscard]] inline V sig_two_thirds(const V& v) noexcept {
  return map_channels(v, [](auto x) noexcept { return sig_two_thirds(x); });
}

/// Channel-wise |x|^p · sign(x).
template <Signal V>
  requires(!std::floating_point<V>)
[[nodiscard]] inline V sig(const V& v, scalar_of<V> p) noexcept {
  return map_channels(v, [p](auto x) noexcept { return sig(x, p); });
}

/// Clamp every channel of v into [lo, hi].
template <Signal V>
[[nodiscard]] inline V clamp_channels(const V& v, scalar_of<V> lo, scalar_of<V> hi) noexcept {
  return map_channels(v, [lo, hi](auto x) noexcept { return x < lo ? lo : (x > hi ? hi : x); });
}

}  // namespace hosm
