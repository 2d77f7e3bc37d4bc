// law_comparison: every control law of hosm on the paper's plant, with and without the
// actuator of eq. (17), in one table.
//
//   law_comparison [--out DIR] [--tf SECONDS] [--T SECONDS] [--plant paper|double_integrator|both]
//                  [--timing-updates N]
//
// Part 1 (--plant paper). Plant: dσ/dt = e^σ − 1 + sin t + u_act (eq. 1), σ(0) = 1, zero-order hold at T = 1e-3 s, 100
// explicit-Euler sub-steps per sample, tf = 20 s; actuator either ideal or
// u_act = u/(0.001s + 1)² (eq. 17). Every law except the paper's own (which already have it)
// is used as −10σ + law, the paper's linear term "to compensate mostly for the
// initial condition" (Section VII): on this plant f = e^σ − 1 + sin t reaches 2.7 at σ = 1, so
// without it the discontinuous laws with ρ = 2 let σ escape before they act.
//
// Measures (docs/equations.md#measures, hosm/analysis): accuracy = max|σ| over t ∈ [tf/2, tf];
// hf = fraction of the spectral energy of u̇ = (u[k+1] − u[k])/T above 50 Hz over the second
// half; mean|Δu̇| = mean |u̇[k+1] − u̇[k]| over the second half; reaching time = first t after
// which |σ| ≤ 2·accuracy for good (each law's own band); ns/update = one controller
// output + advance, best of 3 timed runs of 200 000 updates (--timing-updates N) on a
// recorded σ trace (a quick timing: it depends on the build type; use bench/ for real numbers).
//
// Writes DIR/law_comparison.csv (the table), DIR/law_comparison.md (the same as a Markdown
// table) and DIR/law_comparison_traces.csv (every 10th sample of t, σ, u for the plot);
// examples/plot_law_comparison.py --out DIR makes DIR/law_comparison.png from it.
//
// Part 2 (--plant double_integrator): the laws of relative degree 2 on the double integrator
// ÿ = u + d(t) (plants/double_integrator.hpp), d = 0.5·sin 2t (so |d| ≤ C = 0.5 and
// |ḋ| ≤ 1), y(0) = 1, ẏ(0) = 0, measured output the full state x = (y, ẏ), the same T, tf and
// 100 Euler sub-steps, ideal actuator (`StateFeedbackInput<S, 2, 1>` applies row 0 of the
// padded control). The same measures with e = y, plus the standard metrics of
// analysis/standard_metrics.hpp through analysis::summary (ISE, IAE, ITAE, RMSE, 2 % settling
// time, overshoot, ∫u² dt, TV(u)); written to DIR/law_comparison_double_integrator.csv and .md,
// and every 10th sample of t, y, u to DIR/law_comparison_double_integrator_traces.csv (the
// plot's lower panels).
// Default --plant both: both parts.

#include "cli.hpp"

#include <hosm/hosm.hpp>
#include <hosm/analysis/analysis.hpp>
#include <hosm/controllers/stability.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace {

namespace ex = hosm::examples;
using S = double;
constexpr const char* program = "law_comparison";

using X = Eigen::Matrix<S, 2, 1>;  // the double integrator's state and output (y, ẏ)

struct Options {
  std::filesystem::path out = "law-comparison-output";
  S tf = 20.0;
  S T = 1e-3;
  bool paper = true;              // part 1
  bool double_integrator = true;  // part 2
  int timing_updates = 200000;    // per timed run of ns/update
};

struct Metrics {
  S accuracy = 0;
  S hf = 0;
  S dudot = 0;
  S reaching = -1;  // −1: did not settle (or diverged)
  bool finite = true;
  hosm::analysis::TraceSummary<S> standard{};  // the standard metrics (written in part 2)
};

struct Row {
  std::string name;
  std::string gains;
  std::string source;
  Metrics ideal;
  Metrics actuated;
  S ns_per_update = 0;
};

