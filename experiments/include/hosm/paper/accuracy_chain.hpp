#pragma once
/// @file
/// The asymptotic accuracy order of the paper's smooth law and the chain of quantities that
/// sets it (issue 18): from the observer's error, through the two stages of the filter
/// cascade (16), to the residual ε = f̄ − f̂_smooth that the PI loop sees, its rate dε/dt,
/// and σ. One run is measured on the fly (nothing is recorded per sample, so runs of 10⁷
/// samples fit in memory); a sweep fits one slope per range of T.
///
/// Definitions, at sample k (t_k = k·T), over the samples of the second half of the run
/// (k ≥ second_half_begin(K), the rule of hosm/analysis/steady_state.hpp):
///  - f̄_k = (σ_{k+1} − σ_k)/T − u_k, the mean of f over the held interval [t_k, t_{k+1})
///    as the plant integrator saw it (exact for the ideal actuator: dσ/dt = f + u_k there);
///  - observer error |f(σ_k, t_k) − f̂_k| (eq. 15);
///  - stage 1 error |f̄_k − z3_k|, z3 the output of the super-twisting filter (eq. 16, first
///    stage);
///  - stage 2 error |z3_k − z1_k|, z1 = f̂_smooth the output of the manifold filter (second
///    stage);
///  - ε_k = f̄_k − f̂_smooth,k (f̂_k for smooth_no_filter), and dε/dt = (ε_k − ε_{k−1})/T;
///  - |σ_k|.
/// With exact compensation the loop is dσ/dt = −10σ − u_PI + ε: ε is all the PI loop sees.
///
/// This is offline tooling: it allocates and may throw.
/// Equations: `docs/equations.md#accuracy-chain`.

