#pragma once
/// @file
/// Channel types: a sliding variable is either one scalar or a fixed-size Eigen column
/// vector, one independent channel per row (the paper's "m independent first-order dynamics"
/// after the diagonalization method, Section II).
/// Equations: `docs/equations.md#eq-1` (one channel per sliding variable).

#include "hosm/core/ieee.hpp"

#include <Eigen/Core>

#include <cmath>
#include <concepts>
#include <limits>
#include <type_traits>

namespace hosm {

namespace detail {
template <class T>
struct is_fixed_column : std::false_type {};

template <class S, int Rows, int Options, int MaxRows>
struct is_fixed_column<Eigen::Matrix<S, Rows, 1, Options, MaxRows, 1>>
    : std::bool_constant<(Rows != Eigen::Dynamic) && std::floating_point<S>> {};
}  // namespace detail

/// A signal carried on one or more channels.
/// Models: `float`, `double`, `Eigen::Matrix<S, m, 1>` with m fixed at compile time.
/// Dynamic-size Eigen vectors are rejected on purpose: they allocate.
template <class V>
concept Signal = std::floating_point<V> || detail::is_fixed_column<V>::value;

/// Associated types of a Signal: its scalar type and channel count.
template <Signal V>
struct signal_traits {
  /// The scalar type (the signal itself).
  using scalar_type = V;
  /// One channel.
  static constexpr int channels = 1;
};

/// Associated types of a fixed-size Eigen column vector: its Scalar and its row count.
template <Signal V>
  requires(!std::floating_point<V>)
struct signal_traits<V> {
  /// The Eigen vector's Scalar.
  using scalar_type = typename V::Scalar;
  /// Its number of rows, fixed at compile time.
  static constexpr int channels = V::RowsAtCompileTime;
};

/// The scalar type of a signal (`double` for `Eigen::Vector3d`).
template <Signal V>
using scalar_of = typename signal_traits<V>::scalar_type;

/// Number of channels of a signal (1 for a scalar).
template <Signal V>
inline constexpr int channels_of = signal_traits<V>::channels;

/// The zero signal.
template <Signal V>
[[nodiscard]] constexpr V zero_signal() noexcept {
  if constexpr (std::floating_point<V>) {
    return V{0};
  } else {
    return V::Zero();
  }
}

/// The signal with every channel equal to `s`.
template <Signal V>
[[nodiscard]] constexpr V constant_signal(scalar_of<V> s) noexcept {
  if constexpr (std::floating_point<V>) {
    return s;
  } else {
    return V::Constant(s);
  }
}

/// The largest |channel| of v, NaN when any channel is NaN. For a vector, one vectorised
/// pass with no branch per channel.
template <Signal V>
[[nodiscard]] inline scalar_of<V> max_abs_channel(const V& v) noexcept {
  if constexpr (std::floating_point<V>) {
    return std::fabs(v);
  } else {
    return v.cwiseAbs().template maxCoeff<Eigen::PropagateNaN>();
  }
}

/// True when every channel is finite (no NaN, no ±Inf).
template <Signal V>
[[nodiscard]] inline bool all_finite(const V& v) noexcept {
  if constexpr (std::floating_point<V>) {
    return std::isfinite(v);
  } else {
    return max_abs_channel(v) <= std::numeric_limits<scalar_of<V>>::max();
  }
}

/// Channel i of a signal (i = 0 for a scalar).
template <Signal V>
[[nodiscard]] constexpr scalar_of<V> channel(const V& v, int i) noexcept {
  if constexpr (std::floating_point<V>) {
    (void)i;
    return v;
  } else {
    return v[i];
  }
}

/// Mutable access to channel i of a signal.
template <Signal V>
[[nodiscard]] constexpr scalar_of<V>& channel(V& v, int i) noexcept {
  if constexpr (std::floating_point<V>) {
    (void)i;
    return v;
  } else {
    return v[i];
  }
}

// The vector forms below are separate overloads, not `if constexpr` branches of one
// function: a `return` in a discarded branch stops GCC from constructing the named result
// in place (NRVO), which for a 64-channel signal costs a 512-byte copy per call.

/// Apply a scalar function channel by channel; evaluates into a concrete V (no expression
/// templates escape, nothing allocates).
template <Signal V, class F>
  requires std::floating_point<V>
[[nodiscard]] constexpr V map_channels(const V& v, F&& f) noexcept(noexcept(f(scalar_of<V>{}))) {
  return f(v);
}
/// The same for a vector signal, channel by channel.
template <Signal V, class F>
  requires(!std::floating_point<V>)
[[nodiscard]] constexpr V map_channels(const V& v, F&& f) noexcept(noexcept(f(scalar_of<V>{}))) {
  V out;
  for (int i = 0; i < V::RowsAtCompileTime; ++i) out[i] = f(v[i]);
  return out;
}

/// The signal whose channel i is f(i), i = 0 … channels_of<V> − 1 (f(0) for a scalar).
/// How a channel kernel (a law's `output_channel`) builds a whole-signal value.
template <Signal V, class F>
  requires std::floating_point<V>
[[nodiscard]] constexpr V generate_channels(F&& f) noexcept(noexcept(f(0))) {
  return f(0);
}
/// The same for a vector signal: channel i = f(i).
template <Signal V, class F>
  requires(!std::floating_point<V>)
[[nodiscard]] constexpr V generate_channels(F&& f) noexcept(noexcept(f(0))) {
  V out;
  for (int i = 0; i < V::RowsAtCompileTime; ++i) out[i] = f(i);
  return out;
}

/// Calls f(i) for every channel index i of V, in order (f(0) once for a scalar).
template <Signal V, class F>
constexpr void for_each_channel(F&& f) noexcept(noexcept(f(0))) {
  for (int i = 0; i < channels_of<V>; ++i) f(i);
}

/// Apply a binary scalar function channel by channel.
template <Signal V, class F>
  requires std::floating_point<V>
[[nodiscard]] constexpr V map_channels(const V& a, const V& b, F&& f) noexcept(
    noexcept(f(scalar_of<V>{}, scalar_of<V>{}))) {
  return f(a, b);
}
/// The same for two vector signals, channel by channel.
template <Signal V, class F>
  requires(!std::floating_point<V>)
[[nodiscard]] constexpr V map_channels(const V& a, const V& b, F&& f) noexcept(
    noexcept(f(scalar_of<V>{}, scalar_of<V>{}))) {
  V out;
  for (int i = 0; i < V::RowsAtCompileTime; ++i) out[i] = f(a[i], b[i]);
  return out;
}

}  // namespace hosm
