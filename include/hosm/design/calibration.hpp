#pragma once
/// @file
/// The measured constants of hosm::design's predicted bands, and the sweep they come from.
///
/// Every band is c·L·T^r. The constants below were measured, not derived: on the plant family
/// of tests/design/test_calibration.cpp (dσ/dt = f(σ, t) + b·u, f a random sum of sinusoids
/// scaled to respect the stated |ḟ| ≤ L1 and |f̈| ≤ L2, plus a σ-dependent term, b random in
/// [b_min, b_max], σ(0) ∈ [−5, 5], T log-uniform in [10⁻⁴, 10⁻²], Euler with 10 sub-steps),
/// each c is, from the ratios measured/(L·T^r) over the calibration sweep (seed and count in
/// `calibration_sweep`, `calibrated_cases`), the largest one rounded up, or for
/// twisting_sigma a value above the 99th percentile (coverages below); the property test
/// then checks the coverage on other seeds. Reproduce the sweep with
///   HOSM_PROPERTY_CASES=300 build/clang/tests/test_design_calibration "[.calibration]"
/// which prints the quantiles of every ratio and the coverage of each constant. (The gains of
/// design/components.hpp and design/controllers.hpp are part of the calibration: change one
/// and the constants must be measured again.) The family has no actuator (μ = 0) and runs in
/// double: the bands are not calibrated for μ > 0, nor for float's rounding.
/// Equations: `docs/equations.md#calibrated-bands`.

#include <array>
#include <limits>

namespace hosm::design::calibration {

/// The sweep the constants were measured on.
inline constexpr const char* calibration_sweep =
    "tests/design/test_calibration.cpp [.calibration], seed 20261216";

/// Smooth controller (eq. 14 structure): max |σ| over the second half of the run
/// ≤ smooth_sigma·(D1 + D2)·T², D1 = Bounds::design_L1(), D2 = Bounds::design_L2()
/// ((L1 + L2)/b_min without L0).
inline constexpr double smooth_sigma = 6.0;  // max 5.53 (median 1.64, p99 4.64)
/// Super-twisting controller (eq. 6 + −kσ): max |σ| ≤ super_twisting_sigma·L1/b_min·T².
inline constexpr double super_twisting_sigma = 55.0;  // max 51.7 (median 6.61, p99 45.1)
/// Twisting on du/dt (Integrated<Twisting>): max |σ| ≤ twisting_sigma·L1/b_min·T².
inline constexpr double twisting_sigma = 250.0;  // p99 244 (median 73), see below
/// Observer (eq. 12): max |σ − σ̂| ≤ observer_error·D1·T² once converged (measured so; the
/// monitor uses observer_error·(D1 + D2)·T², wider, when L2 is stated: see design::observer).
inline constexpr double observer_error = 30.0;  // max 25.6 (median 4.93, p99 21.8)
/// Filter stage 1 (eq. 16, super-twisting filter): max |f̂ − z3| ≤
/// filter_stage_error·(D1 + D2)·T once converged.
inline constexpr double filter_stage_error = 13.0;  // max 11.1 (median 4.82)
/// Filter stage 2 (eq. 16, manifold filter): max |J| ≤ filter_manifold·(D1 + D2)·T
/// once converged.
inline constexpr double filter_manifold = 0.9;  // max 0.733 (median 0.219)
/// Differentiator of order n: max |z0_k − f_k| ≤ differentiator_innovation[n]·L·T^{n+1}
/// (measured for n = 1, 2, 3; NaN, "no band", for the orders not calibrated).
inline constexpr std::array<double, 8> differentiator_innovation = {
    std::numeric_limits<double>::quiet_NaN(), 6.2, 11.0, 90.0,  // max 5.9, 10.4, 86.9
    std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
    std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};

/// Fraction of the calibration sweep's cases each band held for. Every constant but
/// twisting_sigma is at least the sweep's largest ratio (rounded up; the monitors' with about
/// 20 % to spare): all 300 cases. Twisting's reaching phase (no linear term) exceeded 40 s in
/// some cases: its constant is the 99th percentile rounded up, `twisting_coverage`. The
/// coverage on fresh cases is what the property test measures (README "Choosing gains").
inline constexpr double calibrated_coverage = 1.0;
/// Fraction of the sweep's cases twisting_sigma covers (the 99th percentile rounded up: 298 of 300).
inline constexpr double twisting_coverage = 0.993;  // ≥ 298 of 300: p99 = 244 ≤ 250
/// Number of cases of the calibration sweep.
inline constexpr int calibrated_cases = 300;

}  // namespace hosm::design::calibration