struct Trace {
  std::vector<S> sigma;  // σ (part 1) or y (part 2)
  std::vector<S> u;
  std::vector<X> state;  // part 2: x = (y, ẏ), what the controller reads
};

template <class Controller, class Actuator>
Trace simulate(Controller controller, Actuator actuator, S tf) {
  hosm::SlidingVariablePlant<S> plant(S(1));
  hosm::SampledDataLoop loop(plant, std::move(controller), std::move(actuator), 100);
  Trace tr;
  const auto n = static_cast<std::size_t>(loop.samples_until(tf));
  tr.sigma.reserve(n);
  tr.u.reserve(n);
  loop.run(tf, [&](const auto& s) {
    tr.sigma.push_back(s.sigma);
    tr.u.push_back(s.u);
  });
  return tr;
}

Metrics measure(const Trace& tr, S T) {
  Metrics m;
  for (std::size_t k = 0; k < tr.sigma.size(); ++k)
    if (!std::isfinite(tr.sigma[k]) || !std::isfinite(tr.u[k])) m.finite = false;
  if (!m.finite) return m;
  m.standard = hosm::analysis::summary(hosm::analysis::TrackingTrace<S>{tr.sigma, tr.u, T});
  m.accuracy = hosm::analysis::max_abs_second_half(tr.sigma);
  m.hf = hosm::analysis::chattering_hf_fraction(tr.u, T);
  m.dudot = hosm::analysis::chattering_mean_abs_dudot_change(tr.u, T);
  if (m.accuracy > 0) {
    const auto t = hosm::analysis::reaching_time(tr.sigma, T, 2 * m.accuracy);
    m.reaching = t ? *t : S(-1);
  }
  return m;
}

S first_row(S u) { return u; }
S first_row(const X& u) { return u[0]; }

/// ns per output + advance of a fresh controller fed a recorded trace of its input.
template <class Controller, class Input>
S time_updates(const Controller& prototype, const std::vector<Input>& sigma, int updates) {
  S best = 1e300;
  volatile S sink = 0;
  for (int rep = 0; rep < 3; ++rep) {
    Controller c = prototype;
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < updates; ++k) {
      const Input& s = sigma[static_cast<std::size_t>(k) % sigma.size()];
      const auto result = c.compute(s);
      c.commit(result, result.u);
      sink = sink + first_row(result.u);
    }
    const auto stop = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<S, std::nano>(stop - start).count() / updates);
  }
  return best;
}

// --- part 2: the double integrator -----------------------------------------------------------

/// d(t) = 0.5·sin 2t: |d| ≤ C = 0.5, |ḋ| ≤ 1.
struct SineDisturbance {
  S operator()(S t) const noexcept { return 0.5 * std::sin(2.0 * t); }
};

/// A scalar law of relative degree 2 on the position y of x = (y, ẏ) (its differentiator
/// estimates ẏ from the samples of y); output (u, 0) for StateFeedbackInput.
template <class Law>
struct OnPosition {
  using signal_type = X;
  using scalar_type = S;
  Law law;
  static hosm::Sample<S> position(const hosm::Sample<X>& s) {
    return {s.index, s.time, s.sigma[0], s.period};
  }
  X output(const hosm::Sample<X>& s) const { return X(law.output(position(s)), 0.0); }
  void advance(const hosm::Sample<X>& s, const X& u) { law.advance(position(s), u[0]); }
  void reset() { law.reset(); }
};

/// An ArbitraryOrderHOSM of order 2 in its full-state form u = −α·Φ(y, ẏ) (`control`).
template <class Law>
struct OnFullState {
  using signal_type = X;
  using scalar_type = S;
  Law law;
  X output(const hosm::Sample<X>& s) const { return X(law.control({s.sigma[0], s.sigma[1]}), 0.0); }
  void advance(const hosm::Sample<X>&, const X&) {}
  void reset() { law.reset(); }
};

