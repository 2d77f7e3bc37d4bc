#pragma once
/// @file
/// The family of plants hosm::design's bands are calibrated and tested on (README "Choosing
/// gains"; tests/design/test_calibration.cpp, `hosm.simulate_batch("smooth_designed", ...)`):
///
///   dσ/dt = f(t, σ) + b·u,   f(t, σ) = f0 + Σ_{j<3} a_j·sin(ω_j·t + φ_j) + γ·sin(σ),
///
/// drawn from a seed and a case index (std::mt19937_64, our own mapping to [lo, hi): the same
/// cases on every platform):
///   L1, L2 log-uniform in [0.2, 20]; T log-uniform in [1e-4, 1e-2]; b_min in [0.5, 1],
///   b_max in [1, 2], the plant's b uniform in [b_min, b_max]; σ(0) in [−5, 5];
///   f0 in [−2, 2], stated as L0 = |f0| + Σ a_j + |γ| ≥ sup|f|; ω_j log-uniform in [0.1, 10],
///   φ_j in [0, 2π), a_j random shares, then all scaled by one factor so that
///   Σ a_j·ω_j ≤ 0.9·L1 and Σ a_j·ω_j² ≤ 0.9·L2 with one of the two equal (the time part
///   uses 90 % of each bound, one of them fully);
///   γ in [−1, 1]: the σ-dependent term, whose time derivative γ·cos σ·dσ/dt vanishes on the
///   sliding set (during the reaching phase it may exceed the bounds: the bounds are stated
///   for the motion near σ = 0, where the observer and filter must track).
/// A run is 10 s of the sampled-data loop with 10 Euler sub-steps per sample and the ideal
/// actuator, measured over the second half (t ≥ 5 s).
///
/// Offline tooling: drawing a case and building its controller happen before the loop; the
/// loop itself (run_smooth, run_law) allocates nothing.
/// Equations: `docs/equations.md#gain-design`, `docs/equations.md#calibrated-bands`.

#include "hosm/actuators/ideal.hpp"
#include "hosm/design/controllers.hpp"
#include "hosm/core/explicit_euler.hpp"
#include "hosm/sim/sampled_data_loop.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <random>
#include <utility>

namespace hosm::design::family {

/// One plant of the family: the bounds a user would state for it (the design's input) and
/// the plant dσ/dt = f(t, σ) + b·u with f = f0 + Σ_{j<3} a_j·sin(ω_j·t + φ_j) + γ·sin(σ).
struct Case {
  std::uint32_t seed = 0;   ///< the seed it was drawn from (0 when given directly)
  std::int64_t index = 0;   ///< its index in that seed's sequence
  Bounds bounds{};          ///< the stated bounds (L0, L1, L2, T, b_min, b_max; mu = 0)
  double b = 1.0;           ///< the plant's input gain
  double sigma0 = 0.0;      ///< σ(0)
  double f0 = 0.0;          ///< constant part of f
  std::array<double, 3> a{};  ///< amplitudes a_j
  std::array<double, 3> w{};  ///< frequencies ω_j [rad/s]
  std::array<double, 3> p{};  ///< phases φ_j
  double gamma = 0.0;       ///< weight γ of sin(σ)

  /// f(t, σ).
  [[nodiscard]] double f(double t, double sigma) const noexcept {
    double v = f0 + gamma * std::sin(sigma);
    for (std::size_t j = 0; j < 3; ++j) v += a[j] * std::sin(w[j] * t + p[j]);
    return v;
  }
  /// Σ a_j·ω_j: the bound of the time part's first derivative.
  [[nodiscard]] double slope() const noexcept {
    return a[0] * w[0] + a[1] * w[1] + a[2] * w[2];
  }
  /// Σ a_j·ω_j²: the bound of the time part's second derivative.
  [[nodiscard]] double curvature() const noexcept {
    return a[0] * w[0] * w[0] + a[1] * w[1] * w[1] + a[2] * w[2] * w[2];
  }
};

/// The case in one line (its seed, index, bounds and f), for test messages.
inline std::ostream& operator<<(std::ostream& os, const Case& c) {
  const Bounds& B = c.bounds;
  os << "case " << c.index << " (seed " << c.seed << "): L1=" << B.L1 << " L2=" << B.L2
     << " T=" << B.T << " b in [" << B.b_min << ", " << B.b_max << "] b=" << c.b
     << " sigma0=" << c.sigma0 << " f=" << c.f0;
  for (std::size_t j = 0; j < 3; ++j)
    os << " + " << c.a[j] << "*sin(" << c.w[j] << "t+" << c.p[j] << ")";
  return os << " + " << c.gamma << "*sin(sigma)";
}

/// Case `index` of seed `seed`, independent of every other case (the mapping of the header
/// comment; a std::mt19937_64 seeded with (seed << 32) ^ index).
[[nodiscard]] inline Case draw_case(std::uint32_t seed, std::int64_t index) {
  std::mt19937_64 rng((std::uint64_t{seed} << 32) ^ static_cast<std::uint64_t>(index));
  const auto uniform = [&rng](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1p-53);
  };
  const auto log_uniform = [&uniform](double lo, double hi) {
    return std::exp(uniform(std::log(lo), std::log(hi)));
  };
  Case c;
  c.seed = seed;
  c.index = index;
  c.bounds.L1 = log_uniform(0.2, 20.0);
  c.bounds.L2 = log_uniform(0.2, 20.0);
  c.bounds.T = log_uniform(1e-4, 1e-2);
  c.bounds.b_min = uniform(0.5, 1.0);
  c.bounds.b_max = uniform(1.0, 2.0);
  c.b = uniform(c.bounds.b_min, c.bounds.b_max);
  c.sigma0 = uniform(-5.0, 5.0);
  c.f0 = uniform(-2.0, 2.0);
  for (std::size_t j = 0; j < 3; ++j) {
    c.a[j] = uniform(0.0, 1.0);
    c.w[j] = log_uniform(0.1, 10.0);
    c.p[j] = uniform(0.0, 6.283185307179586);
  }
  const double scale =
      std::min(0.9 * c.bounds.L1 / c.slope(), 0.9 * c.bounds.L2 / c.curvature());
  for (double& x : c.a) x *= scale;
  c.gamma = uniform(-1.0, 1.0);
  // L0 ≥ sup|f|, as a user who knows the disturbance's size would state it.
  c.bounds.L0 = std::abs(c.f0) + c.a[0] + c.a[1] + c.a[2] + std::abs(c.gamma);
  return c;
}

