// design_gains: gains for the smooth controller (the eq. 14 structure) and for super-twisting
// from the bounds you can state, with the conditions they satisfy and the predicted accuracy,
// then a check on a random plant within those bounds.
//
//   design_gains --L1 BOUND --L2 BOUND --T PERIOD [--L0 BOUND] [--mu TAU] [--b-min B]
//                [--b-max B] [--seed N] [--tf SECONDS]
//
//   --L1     bound on |df/dt| near the sliding set          (required, > 0)
//   --L2     bound on |d²f/dt²|                             (required, > 0)
//   --T      sample period [s]                              (required, > 0)
//   --L0     bound on |f| (optional): integral gains reach it within 1 s
//   --mu     actuator time constant [s], (mu·s + 1)^-2      (default 0: none)
//   --b-min, --b-max   band of the input gain b in dσ/dt = f + b·u   (default 1, 1)
//   --seed   which random plant to simulate                 (default 1)
//   --tf     simulated time [s]                             (default 10)
//
// Prints a table of every gain with its condition, both sides, the margin and the source;
// the predicted bands; then simulates both designed controllers on
//   dσ/dt = f0 + Σ a_j·sin(ω_j·t + φ_j) + γ·sin σ + b·u
// (three sinusoids scaled to use 90 % of L1 and L2, b in the band, σ(0) in [−5, 5]) and
// prints max |σ| over [tf/2, tf] against the prediction, and the convergence monitors.
// Exit status 0 when the smooth controller's max |σ| is within its predicted band and its
// observer and filter report converged, 1 otherwise, 2 on bad input (one line on stderr).
// The bands are calibrated for mu = 0; with mu > 0 the table says so and the run is not
// judged against them.

#include "cli.hpp"

#include <hosm/design/design.hpp>
#include <hosm/hosm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

namespace {

namespace ex = hosm::examples;
namespace design = hosm::design;

constexpr const char* program = "design_gains";

void print_help() {
  std::printf(
      "Usage: design_gains --L1 BOUND --L2 BOUND --T PERIOD [options]\n"
      "Designs the smooth (eq. 14 structure) and super-twisting controllers for\n"
      "d(sigma)/dt = f + b*u with |f'| <= L1, |f''| <= L2, sampled at T, prints the gains,\n"
      "their conditions and the predicted band, then simulates both on a random plant.\n"
      "  --L1 BOUND        bound on |df/dt| (> 0)\n"
      "  --L2 BOUND        bound on |d2f/dt2| (> 0)\n"
      "  --T PERIOD        sample period in s (> 0)\n"
      "  --L0 BOUND        bound on |f| (>= 0, optional; default: L0 of the random plant)\n"
      "  --mu TAU          actuator time constant in s (>= 0, default 0)\n"
      "  --b-min B         smallest input gain (> 0, default 1)\n"
      "  --b-max B         largest input gain (>= b-min, default 1)\n"
      "  --seed N          random plant (1 ... 1000000000, default 1)\n"
      "  --tf SECONDS      simulated time (> 0, default 10)\n"
      "  --help            this text\n");
}

struct Options {
  design::Bounds bounds;
  int seed = 1;
  double tf = 10.0;
};

Options parse(int argc, char** argv, bool& help) {
  const ex::CommandLine cl(argc, argv, {"L0", "L1", "L2", "T", "mu", "b-min", "b-max", "seed", "tf"},
                           {"help"});
  help = cl.has("help");
  Options o;
  if (help) return o;
  for (const char* required : {"L1", "L2", "T"})
    if (!cl.has(required)) throw ex::UsageError{"--" + std::string(required) + " is required"};
  o.bounds.L1 = ex::parse_positive("L1", *cl.last("L1"));
  o.bounds.L2 = ex::parse_positive("L2", *cl.last("L2"));
  o.bounds.T = ex::parse_positive("T", *cl.last("T"));
  if (const auto v = cl.last("L0")) {
    o.bounds.L0 = ex::parse_finite("L0", *v);
    if (o.bounds.L0 < 0.0) throw ex::UsageError{"--L0 must be >= 0, got '" + *v + "'"};
  }
  if (const auto v = cl.last("mu")) {
    o.bounds.mu = ex::parse_finite("mu", *v);
    if (o.bounds.mu < 0.0) throw ex::UsageError{"--mu must be >= 0, got '" + *v + "'"};
  }
  if (const auto v = cl.last("b-min")) o.bounds.b_min = ex::parse_positive("b-min", *v);
  if (const auto v = cl.last("b-max")) o.bounds.b_max = ex::parse_positive("b-max", *v);
  if (o.bounds.b_max < o.bounds.b_min)
    throw ex::UsageError{"--b-max must be >= --b-min, got " + ex::to_text(o.bounds.b_max) +
                         " < " + ex::to_text(o.bounds.b_min)};
  if (o.bounds.T > 0.1) throw ex::UsageError{"--T must be at most 0.1 s, got '" + *cl.last("T") + "'"};
  if (const auto v = cl.last("seed")) o.seed = ex::parse_count("seed", *v, 1000000000L);
  if (const auto v = cl.last("tf")) o.tf = ex::parse_positive("tf", *v);
  if (o.tf / o.bounds.T > 1e8)
    throw ex::UsageError{"--tf/--T must be at most 1e8 samples, got " + ex::to_text(o.tf / o.bounds.T)};
  return o;
}

void print_conditions(const char* part, const design::Condition* c, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    char margin[32] = "        -";  // no relative margin over a bound of 0
    if (c[i].bound != 0.0) std::snprintf(margin, sizeof margin, "%8.1f%%", 100.0 * c[i].margin());
    std::printf("  %-15s %-58s %11.4g %s %-11.4g %9s  %s  [%s]\n", part, c[i].text, c[i].value,
                c[i].upper ? "< " : (c[i].strict ? "> " : ">="), c[i].bound, margin,
                c[i].holds() ? "holds" : "FAILS", c[i].source);
  }
}

