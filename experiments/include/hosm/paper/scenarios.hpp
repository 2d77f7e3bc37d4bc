#pragma once
/// @file
/// The numerical experiments of the paper's Section VII as named scenarios
/// (`docs/equations.md#scenarios`), one function that runs a scenario into a recorded trace, the
/// measures of `docs/equations.md#measures` computed from that trace, the T-sweep of the accuracy
/// order, and the paper's claims checked against the measures. The examples `paper_figures`
/// and `accuracy_order` and the claim tests (tests/paper/test_scenarios.cpp) all go through
/// this header, so an executable and a test measure exactly the same thing.
///
/// This is offline tooling: running a scenario allocates its trace (once, before the loop;
/// nothing is allocated per sample) and the measures allocate and may throw.

#include "hosm/actuators/ideal.hpp"
#include "hosm/actuators/lag_cascade.hpp"
#include "hosm/analysis/accuracy_order.hpp"
#include "hosm/analysis/chattering.hpp"
#include "hosm/analysis/estimation_error.hpp"
#include "hosm/analysis/steady_state.hpp"
#include "hosm/controllers/continuous_first_order.hpp"
#include "hosm/controllers/linear.hpp"
#include "hosm/controllers/sampled_controller.hpp"
#include "hosm/controllers/sum.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/paper/laws.hpp"
#include "hosm/plants/sliding_variable_plant.hpp"
#include "hosm/core/explicit_euler.hpp"
#include "hosm/sim/rk4.hpp"
#include "hosm/sim/sampled_data_loop.hpp"

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

