#pragma once
/// @file
/// Batches of the designed eq. (14) controller on plants of the calibration family
/// (design/family.hpp): one run per row of a parameter table that holds a family Case (the
/// stated bounds and the plant), spread over std::threads. Behind the Python batch scenario
/// "smooth_designed" (`hosm.simulate_batch`, `python -m hosm.sweep --family design`).
///
/// Each row: the controller make_smooth_controller<double>(bounds) (gains of
/// smooth_controller(bounds), `docs/equations.md#gain-design`), run by family::run_smooth
/// (the loop of tests/design/test_calibration.cpp's property test: tf = 10 s by default,
/// the ideal actuator, 10 Euler sub-steps by default), measured over [tf/2, tf] and
/// compared with smooth_controller(bounds).predicted_max_abs_sigma
/// (`docs/equations.md#calibrated-bands`). A row drawn by row_of(draw_case(seed, i)) gives the
/// property test's numbers for case i, bit for bit (tests/design/test_family_batch.cpp).
///
/// Rows are independent and each is run by one thread from its own parameters only, so the
/// result does not depend on the number of threads. The loop allocates nothing. Bad parameters throw std::invalid_argument naming the
/// row, the column and its value.

#include "hosm/design/family.hpp"
#include "hosm/paper/batch.hpp"
#include "hosm/sim/loop_settings.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hosm::design::family {

/// The columns of a "smooth_designed" row, in table order: the stated bounds (L0 may be NaN,
/// "not stated"), the plant (b, σ(0), f0, a_j, ω_j, φ_j, γ) and the run length tf [s].
inline constexpr std::array<std::string_view, 20> batch_columns{
    "L0",     "L1",     "L2",   "T",    "b_min", "b_max", "b",    "sigma0", "f0", "a0",
    "a1",     "a2",     "omega0", "omega1", "omega2", "phi0", "phi1", "phi2", "gamma", "tf"};
/// Their defaults: L1 = L2 = 1, T = 10⁻³ s, b = 1, f = 0.9·sin(t), L0 = 0.9, σ(0) = 1,
/// tf = 10 s (an easy case, inside its band).
inline constexpr std::array<double, 20> batch_defaults{
    0.9, 1.0, 1.0, 1e-3, 1.0, 1.0, 1.0, 1.0, 0.0, 0.9,
    0.0, 0.0, 1.0, 1.0,  1.0, 0.0, 0.0, 0.0, 0.0, default_tf};

/// The names of BatchMetrics' members, in order.
inline constexpr std::array<std::string_view, 6> batch_metric_names{
    "max_abs_sigma", "predicted_max_abs_sigma", "inside", "observer_converged",
    "filter_converged", "diverged"};

/// What one row measured (the flags 0 or 1, as doubles for the metrics table).
struct BatchMetrics {
  /// max |σ| over [tf/2, tf]; NaN if σ left the finite numbers (diverged = 1).
  double max_abs_sigma;
  /// smooth_controller(bounds).predicted_max_abs_sigma, the calibrated band.
  double predicted_max_abs_sigma;
  /// 1 if max_abs_sigma ≤ predicted_max_abs_sigma.
  double inside;
  /// 1 if the observer's convergence monitor reported converged at the end of the run.
  double observer_converged;
  /// 1 if the filter cascade's monitor reported converged at the end of the run.
  double filter_converged;
  /// 1 if σ was not finite at some sample.
  double diverged;
};

/// The table layout (columns and defaults) of "smooth_designed".
[[nodiscard]] inline paper::BatchLayout batch_layout() noexcept {
  return {batch_columns, batch_defaults};
}

/// The row of case c (batch_columns order), run length `run_tf`.
[[nodiscard]] inline std::array<double, 20> row_of(const Case& c, double run_tf = default_tf) noexcept {
  const Bounds& B = c.bounds;
  return {B.L0,    B.L1,    B.L2,    B.T,     B.b_min, B.b_max, c.b,     c.sigma0, c.f0,  c.a[0],
          c.a[1],  c.a[2],  c.w[0],  c.w[1],  c.w[2],  c.p[0],  c.p[1],  c.p[2],   c.gamma, run_tf};
}