/// A plant of the family within the bounds (as include/hosm/design/family.hpp draws them).
struct RandomPlant {
  using scalar_type = double;
  using state_type = double;
  using input_type = double;
  using output_type = double;

  double b = 1.0, sigma0 = 0.0, f0 = 0.0, gamma = 0.0;
  std::array<double, 3> a{}, w{}, p{};

  RandomPlant(const design::Bounds& bounds, int seed) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    const auto uniform = [&rng](double lo, double hi) {
      return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1p-53);
    };
    b = uniform(bounds.b_min, bounds.b_max);
    sigma0 = uniform(-5.0, 5.0);
    f0 = uniform(-2.0, 2.0);
    double slope = 0.0, curvature = 0.0;
    for (std::size_t j = 0; j < 3; ++j) {
      a[j] = uniform(0.0, 1.0);
      w[j] = std::exp(uniform(std::log(0.1), std::log(10.0)));
      p[j] = uniform(0.0, 6.283185307179586);
      slope += a[j] * w[j];
      curvature += a[j] * w[j] * w[j];
    }
    const double scale = std::min(0.9 * bounds.L1 / slope, 0.9 * bounds.L2 / curvature);
    for (double& x : a) x *= scale;
    gamma = uniform(-1.0, 1.0);
    // With L0 stated, keep sup|f| ≤ |f0| + Σ a_j + |γ| within it.
    if (bounds.L0 == bounds.L0 && magnitude() > bounds.L0) {
      const double shrink = bounds.L0 / magnitude();
      f0 *= shrink;
      gamma *= shrink;
      for (double& x : a) x *= shrink;
    }
  }
  /// |f0| + Σ a_j + |γ| ≥ sup|f|.
  [[nodiscard]] double magnitude() const noexcept {
    return std::abs(f0) + a[0] + a[1] + a[2] + std::abs(gamma);
  }
  [[nodiscard]] double f(double t, double sigma) const noexcept {
    double v = f0 + gamma * std::sin(sigma);
    for (std::size_t j = 0; j < 3; ++j) v += a[j] * std::sin(w[j] * t + p[j]);
    return v;
  }
  [[nodiscard]] double initial_state() const noexcept { return sigma0; }
  [[nodiscard]] double derivative(double t, double sigma, double u) const noexcept {
    return f(t, sigma) + b * u;
  }
  [[nodiscard]] double output(double, double sigma) const noexcept { return sigma; }
};

/// max |σ| over [tf/2, tf] of `controller` on `plant`, with the actuator for mu > 0.
template <class Controller, class Visit>
double simulate(const RandomPlant& plant, Controller controller, const Options& o,
                Visit&& at_end) {
  double worst = 0.0;
  const auto record = [&](const auto& s) {
    if (s.time >= 0.5 * o.tf) worst = std::max(worst, std::abs(s.sigma));
  };
  if (o.bounds.mu > 0.0) {
    hosm::SampledDataLoop loop{plant, std::move(controller),
                               hosm::SecondOrderLag<double>{o.bounds.mu}, 10};
    loop.run(o.tf, record);
    at_end(loop.controller());
  } else {
    hosm::SampledDataLoop loop{plant, std::move(controller), hosm::IdealActuator<double>{}, 10};
    loop.run(o.tf, record);
    at_end(loop.controller());
  }
  return worst;
}