template <class Controller>
Trace simulate_double_integrator(Controller controller, S tf) {
  hosm::DoubleIntegrator<S, SineDisturbance> plant(X(1.0, 0.0));
  hosm::SampledDataLoop loop(plant, std::move(controller), hosm::StateFeedbackInput<S, 2, 1>{},
                             100);
  Trace tr;
  const auto n = static_cast<std::size_t>(loop.samples_until(tf));
  tr.sigma.reserve(n);
  tr.u.reserve(n);
  tr.state.reserve(n);
  loop.run(tf, [&](const auto& s) {
    tr.sigma.push_back(s.sigma[0]);
    tr.u.push_back(s.u[0]);
    tr.state.push_back(s.sigma);
  });
  return tr;
}

struct Comparison {
  Options o;
  std::vector<Row> rows;
  std::vector<std::pair<std::string, std::pair<Trace, Trace>>> traces;
  std::vector<Row> di_rows;  // part 2 (Row::actuated unused)
  std::vector<std::pair<std::string, Trace>> di_traces;  // part 2, for the plot

  /// Runs the law made by `make` in both scenarios and times it.
  template <class MakeLaw>
  void add(std::string name, std::string gains, std::string source, MakeLaw make) {
    const auto controller = [&] { return hosm::sampled(make(), o.T); };
    ex::print_stability_warnings(program, name, hosm::check_stability(controller()));
    Trace ideal = simulate(controller(), hosm::IdealActuator<S>{}, o.tf);
    Trace act = simulate(controller(), hosm::SecondOrderLag<S>{}, o.tf);
    Row row{std::move(name), std::move(gains), std::move(source), measure(ideal, o.T),
            measure(act, o.T), 0};
    if (!row.ideal.finite || !row.actuated.finite)
      throw ex::DivergedError{"law '" + row.name + "' diverged (non-finite sigma or u" +
                              (row.ideal.finite ? " with the actuator of eq. 17"
                                                : " with the ideal actuator") +
                              "); nothing written"};
    row.ns_per_update = time_updates(controller(), ideal.sigma, o.timing_updates);
    std::printf("  %-34s acc %.2e / %.2e   hf %.3f / %.3f\n", row.name.c_str(),
                row.ideal.accuracy, row.actuated.accuracy, row.ideal.hf, row.actuated.hf);
    traces.emplace_back(row.name, std::make_pair(std::move(ideal), std::move(act)));
    rows.push_back(std::move(row));
  }

  /// Runs the law made by `make` (a ControlLaw on x = (y, ẏ)) on the double integrator.
  template <class MakeLaw>
  void add_double_integrator(std::string name, std::string gains, std::string source,
                             MakeLaw make) {
    const auto controller = [&] { return hosm::sampled(make(), o.T); };
    const Trace tr = simulate_double_integrator(controller(), o.tf);
    Row row{std::move(name), std::move(gains), std::move(source), measure(tr, o.T), {}, 0};
    if (!row.ideal.finite)
      throw ex::DivergedError{"law '" + row.name +
                              "' diverged on the double integrator; nothing written"};
    row.ns_per_update = time_updates(controller(), tr.state, o.timing_updates);
    std::printf("  %-34s max|y| %.2e   hf %.3f   IAE %.3g\n", row.name.c_str(),
                row.ideal.accuracy, row.ideal.hf, row.ideal.standard.iae);
    di_traces.emplace_back(row.name, tr);
    di_rows.push_back(std::move(row));
  }
};

