#pragma once
/// @file
/// Accuracy order (`docs/equations.md#accuracy-order`: "the slope of log(accuracy) against log(T) over a
/// sweep of T"). Second-order sliding predicts accuracy = O(T²), a slope of about 2 (the
/// paper's headline claim: halve T and |σ| falls about fourfold).

#include "hosm/analysis/detail/validation.hpp"

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hosm::analysis {

/// A least-squares line through the points (ln T_i, ln a_i): ln a ≈ intercept + slope·ln T,
/// i.e. a ≈ e^intercept · T^slope. Natural logarithms, so `intercept` is ln c for a ≈ c·T^p.
template <std::floating_point S>
struct LogLogFit {
  S slope;      ///< the accuracy order p
  S intercept;  ///< ln c
  S r_squared;  ///< coefficient of determination of the fit in log space, in [0, 1]
};

namespace detail {

/// loglog_fit, validating under the name of the calling function.
template <std::floating_point S>
[[nodiscard]] LogLogFit<S> loglog_fit_checked(std::string_view fn, std::span<const S> periods,
                                              std::span<const S> accuracies) {
  require_min_size(fn, "periods", periods.size(), 2);
  require_same_size(fn, "periods", periods.size(), "accuracies", accuracies.size());
  require_positive_values(fn, "periods", periods);
  require_positive_values(fn, "accuracies", accuracies);

  // Logarithms taken relative to the first point (shifted data): a constant coordinate then
  // has deviations of exactly 0, and the centered sums lose less to cancellation.
  const std::size_t n = periods.size();
  const S x0 = std::log(periods[0]);
  const S y0 = std::log(accuracies[0]);
  std::vector<S> x(n);
  std::vector<S> y(n);
  S x_sum{0};
  S y_sum{0};
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = std::log(periods[i]) - x0;
    y[i] = std::log(accuracies[i]) - y0;
    x_sum += x[i];
    y_sum += y[i];
  }
  const S x_mean = x_sum / static_cast<S>(n);
  const S y_mean = y_sum / static_cast<S>(n);
  S sxx{0};
  S sxy{0};
  S syy{0};
  for (std::size_t i = 0; i < n; ++i) {
    const S dx = x[i] - x_mean;
    const S dy = y[i] - y_mean;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  if (!(sxx > S{0})) {  // all ln T_i equal: the slope is undefined
    const auto [lowest, highest] = std::ranges::minmax(periods);
    fail(fn, "periods must contain at least two distinct values, got min " + to_text(lowest) +
                 " and max " + to_text(highest));
  }
  const S slope = sxy / sxx;
  const S r_squared = syy > S{0} ? std::min(S{1}, sxy * sxy / (sxx * syy)) : S{1};
  return {slope, (y0 + y_mean) - slope * (x0 + x_mean), r_squared};
}

}  // namespace detail

/// Ordinary least squares of ln(accuracies) on ln(periods) (unweighted, every point counts
/// once; repeated periods are allowed). With x_i = ln T_i, y_i = ln a_i and centered sums
/// Sxx = Σ(x − x̄)², Sxy = Σ(x − x̄)(y − ȳ), Syy = Σ(y − ȳ)²: slope = Sxy/Sxx,
/// intercept = ȳ − slope·x̄, r_squared = Sxy²/(Sxx·Syy), which is 1 − SS_res/Syy for this fit;
/// r_squared = 1 when all accuracies are equal (Syy = 0: the horizontal line fits exactly).
/// @param periods the sample periods T_i of the sweep, finite and > 0, not all equal.
/// @param accuracies the measured accuracies (e.g. max_abs_second_half of σ) at those periods,
///        same length, finite and > 0.
/// @throws std::invalid_argument if there are fewer than 2 points, the lengths differ, a value
///         is not finite and > 0, or all periods are equal (the slope is undefined).
template <std::floating_point S>
[[nodiscard]] LogLogFit<S> loglog_fit(std::span<const S> periods, std::span<const S> accuracies) {
  return detail::loglog_fit_checked("loglog_fit", periods, accuracies);
}

/// The accuracy order (`docs/equations.md#accuracy-order`): the least-squares slope of ln(accuracy) against
/// ln(T), loglog_fit(periods, accuracies).slope. About 2 for second-order sliding.
/// @throws std::invalid_argument as loglog_fit.
template <std::floating_point S>
[[nodiscard]] S accuracy_order(std::span<const S> periods, std::span<const S> accuracies) {
  return detail::loglog_fit_checked("accuracy_order", periods, accuracies).slope;
}

/// loglog_fit of two contiguous ranges of the same sample type.
template <detail::Trace R1, detail::Trace R2>
  requires std::same_as<detail::trace_value_t<R1>, detail::trace_value_t<R2>>
[[nodiscard]] auto loglog_fit(const R1& periods, const R2& accuracies) {
  return loglog_fit(detail::as_span(periods), detail::as_span(accuracies));
}

/// accuracy_order of two contiguous ranges of the same sample type.
template <detail::Trace R1, detail::Trace R2>
  requires std::same_as<detail::trace_value_t<R1>, detail::trace_value_t<R2>>
[[nodiscard]] auto accuracy_order(const R1& periods, const R2& accuracies) {
  return accuracy_order(detail::as_span(periods), detail::as_span(accuracies));
}

}  // namespace hosm::analysis
