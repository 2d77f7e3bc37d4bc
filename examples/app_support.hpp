#pragma once
// Support for hosm's application examples (cascade, dc_motor, two_link_arm): measures over the
// second half of a recorded trace, the metrics.csv writer (one row per law or variant, named
// columns) and the claims table. Command-line parsing and the all-or-nothing output directory
// are examples/cli.hpp's.

#include "cli.hpp"

#include <hosm/analysis/analysis.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace hosm::examples {

/// The second half of a trace, k ≥ ceil(K/2) (the window of every measure).
[[nodiscard]] inline std::span<const double> tail_half(const std::vector<double>& x) {
  return hosm::analysis::second_half(std::span<const double>(x));
}

/// max |x[k]| over the second half.
[[nodiscard]] inline double max_abs_tail(const std::vector<double>& x) {
  double m = 0;
  for (const double v : tail_half(x)) m = std::max(m, std::fabs(v));
  return m;
}

/// √(mean x[k]²) over the second half.
[[nodiscard]] inline double rms_tail(const std::vector<double>& x) {
  const auto h = tail_half(x);
  double s = 0;
  for (const double v : h) s += v * v;
  return h.empty() ? 0.0 : std::sqrt(s / static_cast<double>(h.size()));
}

/// Σ x[k]²·T over the second half: the energy ∫x² dt of a signal held over each sample.
[[nodiscard]] inline double energy_tail(const std::vector<double>& x, double T) {
  double s = 0;
  for (const double v : tail_half(x)) s += v * v * T;
  return s;
}

/// The share of the spectral energy (mean removed) of x above cutoff_hz, over the second half
/// (hosm::analysis::hf_energy_fraction: the paper's 50 Hz measure applied to x itself).
[[nodiscard]] inline double hf_tail(const std::vector<double>& x, double T, double cutoff_hz = 50) {
  return hosm::analysis::hf_energy_fraction(tail_half(x), T, cutoff_hz);
}

/// The numeric derivative (x[k+1] − x[k])/T, K − 1 samples.
[[nodiscard]] inline std::vector<double> rate_of(const std::vector<double>& x, double T) {
  std::vector<double> d;
  if (x.size() < 2) return d;
  d.reserve(x.size() - 1);
  for (std::size_t k = 0; k + 1 < x.size(); ++k) d.push_back((x[k + 1] - x[k]) / T);
  return d;
}

/// Throws a DivergedError naming `what` when any sample of x is not finite.
inline void require_finite_trace(const std::vector<double>& x, const std::string& what) {
  for (const double v : x)
    if (!std::isfinite(v)) throw DivergedError{what + " diverged (a non-finite sample); nothing written"};
}

/// One row of metrics.csv: the variant's name and its measures, in column order.
struct MetricsRow {
  std::string name;
  std::vector<double> values;
};

/// Writes metrics.csv: `first_column,columns...`, one row per variant (%.6g).
inline void write_metrics(StagedOutput& staged, const std::string& first_column,
                          const std::vector<std::string>& columns,
                          const std::vector<MetricsRow>& rows) {
  OutputFile f(staged.path("metrics.csv"));
  std::fprintf(f.get(), "%s", first_column.c_str());
  for (const auto& c : columns) std::fprintf(f.get(), ",%s", c.c_str());
  std::fprintf(f.get(), "\n");
  for (const MetricsRow& r : rows) {
    std::fprintf(f.get(), "%s", r.name.c_str());
    for (const double v : r.values) std::fprintf(f.get(), ",%.6g", v);
    std::fprintf(f.get(), "\n");
  }
  f.close();
}

/// The claims an example checks: each printed as PASS/FAIL with its measured values.
class Claims {
 public:
  /// Records and prints one claim.
  void check(const std::string& text, bool holds, const std::string& measured) {
    std::printf("  %-4s %s  [%s]\n", holds ? "PASS" : "FAIL", text.c_str(), measured.c_str());
    failed_ += holds ? 0 : 1;
  }
  /// 0 when every claim held, else 1 (the program's exit status).
  [[nodiscard]] int status() const noexcept { return failed_ == 0 ? 0 : 1; }

 private:
  int failed_ = 0;
};

/// "%.3g" of a number.
[[nodiscard]] inline std::string g3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

}  // namespace hosm::examples
