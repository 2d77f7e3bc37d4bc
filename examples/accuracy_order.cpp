// accuracy_order: the paper's headline claim, |σ| = O(T²) for second-order sliding, measured.
//
//   accuracy_order [--out DIR] [--integrator euler|rk4] [--substeps N] [--tf SECONDS]
//
// Sweeps the sample period T over {4, 2, 1, 0.5, 0.25}·10⁻³ s with τ = T/N (N = 100) for the
// smooth law (eq. 14, scenario `smooth`), super-twisting (eq. 19, `super_twisting`) and the
// first-order law of eq. (4) for contrast (`first_order`), each over the paper's run length,
// and writes into DIR (default ./paper-output):
//   accuracy_order.csv         scenario,T,max_abs_sigma   (max |σ| over [tf/2, tf])
//   accuracy_order_slopes.csv  scenario,slope             (least squares, log-log)
// then prints the slopes against the paper's claims with PASS/FAIL. The log-log figure
// (accuracy_order.png) is drawn by examples/plot_paper.py.

#include "cli.hpp"

#include "hosm/controllers/stability.hpp"
#include "hosm/paper/scenarios.hpp"
#include "hosm/sim/euler.hpp"
#include "hosm/sim/rk4.hpp"

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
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
};

Options parse(int argc, char** argv, bool& help) {
  const ex::CommandLine cl(argc, argv, {"out", "integrator", "substeps", "tf"}, {"help"});
  Options o;
  help = cl.has("help");
  if (const auto v = cl.last("out")) {
    if (v->empty()) throw ex::UsageError{"--out must not be empty"};
    o.out = *v;
  }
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
int run(const Options& o) {
  ex::StagedOutput staged(o.out);  // --out checked (status 3) before the computation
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
  staged.commit();

  std::printf("\nThe accuracy-order claims%s:\n",
              (o.tf || o.substeps != 100) ? " -- NOTE: settings differ from the paper's" : "");
  ex::print_claims(hp::accuracy_claims<S>(sweeps));
  std::printf("\nwritten: %s, %s\n", (o.out / "accuracy_order.csv").string().c_str(),
              (o.out / "accuracy_order_slopes.csv").string().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return ex::run_main(program, [&] {
    bool help = false;
    const Options o = parse(argc, argv, help);
    if (help) {
      print_help();
      return 0;
    }
    warn_stability();
    return o.rk4 ? run<hosm::RK4>(o) : run<hosm::Euler>(o);
  });
}
