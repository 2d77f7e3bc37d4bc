// paper_figures: the numerical section (VII) of Shtessel, Shkolnikov, Brown 2003, rerun.
//
//   paper_figures [--out DIR] [--scenario NAME]... [--T SECONDS] [--substeps N] [--tf SECONDS]
//                 [--sigma0 VALUE] [--integrator euler|rk4]
//
// Runs the four scenarios of the paper (smooth, smooth_actuator, super_twisting,
// super_twisting_actuator; default all) with the paper's settings unless told otherwise, and
// writes into DIR (default ./paper-output):
//   metrics.csv             one row per scenario: the measures of docs/equations.md#measures;
//   trace_<scenario>.csv    t, σ, u, u̇, u_act, f, f̂, f̂_smooth at every sample t_k = k·T;
// then prints the measures and the paper's claims with PASS/FAIL. The figures (fig1.png …
// fig9.png) are drawn from these files by examples/plot_paper.py (the `paper_run` target).

#include "cli.hpp"

#include "hosm/analysis/numeric_derivative.hpp"
#include "hosm/controllers/stability.hpp"
#include "hosm/sim/loop_settings.hpp"
#include "hosm/paper/scenarios.hpp"
#include "hosm/core/explicit_euler.hpp"
#include "hosm/sim/rk4.hpp"

#include <algorithm>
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

constexpr const char* program = "paper_figures";

void print_help() {
  std::printf(
      "Usage: paper_figures [options]\n"
      "Reruns the scenarios of the paper's Section VII, writes metrics.csv and one\n"
      "trace_<scenario>.csv per scenario into DIR, and checks the paper's claims.\n"
      "\n"
      "  --out DIR            output directory (default: paper-output)\n"
      "  --scenario NAME      smooth | smooth_actuator | super_twisting |\n"
      "                       super_twisting_actuator; repeatable (default: all four)\n"
      "  --T SECONDS          sample period T, 0 < T < 0.01 (default: 1e-3)\n"
      "  --substeps N         plant sub-steps per sample, tau = T/N (default: 100)\n"
      "  --tf SECONDS         run length for every scenario (default: the paper's,\n"
      "                       10 s for smooth, 20 s for the others)\n"
      "  --sigma0 VALUE       initial sliding variable sigma(0) (default: 1)\n"
      "  --integrator NAME    euler | rk4, the plant integrator (default: euler)\n"
      "  --help               this text\n"
      "\n"
      "Numbers are decimal literals (no hex, no '+', no spaces). A run may have at most\n"
      "1e7 samples and 2e8 plant sub-steps (samples x substeps), and needs 5 samples.\n"
      "Exit status: 0 done, 2 bad option (nothing written), 3 I/O error, 4 a scenario\n"
      "diverged (nothing written). Files are written to DIR/.partial-XXXXXX and renamed\n"
      "into DIR only when every scenario succeeded.\n"
      "\n"
      "Figures: python3 examples/plot_paper.py --out DIR (needs matplotlib).\n");
}

struct Options {
  std::filesystem::path out = "paper-output";
  std::vector<hp::Scenario> scenarios;
  std::optional<S> T, tf, sigma0;
  std::optional<int> substeps;
  bool rk4 = false;
};

/// Every option checked before anything is written.
Options parse(int argc, char** argv, bool& help) {
  const ex::CommandLine cl(argc, argv,
                           {"out", "scenario", "T", "substeps", "tf", "sigma0", "integrator"},
                           {"help"});
  Options o;
  help = cl.has("help");
  if (const auto v = cl.last("out")) o.out = ex::parse_out_dir(*v);
  for (const std::string& name : cl.all("scenario")) {
    const auto s = hp::scenario_from_name(name);
    bool is_paper = false;  // first_order and the accuracy-order variants are not figures
    for (const hp::Scenario p : hp::paper_scenarios) is_paper = is_paper || (s && p == *s);
    if (!is_paper)
      throw ex::UsageError{"unknown scenario " + ex::quote_arg(name) +
                           " (smooth, smooth_actuator, super_twisting, super_twisting_actuator)"};
    bool seen = false;
    for (const hp::Scenario t : o.scenarios) seen = seen || t == *s;
    if (!seen) o.scenarios.push_back(*s);
  }
  if (o.scenarios.empty()) o.scenarios.assign(hp::paper_scenarios.begin(), hp::paper_scenarios.end());
  if (const auto v = cl.last("T")) {
    o.T = ex::parse_positive("T", *v);
    // The chattering measure's 50 Hz cutoff must lie below the Nyquist frequency 1/(2T).
    if (!(*o.T < 0.01)) throw ex::UsageError{"--T must be below 0.01 s, got " + ex::quote_arg(*v)};
  }
  if (const auto v = cl.last("substeps")) o.substeps = ex::parse_count("substeps", *v, 1000000);
  if (const auto v = cl.last("tf")) o.tf = ex::parse_positive("tf", *v);
  if (const auto v = cl.last("sigma0")) o.sigma0 = ex::parse_finite("sigma0", *v);
  if (const auto v = cl.last("integrator")) {
    if (*v == "rk4") {
      o.rk4 = true;
    } else if (*v != "euler") {
      throw ex::UsageError{"--integrator must be euler or rk4, got " + ex::quote_arg(*v)};
    }
  }
  return o;
}

