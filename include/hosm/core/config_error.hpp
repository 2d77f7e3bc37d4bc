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
///
/// Without exceptions, a failure that cannot be returned (a failing `enforce`, `value()` of an
/// error `Result`) ends the program through `std::abort()`, after calling
/// `HOSM_CONFIG_FAILURE_HANDLER(status)` if the program defines that macro (before including
/// hosm) to a `noexcept` function taking `const hosm::ConfigStatus&`, e.g. to log the status.
/// That path formats nothing: it links no heap, no `std::string` and no stdio, so firmware
/// built with `-fno-exceptions` can use `try_make`. The message text (`message()`) is built
/// only where it is asked for.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

#if defined(__cpp_exceptions) || defined(__EXCEPTIONS)
#include <stdexcept>
/// 1 when the translation unit is compiled with exceptions (enforce() throws), else 0.
#define HOSM_HAS_EXCEPTIONS 1
#else
/// 1 when the translation unit is compiled with exceptions (enforce() throws), else 0.
#define HOSM_HAS_EXCEPTIONS 0
#endif

namespace hosm {

/// The outcome of a parameter check: either ok, or which parameter of which component is bad,
/// its value, and the requirement it breaks. Trivially copyable; all strings are literals.
struct ConfigStatus {
  /// The component's name, e.g. "SmoothPI" (nullptr when ok).
  const char* component = nullptr;
  /// The bad parameter's name, e.g. "alpha1" (nullptr when ok).
  const char* parameter = nullptr;
  /// The bad value (converted to double).
  double value = 0.0;
  /// The requirement it breaks, e.g. "finite and > 0".
  const char* requirement = nullptr;
  /// The channel of a per-channel gain that breaks it (0 … m − 1), or −1 when the parameter
  /// is not per channel (a scalar component, or a gain given once for all channels).
  int channel = -1;

  /// True when no parameter is bad.
  [[nodiscard]] constexpr bool ok() const noexcept { return parameter == nullptr; }
  /// ok().
  constexpr explicit operator bool() const noexcept { return ok(); }

  /// "hosm::SmoothPI: parameter 'alpha1' must be finite and > 0, got -1", and for a
  /// per-channel gain "hosm::SmoothPI: parameter 'alpha1' (channel 2) must be finite and > 0,
  /// got -1".
  [[nodiscard]] std::string message() const {
    if (ok()) return "ok";
    char value_text[64];
    std::snprintf(value_text, sizeof value_text, "%.17g", value);
    std::string text = std::string("hosm::") + component + ": parameter '" + parameter + "'";
    if (channel >= 0) {
      char channel_text[32];
      std::snprintf(channel_text, sizeof channel_text, " (channel %d)", channel);
      text += channel_text;
    }
    return text + " must be " + requirement + ", got " + value_text;
  }
};

namespace config {

/// The status of a check that passed.
inline constexpr ConfigStatus ok{};

// The three checks below take one number. Their overloads for a per-channel gain
// (`ChannelGains<V>`: every channel checked, the first bad one reported with its index) are
// in core/gain.hpp.

/// Fails unless value is finite and > 0.
template <class S>
  requires std::is_arithmetic_v<S>
[[nodiscard]] inline ConfigStatus positive(const char* component, const char* parameter,
                                              S value) noexcept {
  const auto v = static_cast<double>(value);
  if (!(std::isfinite(v) && v > 0.0)) return {component, parameter, v, "finite and > 0"};
  return ok;
}

/// Fails unless value is finite and >= 0.
template <class S>
  requires std::is_arithmetic_v<S>
[[nodiscard]] inline ConfigStatus non_negative(const char* component, const char* parameter,
                                                  S value) noexcept {
  const auto v = static_cast<double>(value);
  if (!(std::isfinite(v) && v >= 0.0)) return {component, parameter, v, "finite and >= 0"};
  return ok;
}

/// Fails unless value is finite.
template <class S>
  requires std::is_arithmetic_v<S>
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

/// Fails with `status`, which is not ok: throws `std::invalid_argument(status.message())`, or,
/// built without exceptions, calls `HOSM_CONFIG_FAILURE_HANDLER(status)` when defined and
/// then `std::abort()` (formatting nothing; see the file comment).
[[noreturn]] inline void config_failure(const ConfigStatus& status) {
#if HOSM_HAS_EXCEPTIONS
  throw std::invalid_argument(status.message());
#else
#ifdef HOSM_CONFIG_FAILURE_HANDLER
  HOSM_CONFIG_FAILURE_HANDLER(status);
#else
  static_cast<void>(status);
#endif
  std::abort();
#endif
}

/// Reports a configuration error: `config_failure(status)` unless the status is ok. Built
/// without exceptions this aborts; use `try_make` there instead.
inline void enforce(const ConfigStatus& status) {
  if (status.ok()) return;
  config_failure(status);
}

/// Either a valid component or the status that says why it could not be built.
///
/// `value()` of an error Result is a checked failure, never undefined behaviour: it calls
/// `config_failure(error())`, i.e. throws `std::invalid_argument` naming the bad parameter, or,
/// built without exceptions, aborts.
template <class T>
class Result {
 public:
  /// A valid component.
  Result(T value) : value_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  /// An error Result. Given an ok status (a caller's mistake: there is no value to hold), it
  /// still holds an error, so that `value()` fails instead of returning nothing.
  Result(ConfigStatus error)  // NOLINT(google-explicit-constructor)
      : error_(error.ok() ? ConfigStatus{"Result", "error", 0.0, "a failed ConfigStatus"}
                          : error) {}

  /// True when the component was built.
  [[nodiscard]] bool ok() const noexcept { return value_.has_value(); }
  /// ok().
  explicit operator bool() const noexcept { return ok(); }
  /// Why the component could not be built (an ok status when it was).
  [[nodiscard]] const ConfigStatus& error() const noexcept { return error_; }
  /// The component. Precondition: ok(); otherwise `config_failure(error())`.
  [[nodiscard]] T& value() & {
    if (!value_) config_failure(error_);
    return *value_;
  }
  /// The component (const). Same precondition and failure as the other overloads.
  [[nodiscard]] const T& value() const& {
    if (!value_) config_failure(error_);
    return *value_;
  }
  /// The component, moved out. Same precondition and failure as the other overloads.
  [[nodiscard]] T&& value() && {
    if (!value_) config_failure(error_);
    return std::move(*value_);
  }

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