namespace hosm::paper {

/// The scenarios: the four of the paper's Section VII (`docs/equations.md#scenarios`), the first-order law
/// of eq. (4) as the contrast of the accuracy-order sweep (Section III), and eq. (14) without
/// its filter cascade or with another filter, the contrasts of the asymptotic sweep
/// (hosm/paper/accuracy_chain.hpp).
enum class Scenario {
  smooth,                   ///< eq. 14 + observer 15 + filter 16, no actuator (Figs. 1–3)
  smooth_actuator,          ///< eq. 18 (deadband) + observer + filter, actuator 17 (Figs. 4–5)
  super_twisting,           ///< eq. 19, no actuator (Figs. 6–7)
  super_twisting_actuator,  ///< eq. 19, actuator 17 (Figs. 8–9)
  first_order,              ///< −10σ − 1.05·sig(σ)^½ (eq. 4 + the linear term), no actuator
  smooth_no_filter,         ///< eq. 14 with the raw f̂ instead of f̂_smooth (no filter 16)
  smooth_levant_filter,     ///< eq. 14 with a 2nd-order Levant differentiator as the filter
};

/// What a scenario is: its command-line name, law, actuator, the paper's run length and the
/// figures it reproduces.
struct ScenarioInfo {
  /// Which scenario.
  Scenario id;
  std::string_view name;      ///< the name used on the command line and in the CSV files
  std::string_view law;       ///< the control law, by the paper's equation numbers
  std::string_view actuator;  ///< "none" or the actuator of eq. 17
  std::string_view figures;   ///< the paper's figures it reproduces ("" for first_order)
  double tf;                  ///< the paper's run length [s]
  bool has_observer;          ///< the law has the disturbance observer (f̂, f̂_smooth exist)
};

/// Every scenario, in the order of the enum.
inline constexpr std::array<ScenarioInfo, 7> scenario_table{{
    {Scenario::smooth, "smooth", "eq. 14 + observer (15) + filter (16)", "none", "1-3", 10.0,
     true},
    {Scenario::smooth_actuator, "smooth_actuator",
     "eq. 18 (deadband 2.5e-6) + observer (15) + filter (16)", "eq. 17, 1/(0.001 s + 1)^2",
     "4-5", 20.0, true},
    {Scenario::super_twisting, "super_twisting", "eq. 19 (super-twisting)", "none", "6-7", 20.0,
     false},
    {Scenario::super_twisting_actuator, "super_twisting_actuator", "eq. 19 (super-twisting)",
     "eq. 17, 1/(0.001 s + 1)^2", "8-9", 20.0, false},
    {Scenario::first_order, "first_order", "-10 sigma - 1.05 sig(sigma)^1/2 (eq. 4)", "none", "",
     10.0, false},
    {Scenario::smooth_no_filter, "smooth_no_filter",
     "eq. 14 with the raw observer estimate f_hat (15), no filter (16)", "none", "", 10.0, true},
    {Scenario::smooth_levant_filter, "smooth_levant_filter",
     "eq. 14, observer (15), Levant differentiator n = 2, L = 2 as the filter", "none", "", 10.0,
     true},
}};

/// The four scenarios of the paper's Section VII, in the order of its figures.
inline constexpr std::array<Scenario, 4> paper_scenarios{
    Scenario::smooth, Scenario::smooth_actuator, Scenario::super_twisting,
    Scenario::super_twisting_actuator};

/// The three laws of the accuracy-order sweep: the two second-order ones and the first-order
/// contrast.
inline constexpr std::array<Scenario, 3> accuracy_scenarios{
    Scenario::smooth, Scenario::super_twisting, Scenario::first_order};

/// The sample periods of the accuracy-order sweep, {4, 2, 1, 0.5, 0.25}·10⁻³ s (τ = T/100).
inline constexpr std::array<double, 5> accuracy_sweep_periods{4e-3, 2e-3, 1e-3, 0.5e-3, 0.25e-3};

/// The table entry of scenario `s`.
[[nodiscard]] constexpr const ScenarioInfo& info(Scenario s) noexcept {
  return scenario_table[static_cast<std::size_t>(s)];
}

/// The scenario called `name`, or std::nullopt.
[[nodiscard]] constexpr std::optional<Scenario> scenario_from_name(std::string_view name) noexcept {
  for (const ScenarioInfo& i : scenario_table)
    if (i.name == name) return i.id;
  return std::nullopt;
}

/// The numerical settings of one run. Defaults are the paper's (Section VII): T = 10⁻³ s,
/// 100 Euler sub-steps (τ = 10⁻⁵ s), σ(0) = 1; tf depends on the scenario (paper_settings).
template <std::floating_point S>
struct RunSettings {
  S sample_period = S(1e-3);  ///< T [s]
  int substeps = 100;         ///< N, sub-steps of the plant integrator per sample (τ = T/N)
  S tf = S(10);               ///< run length [s]: samples t_k = k·T for k < ceil(tf/T)
  S sigma0 = S(1);            ///< σ(0)

  /// T finite and > 0, N ≥ 1, tf finite and ≥ 4·T (so the second-half measures are defined),
  /// σ(0) finite.
  [[nodiscard]] ConfigStatus check() const noexcept {
    const double T = static_cast<double>(sample_period);
    const double t_end = static_cast<double>(tf);
    return config::first_error(
        config::positive("RunSettings", "sample_period", sample_period),
        config::require(substeps >= 1, "RunSettings", "substeps", static_cast<double>(substeps),
                        ">= 1"),
        config::require(std::isfinite(t_end) && std::isfinite(T) && t_end >= 4.0 * T,
                        "RunSettings", "tf", t_end, "finite and >= 4 * sample_period"),
        config::finite("RunSettings", "sigma0", sigma0));
  }
};

/// The paper's settings for a scenario (its tf from scenario_table).
template <std::floating_point S = double>
[[nodiscard]] constexpr RunSettings<S> paper_settings(Scenario s) noexcept {
  RunSettings<S> r;
  r.tf = static_cast<S>(info(s).tf);
  return r;
}

/// A recorded run: every vector holds one value per sample t_k = k·T, k = 0..K−1, seen by the
/// loop's observer between the controller's output and its advance (sampled_data_loop.hpp).
/// f is the true disturbance f(σ_k, t_k) of the plant; f_hat (f̂_k, eq. 15) and f_hat_smooth
/// (f̂_smooth,k, eq. 16) are empty for laws without the observer.
template <std::floating_point S>
struct ScenarioTrace {
  /// The scenario that was run.
  Scenario scenario = Scenario::smooth;
  /// T, sub-steps, tf and σ(0) of the run.
  RunSettings<S> settings{};
  std::string_view integrator;  ///< "euler" or "rk4"
  std::vector<S> t;             ///< t_k = k·T
  std::vector<S> sigma;         ///< σ_k
  std::vector<S> u;             ///< u_k, the held command
  std::vector<S> u_act;         ///< actuator output at t_k (= u_k without actuator)
  std::vector<S> f;             ///< f(σ_k, t_k)
  std::vector<S> f_hat;         ///< f̂_k
  std::vector<S> f_hat_smooth;  ///< f̂_smooth,k