hp::RunSettings<S> settings_for(hp::Scenario s, const Options& o);

/// Every constraint of a run and of its measures, checked for every scenario before anything
/// is computed or written.
void validate(const Options& o) {
  for (const hp::Scenario s : o.scenarios) {
    const hp::RunSettings<S> r = settings_for(s, o);
    const std::string name(hp::info(s).name);
    const double samples = ex::sample_count(r.tf, r.sample_period);
    // The measures need 5 samples: u̇ has K − 1, its second half at least 2 (mean |Δu̇|).
    if (!(samples >= static_cast<double>(hp::min_measured_samples)))
      throw ex::UsageError{"--tf must give at least 5 samples, tf > 4*T = " +
                           ex::to_text(4.0 * r.sample_period) + " s, for " + name};
    ex::require_run_size(samples, r.substeps, "for " + name);
    if (const hosm::ConfigStatus c = r.check(); !c.ok()) throw ex::UsageError{c.message()};
    if (const hosm::ConfigStatus c = hosm::check_loop_timing(r.sample_period, r.substeps); !c.ok())
      throw ex::UsageError{c.message()};
    if (const hosm::ConfigStatus c = hosm::check_loop_horizon(r.sample_period, r.substeps, r.tf);
        !c.ok())
      throw ex::UsageError{c.message()};
  }
}

/// Gains that make the sampled loop unstable at the chosen T (hosm::check_stability): printed
/// as warnings on stderr, not rejected.
void warn_stability(const Options& o) {
  for (const hp::Scenario s : o.scenarios) {
    const S T = settings_for(s, o).sample_period;
    const hosm::StabilityReport r =
        s == hp::Scenario::smooth            ? hosm::check_stability(hp::eq14_law<S>(), T)
        : s == hp::Scenario::smooth_actuator ? hosm::check_stability(hp::eq18_law<S>(), T)
                                             : hosm::check_stability(hp::eq19_law<S>(), T);
    ex::print_stability_warnings(program, std::string(hp::info(s).name), r);
  }
}

hp::RunSettings<S> settings_for(hp::Scenario s, const Options& o) {
  hp::RunSettings<S> r = hp::paper_settings<S>(s);
  if (o.T) r.sample_period = *o.T;
  if (o.substeps) r.substeps = *o.substeps;
  if (o.tf) r.tf = *o.tf;
  if (o.sigma0) r.sigma0 = *o.sigma0;
  return r;
}

bool is_paper_setting(const hp::RunSettings<S>& r, hp::Scenario s) {
  const hp::RunSettings<S> p = hp::paper_settings<S>(s);
  return r.sample_period == p.sample_period && r.substeps == p.substeps && r.tf == p.tf &&
         r.sigma0 == p.sigma0;
}

/// Throws DivergedError when the run left the finite numbers (σ, u, f or f̂_smooth).
void require_finite_run(const hp::ScenarioTrace<S>& tr) {
  const auto first_bad = [&tr](const std::vector<S>& x) {
    for (std::size_t k = 0; k < x.size(); ++k)
      if (!std::isfinite(x[k])) return k;
    return tr.size();  // all finite (or not recorded: f̂_smooth without the observer)
  };
  std::size_t bad = tr.size();
  for (const std::vector<S>* x : {&tr.sigma, &tr.u, &tr.f, &tr.f_hat_smooth})
    bad = std::min(bad, first_bad(*x));
  if (bad == tr.size()) return;
  throw ex::DivergedError{"scenario " + std::string(hp::info(tr.scenario).name) +
                          " diverged: sigma = " + ex::to_text(tr.sigma[bad]) + " at t = " +
                          ex::to_text(tr.t[bad]) + " s; nothing written"};
}