int run(int argc, char** argv) {
  bool help = false;
  const Options o = parse(argc, argv, help);
  if (help) {
    print_help();
    return 0;
  }
  const RandomPlant plant(o.bounds, o.seed);
  design::Bounds b = o.bounds;
  const bool l0_given = b.L0 == b.L0;
  if (!l0_given) b.L0 = plant.magnitude();  // as the family states it (README "Choosing gains")
  const auto smooth = design::smooth_controller(b);  // throws (status 2) on bad bounds
  const auto st = design::super_twisting(b);

  std::printf("bounds: L0 = %g%s, L1 = %g, L2 = %g, T = %g s, mu = %g s, b in [%g, %g]\n\n",
              b.L0, l0_given ? "" : " (not given: the random plant's)", b.L1, b.L2, b.T, b.mu,
              b.b_min, b.b_max);
  std::printf("smooth controller (eq. 14 structure): u = -k*sigma - alpha1*sig(sigma)^1/2 - "
              "alpha0*int sig(sigma)^1/3 - f_smooth\n");
  std::printf("  %-8s %-11.5g %-8s %-11.5g %-8s %-11.5g\n", "k", smooth.k, "alpha1",
              smooth.alpha1, "alpha0", smooth.alpha0);
  std::printf("  %-8s %-11.5g %-8s %-11.5g   (observer, eq. 12)\n", "rho1", smooth.observer.rho1,
              "rho0", smooth.observer.rho0);
  std::printf("  %-8s %-11.5g %-8s %-11.5g %-8s %-11.5g %-8s %-11.5g %-8s %-11.5g   (filter, eq. 16)\n",
              "lambda1", smooth.filter.lambda1, "lambda0", smooth.filter.lambda0, "c",
              smooth.filter.manifold_gain, "k1", smooth.filter.k1, "k2", smooth.filter.k2);
  std::printf("super-twisting (eq. 6 with -k*sigma): u = -k*sigma - rho1*sig(sigma)^1/2 - "
              "rho0*int sign(sigma)\n");
  std::printf("  %-8s %-11.5g %-8s %-11.5g %-8s %-11.5g\n\n", "k", st.k, "rho1", st.rho1, "rho0",
              st.rho0);

  std::printf("  %-15s %-58s %11s    %-11s %9s  %s\n", "part", "condition", "gain side",
              "bound", "margin", "       source");
  print_conditions("smooth", smooth.conditions.data(), smooth.conditions.size());
  print_conditions("observer", smooth.observer.conditions.data(), smooth.observer.conditions.size());
  print_conditions("filter", smooth.filter.conditions.data(), smooth.filter.conditions.size());
  print_conditions("super-twisting", st.conditions.data(), st.conditions.size());

  const bool calibrated = b.mu == 0.0;
  std::printf("\npredicted max |sigma| (c*L*T^r, calibrated on %d cases, coverage %.1f%%%s):\n",
              design::calibration::calibrated_cases,
              100.0 * design::calibration::calibrated_coverage,
              calibrated ? "" : "; NOT calibrated for mu > 0");
  std::printf("  smooth          %.3g  (c = %g, L = (L1+L2)/b_min = %g, r = 2)\n",
              smooth.predicted_max_abs_sigma, smooth.sigma_band.c, smooth.sigma_band.L);
  std::printf("  super-twisting  %.3g  (c = %g, L = L1/b_min = %g, r = 2)\n",
              st.predicted_max_abs_sigma, st.sigma_band.c, st.sigma_band.L);
  std::printf("  monitors: |sigma - sigma_hat| <= %.3g, |f_hat - z3| <= %.3g, |J| <= %.3g, "
              "each for %lld samples\n\n",
              smooth.observer.rule.tolerance, smooth.filter.stage_rule.tolerance,
              smooth.filter.manifold_rule.tolerance,
              static_cast<long long>(smooth.observer.rule.hold_samples));

  std::printf("random plant (seed %d): b = %.4g, sigma(0) = %.4g, f = %.4g", o.seed, plant.b,
              plant.sigma0, plant.f0);
  for (std::size_t j = 0; j < 3; ++j)
    std::printf(" + %.4g*sin(%.4g t + %.4g)", plant.a[j], plant.w[j], plant.p[j]);
  std::printf(" + %.4g*sin(sigma)\n", plant.gamma);

  bool observer_ok = false, filter_ok = false;
  const double smooth_measured =
      simulate(plant, design::make_smooth_controller<double>(b), o, [&](const auto& c) {
        const auto& comp = design::compensation<double>(c.law());
        observer_ok = comp.observer().telemetry().convergence.converged();
        filter_ok = comp.filter().telemetry().convergence.converged();
      });
  const double st_measured =
      simulate(plant, design::make_super_twisting_controller<double>(b), o, [](const auto&) {});
  std::printf("%-16s %14s %14s  %s\n", "controller", "measured", "predicted", "");
  std::printf("%-16s %14.4g %14.4g  %s\n", "smooth", smooth_measured,
              smooth.predicted_max_abs_sigma,
              smooth_measured <= smooth.predicted_max_abs_sigma ? "within" : "OUTSIDE");
  std::printf("%-16s %14.4g %14.4g  %s\n", "super-twisting", st_measured,
              st.predicted_max_abs_sigma,
              st_measured <= st.predicted_max_abs_sigma ? "within" : "OUTSIDE");
  std::printf("smooth controller's monitors at t = %g s: observer %s, filter %s\n", o.tf,
              observer_ok ? "converged" : "NOT converged", filter_ok ? "converged" : "NOT converged");
  if (!calibrated) return 0;
  return smooth_measured <= smooth.predicted_max_abs_sigma && observer_ok && filter_ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return ex::run_main(program, [&] { return run(argc, argv); });
}
