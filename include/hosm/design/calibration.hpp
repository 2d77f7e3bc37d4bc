#pragma once
/// @file
/// The measured constants of hosm::design's predicted bands, and the sweep they come from.
///
/// Every band is c·L·T^r. The constants below were measured, not derived: on the plant family
/// of tests/design/test_calibration.cpp (dσ/dt = f(σ, t) + b·u, f a random sum of sinusoids
/// scaled to respect the stated |ḟ| ≤ L1 and |f̈| ≤ L2, plus a σ-dependent term, b random in
/// [b_min, b_max], σ(0) ∈ [−5, 5], T log-uniform in [10⁻⁴, 10⁻²], Euler with 10 sub-steps),
/// each c is the largest ratio measured/(L·T^r) over the calibration sweep (seed and count in
/// `calibration_sweep`), rounded up; the property test then checks the coverage on other
/// seeds. Reproduce the sweep with
///   HOSM_PROPERTY_CASES=2000 build/clang/tests/test_design_calibration "[.calibration]"
/// which prints the quantiles of every ratio.

#include <array>
#include <limits>

namespace hosm::design::calibration {

/// The sweep the constants were measured on.
inline constexpr const char* calibration_sweep =
    "tests/design/test_calibration.cpp [.calibration], seed 20261216";

/// Smooth controller (eq. 14 structure): max |σ| over the second half of the run
/// ≤ smooth_sigma·(L1 + L2)/b_min·T².
inline constexpr double smooth_sigma = 220.0;  // max 206 (median 1.66, p99 16.9)
/// Super-twisting controller (eq. 6 + −kσ): max |σ| ≤ super_twisting_sigma·L1/b_min·T².
inline constexpr double super_twisting_sigma = 30.0;  // max 28.0 (median 6.8)
/// Twisting on du/dt (Integrated<Twisting>): max |σ| ≤ twisting_sigma·L1/b_min·T².
inline constexpr double twisting_sigma = 250.0;  // p99 244 (median 73), see below
/// Observer (eq. 12): max |σ − σ̂| ≤ observer_error·L1/b_min·T² once converged.
inline constexpr double observer_error = 100.0;  // max 95.3 (median 5.05)
/// Filter stage 1 (eq. 16, super-twisting filter): max |f̂ − z3| ≤
/// filter_stage_error·(L1 + L2)/b_min·T once converged.
inline constexpr double filter_stage_error = 13.0;  // max 12.1 (median 5.3)
/// Filter stage 2 (eq. 16, manifold filter): max |J| ≤ filter_manifold·(L1 + L2)/b_min·T
/// once converged.
inline constexpr double filter_manifold = 0.75;  // max 0.703 (median 0.211)
/// Differentiator of order n: max |z0_k − f_k| ≤ differentiator_innovation[n]·L·T^{n+1}
/// (measured for n = 1, 2, 3; NaN, "no band", for the orders not calibrated).
inline constexpr std::array<double, 8> differentiator_innovation = {
    std::numeric_limits<double>::quiet_NaN(), 6.2, 11.0, 90.0,  // max 5.9, 10.4, 86.9
    std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
    std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};

/// Fraction of the calibration sweep's cases each band held for: every constant but
/// twisting_sigma is the sweep's largest ratio rounded up, so 1 (all 300 cases). Twisting's
/// reaching phase (no linear term) exceeded 40 s in some cases: its constant is the 99th
/// percentile rounded up, and its coverage is `twisting_coverage`.
inline constexpr double calibrated_coverage = 1.0;
inline constexpr double twisting_coverage = 0.993;  // ≥ 298 of 300: p99 = 244 ≤ 250
/// Number of cases of the calibration sweep.
inline constexpr int calibrated_cases = 300;

}  // namespace hosm::design::calibration
