#pragma once
// The family of plants hosm::design is calibrated and tested on (README "Choosing gains"):
//
//   dσ/dt = f(t, σ) + b·u,   f(t, σ) = f0 + Σ_{j<3} a_j·sin(ω_j·t + φ_j) + γ·sin(σ),
//
// drawn from a seed and a case index (std::mt19937_64, our own mapping to [lo, hi): the same
// cases on every platform):
//   L1, L2 log-uniform in [0.2, 20]; T log-uniform in [1e-4, 1e-2]; b_min in [0.5, 1],
//   b_max in [1, 2], the plant's b uniform in [b_min, b_max]; σ(0) in [−5, 5];
//   f0 in [−2, 2], stated as L0 = |f0| + Σ a_j + |γ| ≥ sup|f|; ω_j log-uniform in [0.1, 10], φ_j in [0, 2π), a_j random shares, then all
//   scaled by one factor so that Σ a_j·ω_j ≤ 0.9·L1 and Σ a_j·ω_j² ≤ 0.9·L2 with one of the
//   two equal (the time part uses 90 % of each bound, one of them fully);
//   γ in [−1, 1]: the σ-dependent term, whose time derivative γ·cos σ·dσ/dt vanishes on the
//   sliding set (during the reaching phase it may exceed the bounds: the bounds are stated
//   for the motion near σ = 0, where the observer and filter must track).
#include <hosm/design/design.hpp>
#include <hosm/hosm.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <ostream>
#include <random>

namespace hosm::testing {

struct FamilyCase {
  std::uint32_t seed = 0;
  std::int64_t index = 0;
  design::Bounds bounds{};
  double b = 1.0;
  double sigma0 = 0.0;
  double f0 = 0.0;
  std::array<double, 3> a{}, w{}, p{};
  double gamma = 0.0;

  [[nodiscard]] double f(double t, double sigma) const noexcept {
    double v = f0 + gamma * std::sin(sigma);
    for (std::size_t j = 0; j < 3; ++j) v += a[j] * std::sin(w[j] * t + p[j]);
    return v;
  }
  /// Σ a_j·ω_j and Σ a_j·ω_j²: the bounds of the time part's first two derivatives.
  [[nodiscard]] double slope() const noexcept {
    return a[0] * w[0] + a[1] * w[1] + a[2] * w[2];
  }
  [[nodiscard]] double curvature() const noexcept {
    return a[0] * w[0] * w[0] + a[1] * w[1] * w[1] + a[2] * w[2] * w[2];
  }
};

inline std::ostream& operator<<(std::ostream& os, const FamilyCase& c) {
  const auto& B = c.bounds;
  os << "case " << c.index << " (seed " << c.seed << "): L1=" << B.L1 << " L2=" << B.L2
     << " T=" << B.T << " b in [" << B.b_min << ", " << B.b_max << "] b=" << c.b
     << " sigma0=" << c.sigma0 << " f=" << c.f0;
  for (std::size_t j = 0; j < 3; ++j)
    os << " + " << c.a[j] << "*sin(" << c.w[j] << "t+" << c.p[j] << ")";
  return os << " + " << c.gamma << "*sin(sigma)";
}

/// Case `index` of seed `seed`, independent of every other case.
[[nodiscard]] inline FamilyCase draw_family_case(std::uint32_t seed, std::int64_t index) {
  std::mt19937_64 rng((std::uint64_t{seed} << 32) ^ static_cast<std::uint64_t>(index));
  const auto uniform = [&rng](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1p-53);
  };
  const auto log_uniform = [&uniform](double lo, double hi) {
    return std::exp(uniform(std::log(lo), std::log(hi)));
  };
  FamilyCase c;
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

/// HOSM_PROPERTY_CASES, or `fallback`.
[[nodiscard]] inline std::int64_t property_case_count(std::int64_t fallback) {
  const char* text = std::getenv("HOSM_PROPERTY_CASES");
  if (text == nullptr || *text == '\0') return fallback;
  const long long n = std::strtoll(text, nullptr, 10);
  return n > 0 ? n : fallback;
}

/// dσ/dt = f(t, σ) + b·u (Plant).
class FamilyPlant {
 public:
  using scalar_type = double;
  using state_type = double;
  using input_type = double;
  using output_type = double;

  explicit FamilyPlant(const FamilyCase& c) : c_(&c) {}
  [[nodiscard]] double initial_state() const noexcept { return c_->sigma0; }
  [[nodiscard]] double derivative(double t, double sigma, double u) const noexcept {
    return c_->f(t, sigma) + c_->b * u;
  }
  [[nodiscard]] double output(double, double sigma) const noexcept { return sigma; }
  [[nodiscard]] double disturbance(double t, double sigma) const noexcept {
    return c_->f(t, sigma);
  }

 private:
  const FamilyCase* c_;
};

/// Sub-steps per sample and run length of the family's runs.
inline constexpr int family_substeps = 10;
inline constexpr double family_tf = 10.0;

/// What one run of a designed controller on a case measured (over t ≥ tf/2 unless noted).
struct FamilyRun {
  double max_abs_sigma = 0.0;
  double max_observer_error = 0.0;
  double max_stage_error = 0.0;
  double max_manifold = 0.0;
  bool observer_converged = false;  ///< at the end of the run
  bool filter_converged = false;
  bool finite = true;
};

/// Runs the designed smooth controller (make_smooth_controller) on case c.
[[nodiscard]] inline FamilyRun run_smooth(const FamilyCase& c, double tf = family_tf) {
  auto controller = design::make_smooth_controller<double>(c.bounds);
  SampledDataLoop loop{FamilyPlant{c}, controller, IdealActuator<double>{}, family_substeps};
  FamilyRun r;
  loop.run(tf, [&](const auto& s) {
    if (!std::isfinite(s.sigma)) r.finite = false;
    if (s.time < 0.5 * tf) return;
    const auto& comp = design::compensation<double>(s.controller.law());
    r.max_abs_sigma = std::max(r.max_abs_sigma, std::abs(s.sigma));
    r.max_observer_error = std::max(r.max_observer_error, std::abs(comp.observer().error()));
    r.max_stage_error = std::max(r.max_stage_error, comp.filter().first().convergence().measure);
    r.max_manifold = std::max(r.max_manifold, comp.filter().second().convergence().measure);
  });
  const auto& comp = design::compensation<double>(loop.controller().law());
  r.observer_converged = comp.observer().convergence().converged();
  r.filter_converged = comp.filter().convergence().converged();
  return r;
}

/// Runs a designed controller `controller` (any SampledController) on case c: max |σ| over
/// the second half.
template <class Controller>
[[nodiscard]] inline FamilyRun run_law(const FamilyCase& c, Controller controller,
                                       double tf = family_tf) {
  SampledDataLoop loop{FamilyPlant{c}, std::move(controller), IdealActuator<double>{},
                       family_substeps};
  FamilyRun r;
  loop.run(tf, [&](const auto& s) {
    if (!std::isfinite(s.sigma)) r.finite = false;
    if (s.time >= 0.5 * tf) r.max_abs_sigma = std::max(r.max_abs_sigma, std::abs(s.sigma));
  });
  return r;
}

}  // namespace hosm::testing