void write_trace(const std::filesystem::path& path, const hp::ScenarioTrace<S>& tr) {
  ex::OutputFile file(path);
  std::FILE* f = file.get();
  const std::vector<S> du = hosm::analysis::numeric_derivative(tr.u, tr.settings.sample_period);
  std::fputs("t,sigma,u,u_dot,u_act,f,f_hat,f_hat_smooth\n", f);
  for (std::size_t k = 0; k < tr.size(); ++k) {
    std::fprintf(f, "%.10g,%.10g,%.10g,", tr.t[k], tr.sigma[k], tr.u[k]);
    if (k < du.size()) std::fprintf(f, "%.10g", du[k]);
    std::fprintf(f, ",%.10g,%.10g,", tr.u_act[k], tr.f[k]);
    if (tr.has_estimate()) std::fprintf(f, "%.10g,%.10g", tr.f_hat[k], tr.f_hat_smooth[k]);
    else std::fputs(",", f);
    std::fputc('\n', f);
  }
  file.close();
}

template <class Integ>
int run(const Options& o) {
  ex::StagedOutput staged(o.out);
  ex::OutputFile metrics_file(staged.path("metrics.csv"));
  std::FILE* mf = metrics_file.get();
  std::fputs("scenario,T,substeps,integrator,tf,max_abs_sigma,hf_fraction,"
             "mean_abs_dudot_change,max_abs_estimation_error\n",
             mf);

  std::vector<hp::ScenarioOutcome<S>> outcomes;
  bool paper_settings = true;
  std::printf("%-24s %-6s %9s %8s %6s  %13s %11s %13s %13s %7s\n", "scenario", "integ", "T",
              "substeps", "tf", "max|sigma|", "hf_fraction", "mean|du'chg|", "max|f-f_sm|",
              "time");
  for (const hp::Scenario s : o.scenarios) {
    const hp::RunSettings<S> r = settings_for(s, o);
    paper_settings = paper_settings && is_paper_setting(r, s);
    const auto start = std::chrono::steady_clock::now();
    const hp::ScenarioTrace<S> tr = hp::run_scenario<Integ, S>(s, r);
    require_finite_run(tr);
    const hp::ScenarioMetrics<S> m = hp::measure(tr);
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    outcomes.push_back({s, m});

    const std::string name(hp::info(s).name);
    write_trace(staged.path("trace_" + name + ".csv"), tr);
    std::fprintf(mf, "%s,%.9g,%d,%s,%.9g,%.9g,%.9g,%.9g,", name.c_str(), r.sample_period,
                 r.substeps, Integ::name, r.tf, m.max_abs_sigma, m.hf_fraction,
                 m.mean_abs_dudot_change);
    if (m.max_abs_estimation_error) std::fprintf(mf, "%.9g", *m.max_abs_estimation_error);
    std::fputc('\n', mf);

    std::printf("%-24s %-6s %9.3g %8d %6.3g  %13.4e %11.4f %13.4g ", name.c_str(), Integ::name,
                r.sample_period, r.substeps, r.tf, m.max_abs_sigma, m.hf_fraction,
                m.mean_abs_dudot_change);
    if (m.max_abs_estimation_error) std::printf("%13.4e", *m.max_abs_estimation_error);
    else std::printf("%13s", "-");
    std::printf(" %6.2fs\n", took.count());
  }
  metrics_file.close();
  staged.commit();

  std::printf("\nThe paper's claims (Section VII)%s:\n",
              paper_settings ? "" : " -- NOTE: settings differ from the paper's, which the "
                                    "bounds are stated for");
  ex::print_claims(hp::paper_claims<S>(outcomes));
  std::printf("\nwritten: %s\n", (o.out / "metrics.csv").string().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return ex::run_main(program, argc, argv, parse, print_help, [](const Options& o) {
    validate(o);
    warn_stability(o);
    return o.rk4 ? run<hosm::RK4>(o) : run<hosm::ExplicitEuler>(o);
  });
}
