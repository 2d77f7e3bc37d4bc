// accuracy_order: the paper's headline claim, |σ| = O(T²) for second-order sliding, measured,
// over the paper's range of T and asymptotically.
//
//   accuracy_order [--out DIR] [--integrator euler|rk4] [--substeps N] [--tf SECONDS]
//                  [--asymptotic-full | --no-asymptotic] [--asymptotic-tf SECONDS]
//                  [--asymptotic-substeps N]
//
// Sweeps the sample period T over {4, 2, 1, 0.5, 0.25}·10⁻³ s with τ = T/N (N = 100) for the
// smooth law (eq. 14, scenario `smooth`), super-twisting (eq. 19, `super_twisting`) and the
// first-order law of eq. (4) for contrast (`first_order`), each over the paper's run length,
// and writes into DIR (default ./paper-output):
//   accuracy_order.csv         scenario,T,max_abs_sigma   (max |σ| over [tf/2, tf])
//   accuracy_order_slopes.csv  scenario,slope             (least squares, log-log)
// then prints the slopes against the paper's claims with PASS/FAIL.
//
// Then the asymptotic sweep (hosm/paper/accuracy_chain.hpp): smooth, smooth_no_filter,
// smooth_levant_filter and super_twisting with RK4 (2 sub-steps), 120 s runs (measures over [60, 120] s), T = 4e-3·4⁻ⁱ
// down to 3.9e-6 s (--asymptotic-full: every octave, 4e-3·2⁻ⁱ), the chain of quantities
// (observer error, filter stages, max|dε/dt|, max|σ|), and writes
//   accuracy_order_asymptotic.csv         scenario,quantity,T_min,T_max,slope  (per range)
//   accuracy_order_asymptotic_points.csv  scenario,quantity,T,value
// and prints the asymptotic claims with PASS/FAIL. The log-log figures (accuracy_order.png,
// accuracy_order_asymptotic.png) are drawn by examples/plot_paper.py.

#include "cli.hpp"

#include "hosm/controllers/stability.hpp"
#include "hosm/paper/accuracy_chain.hpp"
#include "hosm/paper/scenarios.hpp"
#include "hosm/core/explicit_euler.hpp"
#include "hosm/sim/rk4.hpp"

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <future>
#include <optional>
#include <string>
#include <vector>