Options parse(int argc, char** argv, bool& help) {
  const ex::CommandLine cl(argc, argv, {"out", "tf", "T", "plant", "timing-updates"}, {"help"});
  help = cl.has("help");
  Options o;
  if (const auto v = cl.last("out")) o.out = ex::parse_out_dir(*v);
  if (const auto v = cl.last("plant")) {
    if (*v == "paper") o.double_integrator = false;
    else if (*v == "double_integrator") o.paper = false;
    else if (*v != "both")
      throw ex::UsageError{"--plant must be paper, double_integrator or both, got " +
                           ex::quote_arg(*v)};
  }
  if (const auto v = cl.last("timing-updates"))
    o.timing_updates = ex::parse_count("timing-updates", *v, 10000000);
  if (auto v = cl.last("tf")) o.tf = ex::parse_positive("tf", *v);
  if (auto v = cl.last("T")) {
    o.T = ex::parse_positive("T", *v);
    // The chattering measure's 50 Hz cutoff must lie below the Nyquist frequency 1/(2T).
    if (!(o.T < 0.01)) throw ex::UsageError{"--T must be below 0.01 s, got " + ex::quote_arg(*v)};
  }
  if (o.tf < 20 * o.T) throw ex::UsageError{"--tf must cover at least 20 samples"};
  ex::require_run_size(ex::sample_count(o.tf, o.T), 100, "per law");
  return o;
}

void print_help() {
  std::printf(
      "usage: law_comparison [--out DIR] [--tf SECONDS] [--T SECONDS]\n"
      "                      [--plant paper|double_integrator|both] [--timing-updates N]\n"
      "Part 1 (paper): runs every control law of hosm on the paper's plant (eq. 1), without\n"
      "and with the actuator of eq. (17), and writes law_comparison.csv, law_comparison.md and\n"
      "law_comparison_traces.csv into DIR (default: law-comparison-output).\n"
      "Part 2 (double_integrator): the relative-degree-2 laws (twisting, continuous twisting,\n"
      "nested and quasi-continuous HOSM, super-twisting on the terminal surfaces, PID, LQR) on\n"
      "y'' = u + 0.5 sin 2t from y = 1, y' = 0, with the standard metrics too; writes\n"
      "law_comparison_double_integrator.csv, .md and _traces.csv.\n"
      "  --plant WHICH  paper, double_integrator or both (default both)\n"
      "  --tf SECONDS   run length (default 20)\n"
      "  --timing-updates N  updates per timed run of ns/update, 1 to 1e7 (default 200000)\n"
      "  --T SECONDS    sample period, below 0.01 (default 0.001)\n"
      "Numbers are decimal literals (no hex, no '+', no spaces). A run may have at most\n"
      "1e7 samples and 2e8 plant sub-steps (100 per sample).\n"
      "Exit status: 0 done, 2 bad option (nothing written), 3 I/O error, 4 a law diverged\n"
      "(nothing written). Files are written to DIR/.partial-XXXXXX and renamed into DIR\n"
      "only when every law succeeded.\n"
      "Figure: /usr/bin/python3 examples/plot_law_comparison.py --out DIR (needs matplotlib).\n");
}

/// A Markdown table cell: '|' escaped.
std::string cell(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    if (ch == '|') out += '\\';
    out += ch;
  }
  return out;
}