/// The case of a row and its run length, checked: every column finite (L0 also NaN), b > 0,
/// tf > 0, and the bounds as design::check requires them for smooth_controller.
/// @throws std::invalid_argument "hosm::smooth_designed: parameter '<column>' ..." or the
///         design::Bounds message naming the bound.
[[nodiscard]] inline Case case_of(std::span<const double> values, double& run_tf) {
  if (values.size() != batch_columns.size())
    throw std::invalid_argument("simulate_batch: a row of scenario 'smooth_designed' has " +
                                std::to_string(batch_columns.size()) + " columns, got " +
                                std::to_string(values.size()));
  constexpr const char* who = "smooth_designed";
  for (std::size_t j = 0; j < values.size(); ++j) {
    if (j == 0 && std::isnan(values[j])) continue;  // L0 not stated
    enforce(config::finite(who, batch_columns[j].data(), values[j]));
  }
  Case c;
  c.bounds.L0 = values[0];
  c.bounds.L1 = values[1];
  c.bounds.L2 = values[2];
  c.bounds.T = values[3];
  c.bounds.b_min = values[4];
  c.bounds.b_max = values[5];
  c.b = values[6];
  c.sigma0 = values[7];
  c.f0 = values[8];
  for (std::size_t j = 0; j < 3; ++j) {
    c.a[j] = values[9 + j];
    c.w[j] = values[12 + j];
    c.p[j] = values[15 + j];
  }
  c.gamma = values[18];
  run_tf = values[19];
  enforce(check(c.bounds, {.L1 = true, .L2 = true}));
  enforce(config::positive(who, "b", c.b));
  enforce(config::positive(who, "tf", run_tf));
  return c;
}

/// One row: the designed controller on the row's case for its tf, with `substeps` sub-steps
/// of `Integ` per sample. With `dry`, only checks the row (and the loop's timing and horizon)
/// and returns zeros.
/// @throws std::invalid_argument naming the column (case_of, check_loop_timing,
///         check_loop_horizon).
template <class Integ = ExplicitEuler>
[[nodiscard]] BatchMetrics run_batch_row(std::span<const double> values, int substeps,
                                         bool dry = false) {
  double run_tf = default_tf;
  const Case c = case_of(values, run_tf);
  enforce(check_loop_timing(c.bounds.T, substeps));
  enforce(check_loop_horizon(c.bounds.T, substeps, run_tf));
  const double band = smooth_controller(c.bounds).predicted_max_abs_sigma;
  if (dry) return {};
  const Run r = run_smooth<Integ>(c, run_tf, substeps);
  const double sigma = r.finite ? r.max_abs_sigma : std::numeric_limits<double>::quiet_NaN();
  return {sigma,
          band,
          r.finite && sigma <= band ? 1.0 : 0.0,
          r.observer_converged ? 1.0 : 0.0,
          r.filter_converged ? 1.0 : 0.0,
          r.finite ? 0.0 : 1.0};
}

/// Checks every row of `table` (row-major, rows × batch_columns.size()) without running any.
/// @throws std::invalid_argument "row i: <what>" for the first bad row, or for a table whose
///         size is not a multiple of the row width.
inline void check_batch(std::span<const double> table, int substeps) {
  const std::size_t width = batch_columns.size();
  if (table.size() % width != 0)
    throw std::invalid_argument("simulate_batch: the table must have " + std::to_string(width) +
                                " columns");
  for (std::size_t i = 0; i < table.size() / width; ++i) {
    try {
      (void)run_batch_row(table.subspan(i * width, width), substeps, true);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("row " + std::to_string(i) + ": " + e.what());
    }
  }
}

/// Runs every row of `table` into `out` (one BatchMetrics per row) on `threads` std::threads
/// (0: hardware_concurrency); `out` does not depend on `threads`. Every row is checked
/// (check_batch) before any is run.
/// @throws std::invalid_argument as check_batch, or for an `out` of the wrong size.
template <class Integ = ExplicitEuler>
void run_batch(std::span<const double> table, int substeps, std::span<BatchMetrics> out,
               unsigned threads = 0) {
  const std::size_t width = batch_columns.size();
  if (table.size() % width != 0 || table.size() / width != out.size())
    throw std::invalid_argument("simulate_batch: the table must have " + std::to_string(width) +
                                " columns and one row per result");
  check_batch(table, substeps);
  paper::detail::for_each_row(out.size(), threads, [&](std::size_t i) {
    out[i] = run_batch_row<Integ>(table.subspan(i * width, width), substeps);
  });
}

/// Rows first … first + n − 1 of seed `seed` (row_of(draw_case(seed, i))), row-major, into
/// `table` (n × batch_columns.size()).
inline void draw_rows(std::uint32_t seed, std::int64_t first, std::span<double> table) {
  const std::size_t width = batch_columns.size();
  for (std::size_t i = 0; i < table.size() / width; ++i) {
    const auto row = row_of(draw_case(seed, first + static_cast<std::int64_t>(i)));
    for (std::size_t j = 0; j < width; ++j) table[i * width + j] = row[j];
  }
}

}  // namespace hosm::design::family