  /// K, the number of samples.
  [[nodiscard]] std::size_t size() const noexcept { return t.size(); }
  /// True when the law has the observer and filter (f_hat and f_hat_smooth are recorded).
  [[nodiscard]] bool has_estimate() const noexcept { return !f_hat_smooth.empty(); }
};

/// The measures of `docs/equations.md#measures` for one trace (all over the second half,
/// t_k ∈ [tf/2, tf], by the rule of hosm/analysis/steady_state.hpp).
template <std::floating_point S>
struct ScenarioMetrics {
  S max_abs_sigma;          ///< steady-state accuracy, max |σ_k|
  S hf_fraction;            ///< chattering (a): energy share of u̇ above 50 Hz
  S mean_abs_dudot_change;  ///< chattering (b): mean |u̇[k+1] − u̇[k]| [units of u / s]
  std::optional<S> max_abs_estimation_error;  ///< max |f − f̂_smooth|, laws with the observer
};

/// The chattering cutoff of `docs/equations.md#chattering` [Hz].
inline constexpr double chattering_cutoff_hz = 50.0;

/// The fewest samples a trace needs for `measure`: u̇ has K − 1 samples and the mean
/// |Δu̇| of chattering measure (b) needs two of them in the second half.
inline constexpr std::size_t min_measured_samples = 5;

namespace detail {

/// A term that exposes the observer's f̂ and the filter's f̂_smooth (DisturbanceCompensation).
template <class T>
concept EstimatesDisturbance = requires(const T& t) {
  t.estimate();
  t.smooth_estimate();
};

/// The index of the first of Terms that estimates the disturbance, sizeof...(Terms) if none.
template <class... Terms>
[[nodiscard]] consteval std::size_t compensation_index() {
  constexpr std::array<bool, sizeof...(Terms)> estimates{EstimatesDisturbance<Terms>...};
  for (std::size_t i = 0; i < estimates.size(); ++i)
    if (estimates[i]) return i;
  return sizeof...(Terms);
}

template <class Law>
struct compensation_of {
  static constexpr bool present = EstimatesDisturbance<Law>;
  static const Law& get(const Law& law) noexcept { return law; }
};

/// In a sum of terms, the first term that estimates the disturbance.
template <class... Terms>
struct compensation_of<LawSum<Terms...>> {
  static constexpr std::size_t index = compensation_index<Terms...>();
  static constexpr bool present = index < sizeof...(Terms);
  static const auto& get(const LawSum<Terms...>& law) noexcept
    requires present
  {
    return law.template term<index>();
  }
};

/// The first-order contrast law: −10σ − 1.05·sig(σ)^½. Eq. (4) with ρ = 1.05, the
/// proportional gain of the super-twisting law (19), plus the same −10σ as every other
/// scenario; it is eq. (19) without the integral term. With f = e^σ − 1 + sin t it settles
/// into a band where 10|σ| + 1.05·|σ|^½ ≈ |sin t| (|σ| up to ~0.07), set by L/ρ and not by T.
template <std::floating_point S>
[[nodiscard]] auto first_order_law() {
  return Linear<S>{S(10)} + ContinuousFirstOrder<S>{S(1.05)};
}

/// Records one run of `plant` (a plant of the form (1) that exposes `disturbance(t, σ)`, e.g.
/// a SlidingVariablePlant with another disturbance) under `controller` and `actuator`.
/// settings.sigma0 is recorded but the plant's own initial state is used.
template <class Integ, std::floating_point S, class P, class C, class A>
[[nodiscard]] ScenarioTrace<S> record_plant_run(Scenario id, const RunSettings<S>& settings,
                                                P plant, C controller, A actuator) {
  using Comp = compensation_of<typename C::law_type>;
  SampledDataLoop<P, C, A, Integ> loop(std::move(plant), std::move(controller),
                                       std::move(actuator), settings.substeps);

  ScenarioTrace<S> trace;
  trace.scenario = id;
  trace.settings = settings;
  trace.integrator = Integ::name;
  const auto samples = static_cast<std::size_t>(loop.samples_until(settings.tf));
  for (std::vector<S>* v : {&trace.t, &trace.sigma, &trace.u, &trace.u_act, &trace.f})
    v->reserve(samples);
  if constexpr (Comp::present) {
    trace.f_hat.reserve(samples);
    trace.f_hat_smooth.reserve(samples);
  }

  loop.run(settings.tf, [&trace](const auto& s) {
    trace.t.push_back(s.time);
    trace.sigma.push_back(s.sigma);
    trace.u.push_back(s.u);
    trace.u_act.push_back(s.u_act);
    trace.f.push_back(s.plant.disturbance(s.time, s.sigma));
    if constexpr (Comp::present) {
      const auto& comp = Comp::get(s.controller.law());
      trace.f_hat.push_back(comp.estimate());
      trace.f_hat_smooth.push_back(comp.smooth_estimate());
    }
  });
  return trace;
}

/// record_plant_run with the paper's plant (1), f = e^σ − 1 + sin t, σ(0) = settings.sigma0.
template <class Integ, std::floating_point S, class C, class A>
[[nodiscard]] ScenarioTrace<S> record_run(Scenario id, const RunSettings<S>& settings,
                                          C controller, A actuator) {
  return record_plant_run<Integ>(id, settings, SlidingVariablePlant<S>(settings.sigma0),
                                 std::move(controller), std::move(actuator));
}

}  // namespace detail

/// Runs scenario `id` with `settings` and the plant integrator `Integ` (Euler, as in the
/// paper, or RK4): plant (1) with f = e^σ − 1 + sin t and σ(0) = settings.sigma0, the law at
/// sample period T behind a zero-order hold, and the actuator (17) where the scenario has it.
/// @throws std::invalid_argument if settings.check() fails.
template <class Integ = ExplicitEuler, std::floating_point S = double>
[[nodiscard]] ScenarioTrace<S> run_scenario(Scenario id, const RunSettings<S>& settings) {
  enforce(settings.check());
  const S T = settings.sample_period;
  switch (id) {
    case Scenario::smooth:
      return detail::record_run<Integ>(id, settings, eq14<S>(T), IdealActuator<S>{});
    case Scenario::smooth_actuator:
      return detail::record_run<Integ>(id, settings, eq18<S>(T), SecondOrderLag<S>{});
    case Scenario::super_twisting:
      return detail::record_run<Integ>(id, settings, eq19<S>(T), IdealActuator<S>{});
    case Scenario::super_twisting_actuator:
      return detail::record_run<Integ>(id, settings, eq19<S>(T), SecondOrderLag<S>{});
    case Scenario::smooth_no_filter:
      return detail::record_run<Integ>(id, settings, eq14_no_filter<S>(T), IdealActuator<S>{});
    case Scenario::smooth_levant_filter:
      return detail::record_run<Integ>(id, settings, eq14_levant_filter<S>(T),
                                       IdealActuator<S>{});
    case Scenario::first_order:
      break;
  }
  return detail::record_run<Integ>(id, settings, sampled(detail::first_order_law<S>(), T),
                                   IdealActuator<S>{});
}

/// run_scenario with the paper's settings for `id`.
template <class Integ = ExplicitEuler, std::floating_point S = double>
[[nodiscard]] ScenarioTrace<S> run_scenario(Scenario id) {
  return run_scenario<Integ, S>(id, paper_settings<S>(id));
}

/// The measures of one trace, from hosm::analysis: max_abs_second_half(σ),
/// chattering_hf_fraction(u, T, 50 Hz), chattering_mean_abs_dudot_change(u, T) and, with the
/// observer, max_abs_error_second_half(f, f̂_smooth).
/// @throws std::invalid_argument if the trace is too short or holds a non-finite sample.
template <std::floating_point S>
[[nodiscard]] ScenarioMetrics<S> measure(const ScenarioTrace<S>& trace) {
  const S T = trace.settings.sample_period;
  ScenarioMetrics<S> m{
      analysis::max_abs_second_half(trace.sigma),
      analysis::chattering_hf_fraction(trace.u, T, static_cast<S>(chattering_cutoff_hz)),
      analysis::chattering_mean_abs_dudot_change(trace.u, T), std::nullopt};
  if (trace.has_estimate())
    m.max_abs_estimation_error = analysis::max_abs_error_second_half(trace.f, trace.f_hat_smooth);
  return m;
}

/// One scenario's accuracy over a sweep of T (`docs/equations.md#accuracy-order`), τ = T/N
/// with the same N throughout, tf and σ(0) the paper's.
template <std::floating_point S>
struct AccuracySweep {
  /// The scenario swept.
  Scenario scenario = Scenario::smooth;
  std::vector<S> periods;        ///< T_i
  std::vector<S> max_abs_sigma;  ///< max |σ| over the second half at T_i
  S slope{};                     ///< least-squares slope of ln(max |σ|) against ln T
};

/// Runs `id` once per period (each with paper_settings(id) but T = periods[i], `substeps`
/// sub-steps and, if given, run length `tf`) and fits the accuracy order.
/// @throws std::invalid_argument on bad periods (fewer than 2, non-positive, all equal) or
///         settings (see RunSettings::check).
template <class Integ = ExplicitEuler, std::floating_point S = double>
[[nodiscard]] AccuracySweep<S> accuracy_sweep(Scenario id, std::span<const S> periods,
                                              int substeps = 100,
                                              std::optional<S> tf = std::nullopt) {
  AccuracySweep<S> sweep;
  sweep.scenario = id;
  sweep.periods.assign(periods.begin(), periods.end());
  sweep.max_abs_sigma.reserve(periods.size());
  for (const S T : periods) {
    RunSettings<S> settings = paper_settings<S>(id);
    settings.sample_period = T;
    settings.substeps = substeps;
    if (tf) settings.tf = *tf;
    const ScenarioTrace<S> trace = run_scenario<Integ, S>(id, settings);
    sweep.max_abs_sigma.push_back(analysis::max_abs_second_half(trace.sigma));
  }
  sweep.slope = analysis::accuracy_order(sweep.periods, sweep.max_abs_sigma);
  return sweep;
}

/// accuracy_sweep over accuracy_sweep_periods (the paper's sweep: τ = T/100, paper's tf
/// unless `tf` is given).
template <class Integ = ExplicitEuler, std::floating_point S = double>
[[nodiscard]] AccuracySweep<S> accuracy_sweep(Scenario id, int substeps = 100,
                                              std::optional<S> tf = std::nullopt) {
  std::array<S, accuracy_sweep_periods.size()> periods{};
  for (std::size_t i = 0; i < periods.size(); ++i)
    periods[i] = static_cast<S>(accuracy_sweep_periods[i]);
  return accuracy_sweep<Integ, S>(id, std::span<const S>(periods), substeps, tf);
}

// ---------------------------------------------------------------------------------------------
// The paper's claims, as checks on the measures.
// ---------------------------------------------------------------------------------------------

/// How a measured value must compare with its bound.
enum class Relation { less, less_equal, greater, greater_equal };

/// "<", "<=", ">" or ">=".
[[nodiscard]] constexpr std::string_view symbol(Relation r) noexcept {
  switch (r) {
    case Relation::less: return "<";
    case Relation::less_equal: return "<=";
    case Relation::greater: return ">";
    case Relation::greater_equal: return ">=";
  }
  return "?";
}

/// `measured` compared with `bound` by `r`.
[[nodiscard]] constexpr bool holds(double measured, Relation r, double bound) noexcept {
  switch (r) {
    case Relation::less: return measured < bound;
    case Relation::less_equal: return measured <= bound;
    case Relation::greater: return measured > bound;
    case Relation::greater_equal: return measured >= bound;
  }
  return false;
}

/// One claim of the paper made checkable: what the paper says, the measure that stands for it,
/// and the bound the measure must respect (issue 4's list; the bounds are the repository's
/// quantitative reading of the paper's qualitative statements).
struct ClaimCheck {
  std::string_view figures;     ///< where the paper shows it
  std::string_view paper_says;  ///< the paper's statement (Section VII, "Discussion")
  std::string_view measure;     ///< what is measured
  /// The measured value.
  double measured;
  /// How it must compare with the bound.
  Relation relation;
  /// The bound (the repository's quantitative reading of the claim).
  double bound;
  /// True when the measured value respects the bound.
  [[nodiscard]] bool pass() const noexcept { return holds(measured, relation, bound); }
};

/// A scenario's measures, as handed to paper_claims.
template <std::floating_point S>
struct ScenarioOutcome {
  /// The scenario.
  Scenario scenario;
  /// Its measures.
  ScenarioMetrics<S> metrics;
};

/// The paper's measured claims of Section VII (issue 4) that the given outcomes allow to check;
/// a claim about a scenario that was not run is left out. The bounds:
///  smooth: max|σ| over [5, 10] s ≤ 5·10⁻⁶, hf_fraction < 0.05, max|f − f̂_smooth| < 10⁻²;
///  super_twisting: max|σ| over [10, 20] s ≤ 2·10⁻⁵ and hf_fraction > 0.2;
///  super_twisting_actuator ≥ 1.5× the max|σ| of smooth_actuator, hf_fraction > 0.2 there and
///  < 0.05 for smooth_actuator.
template <std::floating_point S>
[[nodiscard]] std::vector<ClaimCheck> paper_claims(std::span<const ScenarioOutcome<S>> outcomes) {
  const auto find = [&outcomes](Scenario s) -> const ScenarioMetrics<S>* {
    for (const auto& o : outcomes)
      if (o.scenario == s) return &o.metrics;
    return nullptr;
  };
  const auto d = [](S x) { return static_cast<double>(x); };
  std::vector<ClaimCheck> claims;
  if (const auto* m = find(Scenario::smooth)) {
    claims.push_back({"Fig. 1", "sigma enters the domain ~1e-6 and stays there",
                      "smooth: max|sigma|, t in [tf/2, tf]", d(m->max_abs_sigma),
                      Relation::less_equal, 5e-6});
    claims.push_back({"Fig. 3", "smooth control: no high-frequency content in du/dt",
                      "smooth: hf_fraction of du/dt (> 50 Hz)", d(m->hf_fraction),
                      Relation::less, 0.05});
    if (m->max_abs_estimation_error)
      claims.push_back({"Fig. 2", "f_smooth estimates f(sigma, t)",
                        "smooth: max|f - f_smooth|, t in [tf/2, tf]",
                        d(*m->max_abs_estimation_error), Relation::less, 1e-2});
  }
  if (const auto* m = find(Scenario::super_twisting)) {
    claims.push_back({"Fig. 6", "super-twisting: second-order real sliding, accuracy ~1e-6",
                      "super_twisting: max|sigma|, t in [tf/2, tf]", d(m->max_abs_sigma),
                      Relation::less_equal, 2e-5});
    claims.push_back({"Fig. 7", "super-twisting: du/dt chatters near the Nyquist rate",
                      "super_twisting: hf_fraction of du/dt", d(m->hf_fraction),
                      Relation::greater, 0.2});
  }
  const auto* sa = find(Scenario::smooth_actuator);
  const auto* sta = find(Scenario::super_twisting_actuator);
  if (sa) {
    claims.push_back({"Fig. 5", "control (18) does not exhibit chattering with the actuator",
                      "smooth_actuator: hf_fraction of du/dt", d(sa->hf_fraction),
                      Relation::less, 0.05});
  }
  if (sta) {
    claims.push_back({"Fig. 9", "super-twisting with the actuator: du/dt chatters",
                      "super_twisting_actuator: hf_fraction of du/dt", d(sta->hf_fraction),
                      Relation::greater, 0.2});
  }
  if (sa && sta) {
    claims.push_back({"Figs. 4, 8", "actuator destroys super-twisting's accuracy, not (18)'s",
                      "max|sigma| super_twisting_actuator / smooth_actuator",
                      d(sta->max_abs_sigma) / d(sa->max_abs_sigma), Relation::greater_equal,
                      1.5});
  }
  return claims;
}

/// The accuracy-order claims over the paper's sweep (T = 4·10⁻³ … 2.5·10⁻⁴ s, Sections III,
/// IV, VII):
///  smooth: slope in [2.5, 3.5]. The paper states O(T²); over this range the measure is
///          pre-asymptotic (≈ 3: the sampled PI's own limit cycle and the response to the
///          filter's ripple, both faster than T²); below 2.5·10⁻⁴ s the order is ≈ 1.5 with
///          the filter cascade and ≈ 2 without it (asymptotic_claims, accuracy_chain.hpp);
///  super_twisting: slope ≥ 1.8 (|σ| ~ T²);
///  first_order: slope ≤ 1.3 (band set by L/ρ, not by T).
template <std::floating_point S>
[[nodiscard]] std::vector<ClaimCheck> accuracy_claims(std::span<const AccuracySweep<S>> sweeps) {
  std::vector<ClaimCheck> claims;
  for (const auto& s : sweeps) {
    const double slope = static_cast<double>(s.slope);
    switch (s.scenario) {
      case Scenario::smooth:
        claims.push_back({"Sec. VII", "smooth law (14), paper's range: slope ~3 (pre-asymptotic)",
                          "smooth: slope of log max|sigma| vs log T", slope,
                          Relation::greater_equal, 2.5});
        claims.push_back({"Sec. VII", "smooth law (14), paper's range: slope ~3 (pre-asymptotic)",
                          "smooth: slope of log max|sigma| vs log T", slope,
                          Relation::less_equal, 3.5});
        break;
      case Scenario::super_twisting:
        claims.push_back({"Sec. IV", "super-twisting (6): accuracy ~T^2",
                          "super_twisting: slope of log max|sigma| vs log T", slope,
                          Relation::greater_equal, 1.8});
        break;
      case Scenario::first_order:
        claims.push_back({"Sec. III", "first-order law (4): band set by L and rho, not by T",
                          "first_order: slope of log max|sigma| vs log T", slope,
                          Relation::less_equal, 1.3});
        break;
      default:
        break;
    }
  }
  return claims;
}

}  // namespace hosm::paper