#include "hosm/analysis/accuracy_order.hpp"
#include "hosm/analysis/steady_state.hpp"
#include "hosm/paper/scenarios.hpp"

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace hosm::paper {

/// The quantities of the chain, in the order the signal goes through them.
enum class ChainQuantity {
  observer_error,  ///< max |f − f̂|
  stage1_error,    ///< max |f̄ − z3|
  stage2_error,    ///< max |z3 − z1|
  eps_rate,        ///< max |dε/dt|
  sigma,           ///< max |σ|
};

/// Every ChainQuantity, in chain order (from the observer to σ).
inline constexpr std::array<ChainQuantity, 5> chain_quantities{
    ChainQuantity::observer_error, ChainQuantity::stage1_error, ChainQuantity::stage2_error,
    ChainQuantity::eps_rate, ChainQuantity::sigma};

/// The quantity's name in accuracy_order_asymptotic.csv.
[[nodiscard]] constexpr std::string_view name(ChainQuantity q) noexcept {
  switch (q) {
    case ChainQuantity::observer_error: return "observer_error";
    case ChainQuantity::stage1_error: return "filter_stage1_error";
    case ChainQuantity::stage2_error: return "filter_stage2_error";
    case ChainQuantity::eps_rate: return "max_abs_eps_rate";
    case ChainQuantity::sigma: return "max_abs_sigma";
  }
  return "?";
}

/// One run's chain, maxima over the second half; a quantity the law does not have (no
/// observer, no filter) is std::nullopt.
template <std::floating_point S>
struct ChainMeasures {
  /// The measures, indexed by ChainQuantity (std::nullopt where the law lacks the quantity).
  std::array<std::optional<S>, chain_quantities.size()> value{};

  /// The measure of quantity q.
  [[nodiscard]] const std::optional<S>& operator[](ChainQuantity q) const noexcept {
    return value[static_cast<std::size_t>(q)];
  }
  /// The measure of quantity q, writable.
  [[nodiscard]] std::optional<S>& operator[](ChainQuantity q) noexcept {
    return value[static_cast<std::size_t>(q)];
  }
};

namespace detail {

template <class T>
concept HasFilterCascade = requires(const T& t) { t.filter().first().output(); };

template <class Integ, std::floating_point S, class C>
[[nodiscard]] ChainMeasures<S> chain_run(const RunSettings<S>& settings, C controller) {
  using PlantT = SlidingVariablePlant<S>;
  using Comp = compensation_of<typename C::law_type>;
  SampledDataLoop<PlantT, C, IdealActuator<S>, Integ> loop(PlantT(settings.sigma0),
                                                          std::move(controller), settings.substeps);
  const S T = settings.sample_period;
  const std::int64_t K = loop.samples_until(settings.tf);
  const auto begin = static_cast<std::int64_t>(analysis::second_half_begin(static_cast<std::size_t>(K)));

  S max_sigma{0}, max_obs{0}, max_st1{0}, max_st2{0}, max_rate{0};
  // Sample k−1, kept until σ_k gives f̄_{k−1}.
  struct Held {
    S sigma{}, u{}, z3{}, z1{};
  } prev;
  bool have_prev = false;
  std::optional<S> eps_prev;  // ε_{k−2}

  const auto close_interval = [&](S sigma_next, std::int64_t k_prev) {
    const S fbar = (sigma_next - prev.sigma) / T - prev.u;
    const S eps = fbar - prev.z1;
    if (k_prev >= begin) {
      max_st1 = std::fmax(max_st1, std::fabs(fbar - prev.z3));
      max_st2 = std::fmax(max_st2, std::fabs(prev.z3 - prev.z1));
      if (eps_prev) max_rate = std::fmax(max_rate, std::fabs(eps - *eps_prev) / T);
    }
    eps_prev = eps;
  };

  loop.run(settings.tf, [&](const auto& s) {
    if (have_prev) close_interval(s.sigma, s.index - 1);
    const bool in_window = s.index >= begin;
    if (in_window) max_sigma = std::fmax(max_sigma, std::fabs(s.sigma));
    prev.sigma = s.sigma;
    prev.u = s.u;
    if constexpr (Comp::present) {
      const auto& comp = Comp::get(s.controller.law());
      if (in_window)
        max_obs = std::fmax(max_obs, std::fabs(s.plant.disturbance(s.time, s.sigma) - comp.estimate()));
      prev.z1 = comp.smooth_estimate();
      if constexpr (HasFilterCascade<std::remove_cvref_t<decltype(comp)>>)
        prev.z3 = comp.filter().first().output();
      else
        prev.z3 = prev.z1;
    } else {
      prev.z1 = S(0);
      prev.z3 = S(0);
    }
    have_prev = true;
  });
  if (have_prev) close_interval(loop.plant_state(), K - 1);

  ChainMeasures<S> m;
  m[ChainQuantity::sigma] = max_sigma;
  if constexpr (Comp::present) {
    using CompT = std::remove_cvref_t<decltype(Comp::get(loop.controller().law()))>;
    m[ChainQuantity::observer_error] = max_obs;
    m[ChainQuantity::eps_rate] = max_rate;
    if constexpr (HasFilterCascade<CompT>) {
      m[ChainQuantity::stage1_error] = max_st1;
      m[ChainQuantity::stage2_error] = max_st2;
    }
  }
  return m;
}

}  // namespace detail

/// Runs scenario `id` (one without the actuator: smooth, smooth_no_filter,
/// smooth_levant_filter, super_twisting, first_order) with `settings` and the plant integrator `Integ`, and measures the chain.
/// @throws std::invalid_argument if settings.check() fails or `id` has the actuator (f̄ is
///         then not the mean of f over the held interval).
template <class Integ = RK4, std::floating_point S = double>
[[nodiscard]] ChainMeasures<S> measure_chain(Scenario id, const RunSettings<S>& settings) {
  enforce(settings.check());
  const S T = settings.sample_period;
  switch (id) {
    case Scenario::smooth: return detail::chain_run<Integ>(settings, eq14<S>(T));
    case Scenario::smooth_no_filter: return detail::chain_run<Integ>(settings, eq14_no_filter<S>(T));
    case Scenario::smooth_levant_filter:
      return detail::chain_run<Integ>(settings, eq14_levant_filter<S>(T));
    case Scenario::super_twisting: return detail::chain_run<Integ>(settings, eq19<S>(T));
    case Scenario::first_order:
      return detail::chain_run<Integ>(settings, sampled(detail::first_order_law<S>(), T));
    case Scenario::smooth_actuator:
    case Scenario::super_twisting_actuator: break;
  }
  throw std::invalid_argument("hosm::paper::measure_chain: scenario '" +
                              std::string(info(id).name) +
                              "' has the actuator; the chain needs the ideal actuator");
}

/// The scenarios of the asymptotic sweep.
inline constexpr std::array<Scenario, 4> asymptotic_scenarios{
    Scenario::smooth, Scenario::smooth_no_filter, Scenario::smooth_levant_filter,
    Scenario::super_twisting};

/// The two ranges of T over which slopes are fitted: the paper's sweep (4·10⁻³ … 2.5·10⁻⁴ s)
/// and the asymptotic range (2.5·10⁻⁴ … 3.9·10⁻⁶ s = 10⁻³/256).
struct PeriodRange {
  /// The range's label, "paper" or "asymptotic".
  std::string_view name;
  /// Smallest period of the range [s].
  double T_min;
  /// Largest period of the range [s].
  double T_max;
};
/// The paper's range 2.5·10⁻⁴ … 4·10⁻³ s and the asymptotic range 10⁻³/256 … 2.5·10⁻⁴ s.
inline constexpr std::array<PeriodRange, 2> asymptotic_ranges{{
    {"paper", 0.25e-3, 4e-3},
    {"asymptotic", 1e-3 / 256.0, 0.25e-3},
}};

/// The sample periods of the full sweep: 4·10⁻³·2⁻ⁱ, i = 0…10 (4e-3 … 3.9e-6 s); the
/// workflow's sweep takes every second one (4·10⁻³·4⁻ⁱ).
inline constexpr std::array<double, 11> asymptotic_sweep_periods{
    4e-3, 2e-3, 1e-3, 0.5e-3, 0.25e-3, 1.25e-4, 6.25e-5, 3.125e-5, 1.5625e-5, 7.8125e-6,
    3.90625e-6};

/// The settings of the asymptotic sweep: RK4 with `substeps` sub-steps (τ = T/N), a run of
/// `tf` seconds (the measures over its second half), σ(0) = 1. For T ≤ 10⁻⁴ s the smooth
/// law's σ comes in bursts twice per period of f (every π s) whose height is modulated slowly
/// (10 s maxima vary up to 9×, over ~70 s at T = 1.6·10⁻⁵ s): a 60 s window [60, 120] s holds
/// about 19 burst passages and one modulation. With N = 2 the chain agrees with N = 8 to all
/// printed digits for T ≤ 2.5·10⁻⁴ s.
struct AsymptoticSettings {
  /// RK4 sub-steps N per sample (τ = T/N).
  int substeps = 2;
  /// Run length [s]; the chain is measured over its second half.
  double tf = 120.0;
};

/// One scenario's chain over a sweep of T.
template <std::floating_point S>
struct ChainSweep {
  /// The scenario swept.
  Scenario scenario = Scenario::smooth;
  /// The swept sample periods T [s].
  std::vector<S> periods;
  /// The chain at each period (measures[i] at periods[i]).
  std::vector<ChainMeasures<S>> measures;

  /// Least-squares log-log slope of quantity q over the periods in [T_min, T_max] (with a
  /// relative margin of 10⁻⁹ on both ends); std::nullopt when the law lacks q or fewer than
  /// two periods fall in the range.
  [[nodiscard]] std::optional<S> slope(ChainQuantity q, double T_min, double T_max) const {
    std::vector<S> t, v;
    t.reserve(periods.size());
    v.reserve(periods.size());
    for (std::size_t i = 0; i < periods.size(); ++i) {
      const double T = static_cast<double>(periods[i]);
      if (T < T_min * (1 - 1e-9) || T > T_max * (1 + 1e-9) || !measures[i][q]) continue;
      t.push_back(periods[i]);
      v.push_back(*measures[i][q]);
    }
    if (t.size() < 2) return std::nullopt;
    return analysis::accuracy_order(t, v);
  }
};

/// Runs measure_chain<RK4> once per period (tf and sub-steps from `settings`).
template <class Integ = RK4, std::floating_point S = double>
[[nodiscard]] ChainSweep<S> chain_sweep(Scenario id, std::span<const S> periods,
                                        const AsymptoticSettings& settings = {}) {
  ChainSweep<S> sweep;
  sweep.scenario = id;
  sweep.periods.assign(periods.begin(), periods.end());
  sweep.measures.reserve(periods.size());
  for (const S T : periods) {
    RunSettings<S> r;
    r.sample_period = T;
    r.substeps = settings.substeps;
    r.tf = static_cast<S>(settings.tf);
    sweep.measures.push_back(measure_chain<Integ, S>(id, r));
  }
  return sweep;
}

/// The sweep of `id` in `sweeps`, or nullptr.
template <std::floating_point S>
[[nodiscard]] const ChainSweep<S>* find_sweep(std::span<const ChainSweep<S>> sweeps,
                                              Scenario id) noexcept {
  for (const auto& w : sweeps)
    if (w.scenario == id) return &w;
  return nullptr;
}

/// What holds asymptotically (issue 18), as checks on the sweeps' slopes over the asymptotic
/// range (asymptotic_ranges[1]); a claim about a scenario or quantity not swept is left out:
///  smooth: max|σ| slope in [1.2, 1.8] (≈ 1.5: the cascade (16) costs the paper's T²);
///          observer error and stage 1 error O(T) (slope ≥ 0.9), max|dε/dt| slope ≤ 0.75
///          (≈ T^½, the kinks stage 1 leaves in f̂_smooth);
///  smooth_no_filter, super_twisting: max|σ| slope ≥ 1.8 (≈ 2);
///  smooth_levant_filter: max|σ| slope ≥ 1.9 (the filter that keeps T²);
///  smooth's max|σ| below smooth_no_filter's at every swept T (the cascade still helps).
template <std::floating_point S>
[[nodiscard]] std::vector<ClaimCheck> asymptotic_claims(std::span<const ChainSweep<S>> sweeps) {
  std::vector<ClaimCheck> claims;
  const auto slope = [](const ChainSweep<S>& w, ChainQuantity q) -> std::optional<double> {
    const PeriodRange& r = asymptotic_ranges[1];
    const auto v = w.slope(q, r.T_min, r.T_max);
    if (!v) return std::nullopt;
    return static_cast<double>(*v);
  };
  const auto add = [&claims](std::string_view says, std::string_view what,
                             std::optional<double> v, Relation rel, double bound) {
    if (v) claims.push_back({"Sec. VII", says, what, *v, rel, bound});
  };
  const ChainSweep<S>* smooth = find_sweep(sweeps, Scenario::smooth);
  const ChainSweep<S>* raw = find_sweep(sweeps, Scenario::smooth_no_filter);
  if (smooth) {
    const auto s = slope(*smooth, ChainQuantity::sigma);
    add("smooth law (14), asymptotically: |sigma| ~ T^1.5, not T^2",
        "smooth: slope of max|sigma|, T 3.9e-6..2.5e-4", s, Relation::greater_equal, 1.2);
    add("smooth law (14), asymptotically: below order 2 (filter cascade)",
        "smooth: slope of max|sigma|, T 3.9e-6..2.5e-4", s, Relation::less_equal, 1.8);
    add("observer (15): |f - f_hat| = O(T)", "smooth: slope of max|f - f_hat|",
        slope(*smooth, ChainQuantity::observer_error), Relation::greater_equal, 0.9);
    add("filter stage 1: |fbar - z3| = O(T) (rectified chattering)",
        "smooth: slope of max|fbar - z3|", slope(*smooth, ChainQuantity::stage1_error),
        Relation::greater_equal, 0.9);
    add("eps = fbar - f_smooth: |d eps/dt| = O(T^1/2) (kinks)",
        "smooth: slope of max|d eps/dt|", slope(*smooth, ChainQuantity::eps_rate),
        Relation::less_equal, 0.75);
  }
  if (raw)
    add("eq. 14 with the raw f_hat (no filter): |sigma| = O(T^2)",
        "smooth_no_filter: slope of max|sigma|", slope(*raw, ChainQuantity::sigma),
        Relation::greater_equal, 1.8);
  if (const ChainSweep<S>* lv = find_sweep(sweeps, Scenario::smooth_levant_filter))
    add("eq. 14 with a Levant differentiator (n = 2) as the filter: order >= 1.9",
        "smooth_levant_filter: slope of max|sigma|", slope(*lv, ChainQuantity::sigma),
        Relation::greater_equal, 1.9);
  if (const ChainSweep<S>* st = find_sweep(sweeps, Scenario::super_twisting))
    add("super-twisting (19): |sigma| = O(T^2)", "super_twisting: slope of max|sigma|",
        slope(*st, ChainQuantity::sigma), Relation::greater_equal, 1.8);
  if (smooth && raw && smooth->periods == raw->periods) {
    double worst = 0;  // the largest ratio smooth / smooth_no_filter over the sweep
    for (std::size_t i = 0; i < smooth->periods.size(); ++i)
      worst = std::fmax(worst, static_cast<double>(*smooth->measures[i][ChainQuantity::sigma] /
                                                   *raw->measures[i][ChainQuantity::sigma]));
    claims.push_back({"Sec. VII", "the cascade lowers |sigma| at every swept T",
                      "max over T of max|sigma| smooth / smooth_no_filter", worst, Relation::less,
                      1.0});
  }
  return claims;
}

}  // namespace hosm::paper