namespace {

namespace hp = hosm::paper;
namespace ex = hosm::examples;
using S = double;

constexpr const char* program = "accuracy_order";

void print_help() {
  std::printf(
      "Usage: accuracy_order [options]\n"
      "Sweeps T over {4, 2, 1, 0.5, 0.25}e-3 s (tau = T/N) for smooth, super_twisting and\n"
      "first_order, writes accuracy_order.csv and accuracy_order_slopes.csv into DIR and\n"
      "checks the accuracy-order claims.\n"
      "\n"
      "  --out DIR            output directory (default: paper-output)\n"
      "  --integrator NAME    euler | rk4, the plant integrator (default: euler)\n"
      "  --substeps N         plant sub-steps per sample (default: 100)\n"
      "  --tf SECONDS         run length for every law, >= 0.016 (default: the paper's,\n"
      "                       10 s for smooth and first_order, 20 s for super_twisting)\n"
      "\n"
      "Then the asymptotic sweep of smooth, smooth_no_filter, smooth_levant_filter and\n"
      "super_twisting (RK4),\n"
      "written to accuracy_order_asymptotic.csv and accuracy_order_asymptotic_points.csv:\n"
      "  --asymptotic-full    every octave 4e-3*2^-i, i = 0..10 (default: every second one,\n"
      "                       4e-3*4^-i, i = 0..5); both end at 3.9e-6 s\n"
      "  --asymptotic-tf S    run length of the asymptotic sweep, >= 1 (default: 120 s)\n"
      "  --asymptotic-substeps N  RK4 sub-steps per sample (default: 2)\n"
      "  --no-asymptotic      skip the asymptotic sweep\n"
      "  --help               this text\n"
      "\n"
      "Numbers are decimal literals (no hex, no '+', no spaces). A run may have at most\n"
      "1e7 samples and 2e8 plant sub-steps (samples x substeps).\n"
      "Exit status: 0 done, 2 bad option (nothing written), 3 I/O error, 4 a run\n"
      "diverged (nothing written). Files are written to DIR/.partial-XXXXXX and renamed\n"
      "into DIR only when every run succeeded.\n");
}

struct Options {
  std::filesystem::path out = "paper-output";
  int substeps = 100;
  std::optional<S> tf;
  bool rk4 = false;
  bool asymptotic = true;
  bool asymptotic_full = false;
  hp::AsymptoticSettings asymptotic_settings{};
};

Options parse(int argc, char** argv, bool& help) {
  const ex::CommandLine cl(argc, argv,
                           {"out", "integrator", "substeps", "tf", "asymptotic-tf",
                            "asymptotic-substeps"},
                           {"help", "asymptotic-full", "no-asymptotic"});
  Options o;
  help = cl.has("help");
  if (const auto v = cl.last("out")) o.out = ex::parse_out_dir(*v);
  if (const auto v = cl.last("integrator")) {
    if (*v == "rk4") {
      o.rk4 = true;
    } else if (*v != "euler") {
      throw ex::UsageError{"--integrator must be euler or rk4, got " + ex::quote_arg(*v)};
    }
  }
  if (const auto v = cl.last("substeps")) o.substeps = ex::parse_count("substeps", *v, 1000000);
  if (const auto v = cl.last("tf")) {
    o.tf = ex::parse_positive("tf", *v);
    // Four samples of the longest period at least, so every run has a second half.
    if (*o.tf < 4.0 * hp::accuracy_sweep_periods.front())
      throw ex::UsageError{"--tf must be at least " +
                           ex::to_text(4.0 * hp::accuracy_sweep_periods.front()) + " s, got " +
                           ex::quote_arg(*v)};
    if (*o.tf > 1000.0) throw ex::UsageError{"--tf must be at most 1000 s, got " + ex::quote_arg(*v)};
  }
  // Every run of the sweep within the ceilings, before anything is computed.
  for (const hp::Scenario s : hp::accuracy_scenarios) {
    for (const double T : hp::accuracy_sweep_periods) {
      const double tf = o.tf.value_or(hp::info(s).tf);
      ex::require_run_size(ex::sample_count(tf, T), o.substeps,
                           "for " + std::string(hp::info(s).name) + " at T = " + ex::to_text(T));
    }
  }
  o.asymptotic_full = cl.has("asymptotic-full");
  o.asymptotic = !cl.has("no-asymptotic");
  if (o.asymptotic_full && !o.asymptotic)
    throw ex::UsageError{"--asymptotic-full and --no-asymptotic exclude each other"};
  if (const auto v = cl.last("asymptotic-tf")) {
    o.asymptotic_settings.tf = ex::parse_positive("asymptotic-tf", *v);
    if (o.asymptotic_settings.tf < 1.0 || o.asymptotic_settings.tf > 1000.0)
      throw ex::UsageError{"--asymptotic-tf must be in [1, 1000] s, got " + ex::quote_arg(*v)};
  }
  if (const auto v = cl.last("asymptotic-substeps"))
    o.asymptotic_settings.substeps = ex::parse_count("asymptotic-substeps", *v, 1000);
  return o;
}

/// Gains that make the sampled loop unstable at a period of the sweep
/// (hosm::check_stability): printed as warnings on stderr, not rejected.
void warn_stability() {
  for (const double T : hp::accuracy_sweep_periods) {
    const std::string at = " at T = " + ex::to_text(T);
    ex::print_stability_warnings(program, "smooth" + at, hosm::check_stability(hp::eq14_law<S>(), T));
    ex::print_stability_warnings(program, "super_twisting" + at,
                                 hosm::check_stability(hp::eq19_law<S>(), T));
    ex::print_stability_warnings(program, "first_order" + at,
                                 hosm::check_stability(hp::detail::first_order_law<S>(), T));
  }
}

template <class Integ>
int run(const Options& o, ex::StagedOutput& staged) {
  std::vector<hp::AccuracySweep<S>> sweeps;
  std::printf("integrator %s, tau = T/%d\n%-16s", Integ::name, o.substeps, "max|sigma|");
  for (const double T : hp::accuracy_sweep_periods)
    std::printf(" %11s", ("T=" + ex::to_text(T)).c_str());
  std::printf(" %7s %7s\n", "slope", "time");
  for (const hp::Scenario s : hp::accuracy_scenarios) {
    const auto start = std::chrono::steady_clock::now();
    sweeps.push_back(hp::accuracy_sweep<Integ, S>(s, o.substeps, o.tf));
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    const auto& w = sweeps.back();
    for (std::size_t i = 0; i < w.periods.size(); ++i)
      if (!std::isfinite(w.max_abs_sigma[i]))
        throw ex::DivergedError{"scenario " + std::string(hp::info(s).name) +
                                " diverged at T = " + ex::to_text(w.periods[i]) +
                                "; nothing written"};
    std::printf("%-16s", std::string(hp::info(s).name).c_str());
    for (const S a : w.max_abs_sigma) std::printf(" %11.4e", a);
    std::printf(" %7.3f %6.2fs\n", w.slope, took.count());
  }

  ex::OutputFile points(staged.path("accuracy_order.csv"));
  std::fputs("scenario,T,max_abs_sigma\n", points.get());
  ex::OutputFile slopes(staged.path("accuracy_order_slopes.csv"));
  std::fputs("scenario,slope\n", slopes.get());
  for (const auto& w : sweeps) {
    const std::string name(hp::info(w.scenario).name);
    for (std::size_t i = 0; i < w.periods.size(); ++i)
      std::fprintf(points.get(), "%s,%.9g,%.9g\n", name.c_str(), w.periods[i],
                   w.max_abs_sigma[i]);
    std::fprintf(slopes.get(), "%s,%.6f\n", name.c_str(), w.slope);
  }
  points.close();
  slopes.close();

  std::printf("\nThe accuracy-order claims%s:\n",
              (o.tf || o.substeps != 100) ? " -- NOTE: settings differ from the paper's" : "");
  ex::print_claims(hp::accuracy_claims<S>(sweeps));
  std::printf("\nwritten: %s, %s\n", (o.out / "accuracy_order.csv").string().c_str(),
              (o.out / "accuracy_order_slopes.csv").string().c_str());
  return 0;
}

/// The asymptotic sweep: one task per scenario (they share nothing), then the CSV files.
int run_asymptotic(const Options& o, ex::StagedOutput& staged) {
  std::vector<S> periods;
  periods.reserve(hp::asymptotic_sweep_periods.size());
  for (std::size_t i = 0; i < hp::asymptotic_sweep_periods.size(); ++i)
    if (o.asymptotic_full || i % 2 == 0) periods.push_back(hp::asymptotic_sweep_periods[i]);
  const hp::AsymptoticSettings& a = o.asymptotic_settings;
  std::printf("\nasymptotic sweep: integrator rk4, tau = T/%d, tf = %s s (measures over the "
              "second half), %zu periods %s ... %s s\n",
              a.substeps, ex::to_text(a.tf).c_str(), periods.size(),
              ex::to_text(periods.front()).c_str(), ex::to_text(periods.back()).c_str());
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::future<hp::ChainSweep<S>>> tasks;
  tasks.reserve(hp::asymptotic_scenarios.size());
  for (const hp::Scenario s : hp::asymptotic_scenarios)
    tasks.push_back(std::async(std::launch::async, [s, &periods, &a] {
      return hp::chain_sweep<hosm::RK4, S>(s, std::span<const S>(periods), a);
    }));
  std::vector<hp::ChainSweep<S>> sweeps;
  sweeps.reserve(tasks.size());
  for (auto& t : tasks) sweeps.push_back(t.get());
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;

  ex::OutputFile slopes(staged.path("accuracy_order_asymptotic.csv"));
  std::fputs("scenario,quantity,T_min,T_max,slope\n", slopes.get());
  ex::OutputFile points(staged.path("accuracy_order_asymptotic_points.csv"));
  std::fputs("scenario,quantity,T,value\n", points.get());
  std::printf("%-17s %-20s", "scenario", "quantity");
  for (const S T : periods) std::printf(" %10s", ex::to_text(T).c_str());
  for (const auto& r : hp::asymptotic_ranges) std::printf(" %10s", std::string(r.name).c_str());
  std::printf("\n");
  for (const auto& w : sweeps) {
    const std::string scenario(hp::info(w.scenario).name);
    for (const hp::ChainQuantity q : hp::chain_quantities) {
      if (!w.measures.front()[q]) continue;
      const std::string quantity(hp::name(q));
      std::printf("%-17s %-20s", scenario.c_str(), quantity.c_str());
      for (std::size_t i = 0; i < w.periods.size(); ++i) {
        std::printf(" %10.3e", *w.measures[i][q]);
        std::fprintf(points.get(), "%s,%s,%.9g,%.9g\n", scenario.c_str(), quantity.c_str(),
                     w.periods[i], *w.measures[i][q]);
      }
      for (const auto& r : hp::asymptotic_ranges) {
        const auto slope = w.slope(q, r.T_min, r.T_max);
        std::printf(" %10.3f", slope.value_or(S(0)));
        if (slope)
          std::fprintf(slopes.get(), "%s,%s,%.9g,%.9g,%.6f\n", scenario.c_str(), quantity.c_str(),
                       r.T_min, r.T_max, *slope);
      }
      std::printf("\n");
    }
  }
  slopes.close();
  points.close();
  std::printf("(%.1f s)\n\nWhat holds asymptotically%s:\n", took.count(),
              (a.tf != hp::AsymptoticSettings{}.tf || a.substeps != hp::AsymptoticSettings{}.substeps)
                  ? " -- NOTE: settings differ from the default"
                  : "");
  ex::print_claims(hp::asymptotic_claims<S>(sweeps));
  std::printf("\nwritten: %s, %s\n", (o.out / "accuracy_order_asymptotic.csv").string().c_str(),
              (o.out / "accuracy_order_asymptotic_points.csv").string().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return ex::run_main(program, argc, argv, parse, print_help, [](const Options& o) {
    ex::StagedOutput staged(o.out);  // --out checked (status 3) before the computation
    warn_stability();
    int status = o.rk4 ? run<hosm::RK4>(o, staged) : run<hosm::ExplicitEuler>(o, staged);
    if (status == 0 && o.asymptotic) status = run_asymptotic(o, staged);
    if (status == 0) staged.commit();  // every file appears in --out at once, or none
    return status;
  });
}