std::string num(S v, const char* fmt = "%.3g") {
  char b[64];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

/// One table: `rows` with `scenarios` runs each (1: ideal; 2: ideal and eq. 17), written as
/// DIR/<stem>.csv and DIR/<stem>.md; `standard` adds the standard metrics' columns, `e` names
/// the error in the Markdown header (σ or y).
void write_table(ex::StagedOutput& staged, const std::string& stem, const std::vector<Row>& rows,
                 int scenarios, bool standard, const char* e) {
  const char* const labels[2] = {"ideal", "eq17"};
  const char* const titles[2] = {"ideal", "eq. 17"};
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const auto opt = [&](const std::optional<S>& v) { return v ? *v : nan; };
  {
    ex::OutputFile f(staged.path(stem + ".csv"));
    std::fprintf(f.get(),
                 "law,actuator,accuracy,hf_fraction,mean_abs_dudot_change,reaching_time,"
                 "ns_per_update,%sgains,source\n",
                 standard ? "ise,iae,itae,rmse,settling_time,overshoot,control_effort,"
                            "total_variation,"
                          : "");
    for (const Row& r : rows) {
      for (int a = 0; a < scenarios; ++a) {
        const Metrics& m = a ? r.actuated : r.ideal;
        std::fprintf(f.get(), "\"%s\",%s,%.6g,%.6g,%.6g,%.6g,%.1f,", r.name.c_str(), labels[a],
                     m.finite ? m.accuracy : nan, m.finite ? m.hf : nan,
                     m.finite ? m.dudot : nan, m.reaching, r.ns_per_update);
        if (standard) {
          const auto& z = m.standard;
          std::fprintf(f.get(), "%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,", z.ise, z.iae, z.itae,
                       z.rmse, opt(z.settling_time), opt(z.overshoot), z.control_effort,
                       z.total_variation);
        }
        std::fprintf(f.get(), "\"%s\",\"%s\"\n", r.gains.c_str(), r.source.c_str());
      }
    }
    f.close();
  }
  {
    ex::OutputFile f(staged.path(stem + ".md"));
    std::string head = "| law |", rule = "|---|";
    for (int a = 0; a < scenarios; ++a) {
      const std::string t = titles[a];
      head += std::string(" max\\|") + e + "\\| " + t + " | hf " + t + " | mean\\|Δu̇\\| " + t +
              " | t_reach " + t + " [s] |";
      rule += "---|---|---|---|";
    }
    head += " ns/update |";
    rule += "---|";
    if (standard) {
      head += " ISE | IAE | ITAE | RMSE | t_s 2 % [s] | overshoot | ∫u² dt | TV(u) |";
      rule += "---|---|---|---|---|---|---|---|";
    }
    std::fprintf(f.get(), "%s\n%s\n", head.c_str(), rule.c_str());
    const auto cells = [](const Metrics& m) {
      if (!m.finite) return std::string("diverged | – | – | –");
      return num(m.accuracy, "%.2e") + " | " + num(m.hf, "%.3f") + " | " +
             num(m.dudot, "%.3g") + " | " + (m.reaching >= 0 ? num(m.reaching, "%.2f") : "–");
    };
    const auto cell_opt = [](const std::optional<S>& v, const char* fmt) {
      return v ? num(*v, fmt) : std::string("–");
    };
    for (const Row& r : rows) {
      std::string line = "| " + cell(r.name) + " |";
      for (int a = 0; a < scenarios; ++a) {
        // Appended piece by piece: GCC 12's -Wrestrict misfires at -O3 on `" " + string&&`.
        line += ' ';
        line += cells(a ? r.actuated : r.ideal);
        line += " |";
      }
      line += " " + num(r.ns_per_update, "%.0f") + " |";
      if (standard) {
        const auto& z = r.ideal.standard;
        line += " " + num(z.ise) + " | " + num(z.iae) + " | " + num(z.itae) + " | " +
                num(z.rmse) + " | " + cell_opt(z.settling_time, "%.2f") + " | " +
                cell_opt(z.overshoot, "%.3g") + " | " + num(z.control_effort) + " | " +
                num(z.total_variation) + " |";
      }
      std::fprintf(f.get(), "%s\n", line.c_str());
    }
    std::fprintf(f.get(), "\n| law | gains | source |\n|---|---|---|\n");
    for (const Row& r : rows)
      std::fprintf(f.get(), "| %s | %s | %s |\n", cell(r.name).c_str(), cell(r.gains).c_str(),
                   cell(r.source).c_str());
    f.close();
  }
}

void write_outputs(const Comparison& c, ex::StagedOutput& staged) {
  if (!c.o.double_integrator) return;
  write_table(staged, "law_comparison_double_integrator", c.di_rows, 1, true, "y");
  ex::OutputFile f(staged.path("law_comparison_double_integrator_traces.csv"));
  std::fprintf(f.get(), "law,t,y,u\n");
  for (const auto& [name, tr] : c.di_traces)
    for (std::size_t k = 0; k < tr.sigma.size(); k += 10)
      std::fprintf(f.get(), "\"%s\",%.4f,%.6e,%.6e\n", name.c_str(), static_cast<S>(k) * c.o.T,
                   tr.sigma[k], tr.u[k]);
  f.close();
}

void write_paper_outputs(const Comparison& c, ex::StagedOutput& staged) {
  write_table(staged, "law_comparison", c.rows, 2, false, "σ");
  {
    ex::OutputFile f(staged.path("law_comparison_traces.csv"));
    std::fprintf(f.get(), "law,actuator,t,sigma,u\n");
    for (const auto& [name, pair] : c.traces) {
      for (int a = 0; a < 2; ++a) {
        const Trace& tr = a ? pair.second : pair.first;
        for (std::size_t k = 0; k < tr.sigma.size(); k += 10)
          std::fprintf(f.get(), "\"%s\",%s,%.4f,%.6e,%.6e\n", name.c_str(), a ? "eq17" : "ideal",
                       static_cast<S>(k) * c.o.T, tr.sigma[k], tr.u[k]);
      }
    }
    f.close();
  }
}

void run_paper(Comparison& c);
void run_double_integrator(Comparison& c);

int run(const Options& o) {
  using namespace hosm;
  ex::StagedOutput staged(o.out);  // --out checked (status 3) before the computation
  Comparison c{o, {}, {}, {}, {}};
  if (o.paper) run_paper(c);
  if (o.double_integrator) run_double_integrator(c);
  if (o.paper) write_paper_outputs(c, staged);
  write_outputs(c, staged);
  staged.commit();
  std::printf("\nwritten into %s\n", o.out.string().c_str());
  return 0;
}

/// Part 2: the relative-degree-2 laws on ÿ = u + 0.5·sin 2t (C = sup|d| = 0.5, sup|ḋ| = 1).
void run_double_integrator(Comparison& c) {
  using namespace hosm;
  std::printf("law_comparison, double integrator y'' = u + 0.5 sin 2t: T = %g s, tf = %g s\n",
              c.o.T, c.o.tf);
  const auto on_position = [](auto law) { return OnPosition<decltype(law)>{std::move(law)}; };
  c.add_double_integrator(
      "twisting", "r1 = 3, r2 = 1.5; differentiator n = 1, L = 10",
      "Levant 1993; r2 > C, r1 − r2 > C, C = 0.5",
      [&] { return on_position(Twisting<S>(3.0, 1.5, LevantDifferentiator<S, 1>(10.0))); });
  c.add_double_integrator(
      "continuous twisting", "k = (25, 15, 2.3, 1.1)·(L^⅔, L^½, L, L), L = 1; differentiator n = 1, L = 50",
      "Torres-González, Fridman & Moreno 2015; L ≥ sup|ḋ| = 1", [&] {
        return on_position(ContinuousTwisting<S>(ContinuousTwisting<S>::for_lipschitz(1.0),
                                                 LevantDifferentiator<S, 1>(50.0)));
      });
  c.add_double_integrator("nested HOSM r = 2 (full state)", "α = 2, β1 = 1",
                          "Levant 2003; α > C", [] {
                            using L = NestedHOSM<S, 2>;
                            return OnFullState<L>{L(levant_gains<L>(2.0), LevantDifferentiator<S, 1>(10.0))};
                          });
  c.add_double_integrator("quasi-continuous HOSM r = 2 (full state)", "α = 2, β1 = 1",
                          "Levant 2005; α > C", [] {
                            using L = QuasiContinuousHOSM<S, 2>;
                            return OnFullState<L>{L(levant_gains<L>(2.0), LevantDifferentiator<S, 1>(10.0))};
                          });
  const auto st = [] { return Linear<S>(S(10)) + SuperTwisting<S>(3.0, 4.0); };
  c.add_double_integrator("super-twisting on terminal surface", "TSM β = 2, q/p = 3/5; −10σ + ρ1 = 3, ρ0 = 4",
                          "Zak 1988; Man, Paplinski & Wu 1994",
                          [&] { return surface_feedback(TerminalSurface<S>(2.0, 3, 5), st()); });
  c.add_double_integrator(
      "super-twisting on nonsingular TSM", "NTSM β = 1, p/q = 9/7; −10σ + ρ1 = 3, ρ0 = 4",
      "Feng, Yu & Man 2002",
      [&] { return surface_feedback(NonsingularTerminalSurface<S>(1.0, 9, 7), st()); });
  c.add_double_integrator(
      "super-twisting on fast TSM", "FTSM α = 2, β = 1, q/p = 3/5; −10σ + ρ1 = 3, ρ0 = 4",
      "Yu & Man 2002",
      [&] { return surface_feedback(FastTerminalSurface<S>(2.0, 1.0, 3, 5), st()); });
  c.add_double_integrator("PID on y", "kp = 12, ki = 8, kd = 6, N = 10",
                          "Åström & Murray 2008 §10.5; poles (s + 2)³", [&] {
                            return on_position(PID<S>(12.0, 8.0, 6.0, 10.0));
                          });
  c.add_double_integrator("LQR on (y, ẏ)", "Q = I, R = 0.1, exact ZOH at T", "Kalman 1960; DARE",
                          [&] {
                            return DiscreteLQR<S, 2, 1>(
                                DoubleIntegrator<S>::a_matrix(), DoubleIntegrator<S>::b_matrix(),
                                Eigen::Matrix<S, 2, 2>::Identity(),
                                Eigen::Matrix<S, 1, 1>::Constant(0.1), c.o.T);
                          });
}

/// Part 1: every law on the paper's plant, ideal actuator and eq. (17).
void run_paper(Comparison& c) {
  using namespace hosm;
  const auto lin = [] { return Linear<S>(S(10)); };
  std::printf("law_comparison: T = %g s, tf = %g s, 100 Euler sub-steps (accuracy ideal / eq. 17)\n",
              c.o.T, c.o.tf);

  // --- the paper's laws (Section VII), gains as published
  c.add("smooth PI + compensation (eq. 14)", "−10σ; α1 = 0.05, α0 = 5; observer ρ1 = 3, ρ0 = 4; filter eq. 16",
        "paper eq. (14)", [] { return paper::eq14_law<S>(); });
  c.add("smooth PI + deadband (eq. 18)", "−10σ; α1 = 0.01, α0 = 1; deadband 2.5e-6; observer, filter as eq. 14",
        "paper eq. (18)", [] { return paper::eq18_law<S>(); });
  // eq. (14) with the observer of eq. (15) swapped for a linear one (observers/linear_observer.hpp)
  const auto eq14_with = [&](auto observer) {
    return [=] {
      return lin() + SmoothPI<S>(0.05, 5.0) +
             DisturbanceCompensation(observer, paper::paper_filter_cascade<S>());
    };
  };
  c.add("smooth PI + compensation, DOB", "as eq. 14; Q-filter DOB ω = 50 instead of observer 15",
        "Ohishi 1987; Chen et al. 2016", eq14_with(LinearDisturbanceObserver<S>({50.0})));
  c.add("smooth PI + compensation, ESO", "as eq. 14; linear ESO ω_o = 50 instead of observer 15",
        "Han 2009; Gao 2003", eq14_with(ExtendedStateObserver<S>({50.0})));
  c.add("smooth PI + compensation, HGO",
        "as eq. 14; high-gain α = (3, 2), ε = 0.02 instead of observer 15",
        "Khalil 2002 Sec. 14.5", eq14_with(HighGainObserver<S>({{3.0, 2.0}, 0.02})));
  c.add("smooth PI, no compensation (eq. 7)", "−10σ + α1 = 0.05, α0 = 5",
        "paper eq. (7), gains of eq. (14)", [&] { return lin() + SmoothPI<S>(0.05, 5.0); });
  c.add("super-twisting (eq. 19)", "−10σ; ρ1 = 1.05, ρ0 = 1.4", "paper eq. (19)",
        [] { return paper::eq19_law<S>(); });
  c.add("continuous first-order (eq. 4)", "−10σ + ρ = 1.05",
        "paper eq. (4); ρ = eq. 19's ρ1", [&] { return lin() + ContinuousFirstOrder<S>(1.05); });
  c.add("ideal finite-time, f known (eq. 3)", "−10σ + ρ = 1.05",
        "paper eq. (3); reference only (uses f)",
        [&] { return lin() + IdealFiniteTime<S, PaperDisturbance>(1.05, PaperDisturbance{}); });

  // --- first-order SMC and its chattering fixes
  c.add("first-order SMC, explicit", "−10σ + ρ = 2",
        "Utkin; ρ = 2 > sup|f| ≈ 1 near σ = 0", [&] { return lin() + FirstOrderSMC<S>(2.0); });
  c.add("first-order SMC, implicit", "−10σ + ρ = 2", "Acary & Brogliato 2010",
        [&] { return lin() + FirstOrderSMC<S, ImplicitEuler>(2.0); });
  c.add("first-order SMC, implicit + f̂", "−10σ + ρ = 2",
        "Acary & Brogliato 2010 + one-step f̂ (Su, Drakunov & Özgüner 2000)",
        [&] { return lin() + FirstOrderSMC<S, ImplicitEulerWithDisturbanceEstimate>(2.0); });
  c.add("boundary layer, saturation", "−10σ + ρ = 2, ε = 0.01",
        "Slotine & Li 1991; (10 + ρ/ε)T = 0.21 < 2",
        [&] { return lin() + BoundaryLayer<S, SaturationLayer>(2.0, 0.01); });
  c.add("boundary layer, sigmoid", "−10σ + ρ = 2, ε = 0.01", "Edwards & Spurgeon 1998",
        [&] { return lin() + BoundaryLayer<S, SigmoidLayer>(2.0, 0.01); });

  // --- second-order algorithms
  c.add("super-twisting, implicit", "−10σ + ρ1 = 1.05, ρ0 = 1.4",
        "Brogliato, Polyakov & Efimov 2020; eq. 19 gains",
        [&] { return lin() + ImplicitSuperTwisting<S>(1.05, 1.4); });
  c.add("super-twisting, implicit + f̂", "−10σ + ρ1 = 1.05, ρ0 = 1.4",
        "BPE 2020 + one-step f̂ (combination made here)", [&] {
          return lin() + DiscreteSuperTwisting<S, ImplicitEulerWithDisturbanceEstimate>(1.05, 1.4);
        });
  c.add("generalized super-twisting", "−10σ + k1 = 3.5, k2 = 6, μ1 = 1, μ2 = 1",
        "Moreno 2009; Levant 1998 condition with C = 1.2",
        [&] { return lin() + GeneralizedSuperTwisting<S>(3.5, 6.0, 1.0, 1.0); });
  c.add("adaptive super-twisting", "−10σ + ω1 = 1, γ1 = 2, ε = λ = 1, μ = 1e-4, α ∈ [0.05, 20]",
        "Shtessel, Taleb & Plestan 2012", [&] {
          return lin() + AdaptiveSuperTwisting<S>(AdaptiveSuperTwistingParameters<S>{
                             1.0, 2.0, 1.0, 1.0, 1e-4, 0.05, 1.0, 20.0, 0.05});
        });
  c.add("twisting (on du/dt)", "−10σ + ∫v, r1 = 3, r2 = 1.5; differentiator n = 1, L = 10",
        "Levant 1993; r2 > C, r1 − r2 > C, C = 1.2", [&] {
          return lin() + Integrated(Twisting<S>(3.0, 1.5, LevantDifferentiator<S, 1>(10.0)));
        });
  c.add("continuous twisting (on du/dt)",
        "−10σ + ∫v, k = (25, 15, 2.3, 1.1)·(L^⅔, L^½, L, L), L = 1; differentiator n = 1, L = 10",
        "Torres-González, Fridman & Moreno 2015", [&] {
          return lin() + Integrated(ContinuousTwisting<S>(ContinuousTwisting<S>::for_lipschitz(1.0),
                                                          LevantDifferentiator<S, 1>(10.0)));
        });
}

}  // namespace

int main(int argc, char** argv) {
  return ex::run_main(program, argc, argv, parse, print_help, run);
}