/// dσ/dt = f(t, σ) + b·u of a Case (models Plant; the case must outlive it).
class Plant {
 public:
  using scalar_type = double;  ///< double
  using state_type = double;   ///< σ
  using input_type = double;   ///< u
  using output_type = double;  ///< σ

  /// The plant of case `c` (kept by reference).
  explicit Plant(const Case& c) : c_(&c) {}
  /// σ(0).
  [[nodiscard]] double initial_state() const noexcept { return c_->sigma0; }
  /// f(t, σ) + b·u.
  [[nodiscard]] double derivative(double t, double sigma, double u) const noexcept {
    return c_->f(t, sigma) + c_->b * u;
  }
  /// σ.
  [[nodiscard]] double output(double, double sigma) const noexcept { return sigma; }
  /// f(t, σ).
  [[nodiscard]] double disturbance(double t, double sigma) const noexcept {
    return c_->f(t, sigma);
  }

 private:
  const Case* c_;
};

/// Sub-steps per sample of the family's runs.
inline constexpr int default_substeps = 10;
/// Run length of the family's runs [s]; measured over [tf/2, tf].
inline constexpr double default_tf = 10.0;

/// What one run of a designed controller on a case measured (over t ≥ tf/2 unless noted).
struct Run {
  double max_abs_sigma = 0.0;       ///< max |σ|
  double max_observer_error = 0.0;  ///< max |σ − σ̂| of the observer
  double max_stage_error = 0.0;     ///< max of the filter's stage 1 measure |f̂ − z3|
  double max_manifold = 0.0;        ///< max of the filter's stage 2 measure |J|
  bool observer_converged = false;  ///< at the end of the run
  bool filter_converged = false;    ///< at the end of the run
  bool finite = true;               ///< σ stayed finite over the whole run
};

/// Runs the designed eq. (14)-structure controller (make_smooth_controller for c.bounds) on
/// case c for `run_tf` seconds with `n_substeps` sub-steps of `Integ` per sample.
template <class Integ = ExplicitEuler>
[[nodiscard]] Run run_smooth(const Case& c, double run_tf = default_tf,
                             int n_substeps = default_substeps) {
  SampledDataLoop<Plant, SampledController<SmoothLaw<double>>, IdealActuator<double>, Integ>
      loop{Plant{c}, make_smooth_controller<double>(c.bounds), IdealActuator<double>{},
           n_substeps};
  Run r;
  loop.run(run_tf, [&](const auto& s) {
    if (!std::isfinite(s.sigma)) r.finite = false;
    if (s.time < 0.5 * run_tf) return;
    const auto& comp = compensation<double>(s.controller.law());
    r.max_abs_sigma = std::max(r.max_abs_sigma, std::abs(s.sigma));
    r.max_observer_error = std::max(r.max_observer_error, std::abs(comp.observer().error()));
    r.max_stage_error = std::max(r.max_stage_error, comp.filter().first().telemetry().convergence.measure);
    r.max_manifold = std::max(r.max_manifold, comp.filter().second().telemetry().convergence.measure);
  });
  const auto& comp = compensation<double>(loop.controller().law());
  r.observer_converged = comp.observer().telemetry().convergence.converged();
  r.filter_converged = comp.filter().telemetry().convergence.converged();
  return r;
}

/// Runs `controller` (any SampledController) on case c: max |σ| over the second half.
template <class Controller>
[[nodiscard]] Run run_law(const Case& c, Controller controller, double run_tf = default_tf) {
  SampledDataLoop loop{Plant{c}, std::move(controller), IdealActuator<double>{}, default_substeps};
  Run r;
  loop.run(run_tf, [&](const auto& s) {
    if (!std::isfinite(s.sigma)) r.finite = false;
    if (s.time >= 0.5 * run_tf) r.max_abs_sigma = std::max(r.max_abs_sigma, std::abs(s.sigma));
  });
  return r;
}

}  // namespace hosm::design::family
