#pragma once
/// @file
/// Reaching a component inside a composed law by its type: `law.get<T>()`.
///
/// A composite (LawSum, DisturbanceCompensation, InputGain, …) lists its direct
/// sub-components with `parts()`, a tuple of const references. `find_part<T>(x)` walks that
/// tree at compile time and returns the one component of type T; it is a compile error when
/// T occurs nowhere or more than once (then reach it by position, `term<I>()`).
/// Infrastructure, no equation.

#include <concepts>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

namespace hosm {

/// X lists its sub-components as `x.parts()`, a std::tuple of const references.
template <class X>
concept Composite = requires(const X& x) { x.parts(); };

namespace detail {
template <class T, class X>
constexpr std::size_t occurrences() noexcept;

template <class T, class Tuple>
struct occurrences_in;
template <class T, class... Ps>
struct occurrences_in<T, std::tuple<Ps...>> {
  static constexpr std::size_t value = (std::size_t{0} + ... + occurrences<T, std::remove_cvref_t<Ps>>());
};

template <class T, class X>
constexpr std::size_t occurrences() noexcept {
  std::size_t n = std::same_as<T, X> ? 1 : 0;
  if constexpr (Composite<X>) {
    n += occurrences_in<T, decltype(std::declval<const X&>().parts())>::value;
  }
  return n;
}

template <class T, class X>
const T& find_unique(const X& x) noexcept;

template <class T, class P, class... Ps>
const T& pick(const P& p, const Ps&... ps) noexcept {
  if constexpr (occurrences<T, P>() > 0) {
    return find_unique<T>(p);
  } else {
    return pick<T>(ps...);
  }
}

template <class T, class X>
const T& find_unique(const X& x) noexcept {
  if constexpr (std::same_as<T, X>) {
    return x;
  } else {
    return std::apply([](const auto&... p) -> const T& { return pick<T>(p...); }, x.parts());
  }
}
}  // namespace detail

/// How many components of type T the composite x holds (itself included).
template <class T, class X>
inline constexpr std::size_t count_parts = detail::occurrences<T, X>();

/// The one component of type T inside x (x itself if it is a T). A compile error unless T
/// occurs exactly once.
template <class T, class X>
[[nodiscard]] const T& find_part(const X& x) noexcept {
  static_assert(count_parts<T, X> != 0, "hosm get<T>(): no component of type T in this law");
  static_assert(count_parts<T, X> < 2,
                "hosm get<T>(): T is ambiguous (occurs more than once); use term<I>()");
  return detail::find_unique<T>(x);
}

}  // namespace hosm
