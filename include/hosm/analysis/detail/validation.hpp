#pragma once
/// @file
/// Argument checks shared by the analysis measures (hosm::analysis).
///
/// Every public measure validates its arguments at the boundary and reports a bad one with
/// `std::invalid_argument` whose message names the function, the parameter and the bad value:
/// "hosm::analysis::hf_energy_fraction: sample_period must be finite and > 0, got -1".
/// Built without exceptions, the message is printed and the program aborts instead.
/// Composite measures validate with their own name and then call unchecked kernels, so a
/// message never names an inner function the caller did not call.
/// Internal to the measures of `docs/equations.md#measures` (no equation of its own).

#include <charconv>
#include <concepts>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <ranges>
#include <span>
#include <string>
#include <string_view>
#include <system_error>

#if defined(__cpp_exceptions) || defined(__EXCEPTIONS)
#include <stdexcept>
#endif

namespace hosm::analysis::detail {

/// A contiguous, sized range of floating-point samples (std::vector, std::array, std::span):
/// what the convenience overloads accept and view as `std::span<const S>`.
template <class R>
concept Trace = std::ranges::contiguous_range<const R> && std::ranges::sized_range<const R> &&
                std::floating_point<std::ranges::range_value_t<R>>;

/// The sample type of a Trace.
template <Trace R>
using trace_value_t = std::ranges::range_value_t<R>;

/// A read-only view of a Trace.
template <Trace R>
[[nodiscard]] constexpr std::span<const trace_value_t<R>> as_span(const R& r) noexcept {
  return {std::ranges::data(r), std::ranges::size(r)};
}

/// Shortest round-trip decimal text of a value ("-1", "0.001", "nan", "inf").
template <std::floating_point S>
[[nodiscard]] std::string to_text(S value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc{}) return "?";
  return std::string(buffer, end);
}

/// Throws std::invalid_argument("hosm::analysis::<function>: <what>").
[[noreturn]] inline void fail(std::string_view function, std::string_view what) {
  std::string message = "hosm::analysis::";
  message.append(function).append(": ").append(what);
#if defined(__cpp_exceptions) || defined(__EXCEPTIONS)
  throw std::invalid_argument(message);
#else
  std::fputs(message.c_str(), stderr);
  std::fputc('\n', stderr);
  std::abort();
#endif
}

/// `name` must hold at least `minimum` samples.
inline void require_min_size(std::string_view function, std::string_view name, std::size_t size,
                             std::size_t minimum) {
  if (size >= minimum) return;
  std::string what(name);
  what.append(" must have at least ")
      .append(std::to_string(minimum))
      .append(minimum == 1 ? " sample" : " samples")
      .append(", got ")
      .append(std::to_string(size));
  fail(function, what);
}

/// `name` must have as many samples as `reference_name`.
inline void require_same_size(std::string_view function, std::string_view reference_name,
                              std::size_t reference_size, std::string_view name,
                              std::size_t size) {
  if (size == reference_size) return;
  std::string what(name);
  what.append(" must have the same length as ")
      .append(reference_name)
      .append(" (")
      .append(std::to_string(reference_size))
      .append("), got ")
      .append(std::to_string(size));
  fail(function, what);
}

/// Every sample of `name` must be finite (a diverged or uninitialized trace is an error, not a
/// measure); the message gives the first offending index and value.
template <std::floating_point S>
void require_finite_samples(std::string_view function, std::string_view name,
                            std::span<const S> x) {
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (std::isfinite(x[k])) continue;
    std::string what(name);
    what.append(" must contain only finite samples, got ")
        .append(to_text(x[k]))
        .append(" at index ")
        .append(std::to_string(k));
    fail(function, what);
  }
}

/// Every value of `name` must be finite and > 0 (needed before taking logarithms).
template <std::floating_point S>
void require_positive_values(std::string_view function, std::string_view name,
                             std::span<const S> x) {
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (std::isfinite(x[k]) && x[k] > S{0}) continue;
    std::string what(name);
    what.append(" must contain only finite values > 0, got ")
        .append(to_text(x[k]))
        .append(" at index ")
        .append(std::to_string(k));
    fail(function, what);
  }
}

/// The scalar parameter `name` must be finite and > 0 (sample_period, band).
template <std::floating_point S>
void require_positive(std::string_view function, std::string_view name, S value) {
  if (std::isfinite(value) && value > S{0}) return;
  std::string what(name);
  what.append(" must be finite and > 0, got ").append(to_text(value));
  fail(function, what);
}

}  // namespace hosm::analysis::detail
