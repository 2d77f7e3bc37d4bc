#pragma once
/// @file
/// Configuration validation shared by every component.
///
/// Each component validates its parameters once, at construction, through a `static check(...)`
/// that returns a `ConfigStatus` (no allocation, no exception). Constructors call
/// `enforce(check(...))`, which throws `std::invalid_argument` naming the component, the
/// parameter and its bad value. Code built with `-fno-exceptions` uses `try_make<T>(args...)`,
/// which runs `T::check(args...)` first and returns a `Result<T>` instead of throwing.
/// Infrastructure: no equation (parameter validation of every component).

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>

#if defined(__cpp_exceptions) || defined(__EXCEPTIONS)
#include <stdexcept>
#define HOSM_HAS_EXCEPTIONS 1
#else
#define HOSM_HAS_EXCEPTIONS 0
#endif

namespace hosm {

/// The outcome of a parameter check: either ok, or which parameter of which component is bad,
/// its value, and the requirement it breaks. Trivially copyable; all strings are literals.
struct ConfigStatus {
  const char* component = nullptr;
  const char* parameter = nullptr;
  double value = 0.0;
  const char* requirement = nullptr;

  [[nodiscard]] constexpr bool ok() const noexcept { return parameter == nullptr; }
  constexpr explicit operator bool() const noexcept { return ok(); }

  /// "hosm::SmoothPI: parameter 'alpha1' must be finite and > 0, got -1"
  [[nodiscard]] std::string message() const {
    if (ok()) return "ok";
    char value_text[64];
    std::snprintf(value_text, sizeof value_text, "%.17g", value);
    return std::string("hosm::") + component + ": parameter '" + parameter + "' must be " +
           requirement + ", got " + value_text;
  }
};

namespace config {

inline constexpr ConfigStatus ok{};

/// Fails unless value is finite and > 0.
template <class S>
[[nodiscard]] inline ConfigStatus positive(const char* component, const char* parameter,
                                              S value) noexcept {
  const auto v = static_cast<double>(value);
  if (!(std::isfinite(v) && v > 0.0)) return {component, parameter, v, "finite and > 0"};
  return ok;
}

/// Fails unless value is finite and >= 0.
template <class S>
[[nodiscard]] inline ConfigStatus non_negative(const char* component, const char* parameter,
                                                  S value) noexcept {
  const auto v = static_cast<double>(value);
  if (!(std::isfinite(v) && v >= 0.0)) return {component, parameter, v, "finite and >= 0"};
  return ok;
}

/// Fails unless value is finite.
template <class S>
[[nodiscard]] inline ConfigStatus finite(const char* component, const char* parameter,
                                            S value) noexcept {
  const auto v = static_cast<double>(value);
  if (!std::isfinite(v)) return {component, parameter, v, "finite"};
  return ok;
}

/// Fails with the given requirement unless `condition` holds.
[[nodiscard]] constexpr ConfigStatus require(bool condition, const char* component,
                                             const char* parameter, double value,
                                             const char* requirement) noexcept {
  if (!condition) return {component, parameter, value, requirement};
  return ok;
}

/// The first failing status of a list, or ok.
template <class... Statuses>
[[nodiscard]] constexpr ConfigStatus first_error(const Statuses&... statuses) noexcept {
  ConfigStatus result{};
  ((result.ok() && !statuses.ok() ? (result = statuses, 0) : 0), ...);
  return result;
}

}  // namespace config

/// Reports a configuration error: throws `std::invalid_argument(status.message())`, or, built
/// without exceptions, prints the message and aborts (use `try_make` there instead).
inline void enforce(const ConfigStatus& status) {
  if (status.ok()) return;
#if HOSM_HAS_EXCEPTIONS
  throw std::invalid_argument(status.message());
#else
  std::fputs(status.message().c_str(), stderr);
  std::fputc('\n', stderr);
  std::abort();
#endif
}

/// Either a valid component or the status that says why it could not be built.
template <class T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  Result(ConfigStatus error) : error_(error) {}  // NOLINT(google-explicit-constructor)

  [[nodiscard]] bool ok() const noexcept { return value_.has_value(); }
  explicit operator bool() const noexcept { return ok(); }
  [[nodiscard]] const ConfigStatus& error() const noexcept { return error_; }
  [[nodiscard]] T& value() & noexcept { return *value_; }
  [[nodiscard]] const T& value() const& noexcept { return *value_; }
  [[nodiscard]] T&& value() && noexcept { return std::move(*value_); }

 private:
  std::optional<T> value_;
  ConfigStatus error_{};
};

/// Builds T from args after `T::check(args...)` passed; never throws a configuration error.
template <class T, class... Args>
[[nodiscard]] Result<T> try_make(Args&&... args) {
  const ConfigStatus status = T::check(args...);
  if (!status.ok()) return Result<T>(status);
  return Result<T>(T(std::forward<Args>(args)...));
}

}  // namespace hosm
