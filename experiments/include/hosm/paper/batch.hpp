#pragma once
/// @file
/// Batches of independent closed loops of the paper's Section VII: one run per row of a
/// parameter table (gains, disturbance parameters, σ(0), T, run length, measurement-noise seed),
/// each measured with the measures of `docs/equations.md#measures` (hosm::paper::measure), spread over
/// std::threads. Behind `hosm.simulate_batch` (python/) and bench/batch_reference.cpp.
///
/// A row with every column at its default (batch_layout(s).defaults) is exactly the paper's
/// scenario s: the same law, plant, actuator and numbers as run_scenario(s), bit for bit
/// (tests/paper/test_batch.cpp). Every row is simulated by one thread from its own parameters
/// only (the noise generator is seeded by the row), so the result does not depend on the
/// number of threads or on the order in which rows are picked up.
///
/// Offline tooling like scenarios.hpp: a run allocates its trace once before its loop, the
/// measures allocate, and bad parameters throw std::invalid_argument naming the row, the
/// parameter and its value.
/// Equations: `docs/equations.md#scenarios`, `docs/equations.md#measures`.

#include "hosm/paper/scenarios.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <limits>
#include <mutex>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

namespace hosm::paper {

/// A family of matched disturbances around the paper's (Section II):
/// f(σ, t) = a·(e^σ − 1) + b·sin(ω·t + φ) + c, channel by channel. a = b = ω = 1, φ = c = 0
/// is PaperDisturbance, bit for bit.
struct DisturbanceFamily {
  double a = 1.0;       ///< weight of e^σ − 1
  double b = 1.0;       ///< amplitude of the sinusoid
  double omega = 1.0;   ///< its angular frequency [rad/s]
  double phase = 0.0;   ///< its phase [rad]
  double offset = 0.0;  ///< constant part c

  /// The five parameters finite (the error names the first that is not).
  [[nodiscard]] ConfigStatus check() const noexcept {
    return config::first_error(config::finite("DisturbanceFamily", "a", a),
                               config::finite("DisturbanceFamily", "b", b),
                               config::finite("DisturbanceFamily", "omega", omega),
                               config::finite("DisturbanceFamily", "phase", phase),
                               config::finite("DisturbanceFamily", "offset", offset));
  }

  /// f(σ, t) at time t [s], channel by channel; PaperDisturbance for the defaults.
  template <Signal V>
  [[nodiscard]] V operator()(const V& sigma, scalar_of<V> t) const noexcept {
    using S = scalar_of<V>;
    const S s = S(b) * std::sin(S(omega) * t + S(phase));
    const S ca = S(a);
    const S cc = S(offset);
    return map_channels(sigma, [=](auto x) noexcept {
      return ca * (std::exp(x) - decltype(x){1}) + s + cc;
    });
  }
};

/// The gains of eq. (14) (defaults: the paper's): u = −k·σ − α1·sig(σ)^½ − α0·∫sig(σ)^⅓dτ
/// − f̂_smooth, with the observer (15) gains ρ1, ρ0 and the paper's filter (16).
struct Eq14Gains {
  /** @var hosm::paper::Eq14Gains::k
      Rate of the linear term −k·σ [1/s] (the paper: 10). */
  /** @var hosm::paper::Eq14Gains::alpha1
      α1, gain of sig(σ)^½ in the smooth term (eq. 7; the paper: 0.05). */
  /** @var hosm::paper::Eq14Gains::alpha0
      α0, gain of the integral of sig(σ)^⅓ (eq. 7; the paper: 5). */
  /** @var hosm::paper::Eq14Gains::obs_rho1
      ρ1 of the observer (eq. 15; the paper: 3). */
  /** @var hosm::paper::Eq14Gains::obs_rho0
      ρ0 of the observer, above sup|df/dt| (eq. 15; the paper: 4). */
  double k = 10.0, alpha1 = 0.05, alpha0 = 5.0, obs_rho1 = 3.0, obs_rho0 = 4.0;
};
/// The gains of eq. (18): eq. (14)'s form with the deadband on the smooth term.
struct Eq18Gains {
  /** @var hosm::paper::Eq18Gains::k
      Rate of the linear term −k·σ [1/s] (the paper: 10). */
  /** @var hosm::paper::Eq18Gains::alpha1
      α1 of the deadbanded smooth term (eq. 18; the paper: 0.01). */
  /** @var hosm::paper::Eq18Gains::alpha0
      α0 of the deadbanded smooth term (eq. 18; the paper: 1). */
  /** @var hosm::paper::Eq18Gains::deadband
      Half-width δ of the hard deadband on the σ the smooth term sees (the paper: 2.5·10⁻⁶). */
  /** @var hosm::paper::Eq18Gains::obs_rho1
      ρ1 of the observer (eq. 15; the paper: 3). */
  /** @var hosm::paper::Eq18Gains::obs_rho0
      ρ0 of the observer (eq. 15; the paper: 4). */
  double k = 10.0, alpha1 = 0.01, alpha0 = 1.0, deadband = 2.5e-6, obs_rho1 = 3.0,
         obs_rho0 = 4.0;
};
/// The gains of eq. (19): u = −k·σ − ρ1·sig(σ)^½ − ρ0·∫sign(σ)dτ.
struct Eq19Gains {
  /** @var hosm::paper::Eq19Gains::k
      Rate of the linear term −k·σ [1/s] (the paper: 10). */
  /** @var hosm::paper::Eq19Gains::rho1
      ρ1, gain of sig(σ)^½ (eq. 19; the paper: 1.05). */
  /** @var hosm::paper::Eq19Gains::rho0
      ρ0, gain of the integral of sign(σ) (eq. 19; the paper: 1.4). */
  double k = 10.0, rho1 = 1.05, rho0 = 1.4;
};

/// Eq. (14) with other gains: the expression of eq14_law, so the same type (Eq14Law) and,
/// with the default gains, the same numbers. Throws std::invalid_argument on a bad gain.
[[nodiscard]] inline Eq14Law<double> make_law(const Eq14Gains& g) {
  return Linear<double>{g.k} + SmoothPI<double>{g.alpha1, g.alpha0} +
         PaperCompensation<double>{SuperTwistingObserver<double>{g.obs_rho1, g.obs_rho0},
                                   paper_filter_cascade<double>()};
}
/// Eq. (18) with other gains (the expression of eq18_law).
[[nodiscard]] inline Eq18Law<double> make_law(const Eq18Gains& g) {
  return Linear<double>{g.k} +
         Deadbanded{SmoothPI<double>{g.alpha1, g.alpha0}, Deadband<double>{g.deadband}} +
         PaperCompensation<double>{SuperTwistingObserver<double>{g.obs_rho1, g.obs_rho0},
                                   paper_filter_cascade<double>()};
}
/// Eq. (19) with other gains (the expression of eq19_law).
[[nodiscard]] inline Eq19Law<double> make_law(const Eq19Gains& g) {
  return Linear<double>{g.k} + SuperTwisting<double>{g.rho1, g.rho0};
}

/// A scalar controller that sees σ_k + n_k, with n_k uniform in [−amplitude, amplitude) drawn
/// from a splitmix64 sequence seeded by `seed` (one draw per sample, taken at commit). The
/// controller's compute and commit see the same noisy sample. Models Controller (and exposes law() like
/// SampledController, for the paper's measures).
template <Controller C>
  requires std::floating_point<typename C::signal_type>
class NoisyMeasurement {
 public:
  /// The wrapped controller's law type.
  using law_type = typename C::law_type;
  /// The scalar σ type (a floating-point type).
  using signal_type = typename C::signal_type;
  /// Same as signal_type.
  using scalar_type = typename C::scalar_type;
  /// The wrapped controller's result of `compute` (it holds the noisy σ_k + n_k).
  using result_type = typename C::result_type;

  /// Wraps `controller`; `amplitude` ≥ 0 is the noise bound (std::invalid_argument otherwise), `seed` starts the noise sequence.
  NoisyMeasurement(C controller, scalar_type amplitude, std::uint64_t seed)
      : controller_(std::move(controller)), amplitude_(amplitude), seed_(seed), state_(seed) {
    enforce(check(controller_, amplitude, seed));
  }
  /// amplitude finite and ≥ 0 (the error names it "noise").
  [[nodiscard]] static ConfigStatus check(const C&, scalar_type amplitude,
                                          std::uint64_t = 0) noexcept {
    return config::non_negative("NoisyMeasurement", "noise", amplitude);
  }

  /// The wrapped controller's compute on σ_k + n_k (n_k is drawn, not consumed).
  [[nodiscard]] result_type compute(const signal_type& sigma) {
    return controller_.compute(sigma + amplitude_ * noise(state_ + increment));
  }
  /// Commits the wrapped controller (with the noisy σ_k + n_k the result holds) and moves
  /// the noise sequence to n_{k+1}.
  void commit(const result_type& result, const signal_type& u_applied) {
    state_ += increment;
    controller_.commit(result, u_applied);
  }
  /// Resets the wrapped controller and restarts the noise sequence from the seed.
  void reset() {
    controller_.reset();
    state_ = seed_;
  }
  /// The wrapped controller's sample period T [s].
  [[nodiscard]] scalar_type sample_period() const noexcept { return controller_.sample_period(); }
  /// The wrapped controller's sample index k.
  [[nodiscard]] std::int64_t sample_index() const noexcept { return controller_.sample_index(); }
  /// The wrapped controller's law (for the paper's measures).
  [[nodiscard]] const law_type& law() const noexcept { return controller_.law(); }
  /// The wrapped controller.
  [[nodiscard]] const C& controller() const noexcept { return controller_; }

 private:
  /// splitmix64's state increment, one per sample.
  static constexpr std::uint64_t increment = 0x9E3779B97F4A7C15ULL;
  /// Uniform in [−1, 1) from splitmix64's state z: its output's top 53 bits.
  static scalar_type noise(std::uint64_t z) noexcept {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    const double u = static_cast<double>(z >> 11) * 0x1p-53;
    return static_cast<scalar_type>(2.0 * u - 1.0);
  }

  C controller_;
  scalar_type amplitude_;
  std::uint64_t seed_;
  std::uint64_t state_;
};

/// The columns of a batch's parameter table for one scenario, and their defaults (the
/// paper's values; "tf" the scenario's run length).
struct BatchLayout {
  /// The column names, in table order.
  std::span<const std::string_view> names;
  /// Each column's default, the paper's value (the same order as names).
  std::span<const double> defaults;

  /// The index of column `name`, or names.size().
  [[nodiscard]] std::size_t index(std::string_view name) const noexcept {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  }
};

/// The measures of one batch run (the metrics.csv columns); NaN where not defined (no
/// observer) or where the run failed (a non-finite σ, see `ok`).
struct BatchMetrics {
  /// Steady-state accuracy, max |σ| over the second half (`docs/equations.md#steady-state`).
  double max_abs_sigma;
  /// Fraction of u̇'s spectral energy above 50 Hz over the second half (`docs/equations.md#chattering`).
  double hf_fraction;
  /// Mean |u̇[k+1] − u̇[k]| over the second half (`docs/equations.md#chattering`).
  double mean_abs_dudot_change;
  /// max |f − f̂_smooth| over the second half (`docs/equations.md#estimation-error`); NaN without an observer.
  double max_abs_estimation_error;
};

/// The names of BatchMetrics' members, in order.
inline constexpr std::array<std::string_view, 4> batch_metric_names{
    "max_abs_sigma", "hf_fraction", "mean_abs_dudot_change", "max_abs_estimation_error"};

namespace detail {

// Columns every scenario has: the run settings, the disturbance family, the noise.
/// The names of the columns every scenario has (run settings, disturbance family, noise).
#define HOSM_BATCH_COMMON "T", "tf", "sigma0", "f_a", "f_b", "f_omega", "f_phase", "f_offset", \
                          "noise", "seed"
/// The defaults of those columns, with the run length `tf` [s] of the scenario.
#define HOSM_BATCH_COMMON_DEFAULTS(tf) 1e-3, tf, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0

inline constexpr std::array<std::string_view, 15> smooth_columns{
    HOSM_BATCH_COMMON, "k", "alpha1", "alpha0", "obs_rho1", "obs_rho0"};
inline constexpr std::array<double, 15> smooth_defaults{HOSM_BATCH_COMMON_DEFAULTS(10.0), 10.0,
                                                        0.05, 5.0, 3.0, 4.0};
inline constexpr std::array<std::string_view, 17> smooth_actuator_columns{
    HOSM_BATCH_COMMON, "k", "alpha1", "alpha0", "deadband", "obs_rho1", "obs_rho0", "mu"};
inline constexpr std::array<double, 17> smooth_actuator_defaults{
    HOSM_BATCH_COMMON_DEFAULTS(20.0), 10.0, 0.01, 1.0, 2.5e-6, 3.0, 4.0, 0.001};
inline constexpr std::array<std::string_view, 13> super_twisting_columns{
    HOSM_BATCH_COMMON, "k", "rho1", "rho0"};
inline constexpr std::array<double, 13> super_twisting_defaults{HOSM_BATCH_COMMON_DEFAULTS(20.0),
                                                                10.0, 1.05, 1.4};
inline constexpr std::array<std::string_view, 14> super_twisting_actuator_columns{
    HOSM_BATCH_COMMON, "k", "rho1", "rho0", "mu"};
inline constexpr std::array<double, 14> super_twisting_actuator_defaults{
    HOSM_BATCH_COMMON_DEFAULTS(20.0), 10.0, 1.05, 1.4, 0.001};
inline constexpr std::array<std::string_view, 12> first_order_columns{HOSM_BATCH_COMMON, "k",
                                                                      "rho"};
inline constexpr std::array<double, 12> first_order_defaults{HOSM_BATCH_COMMON_DEFAULTS(10.0),
                                                             10.0, 1.05};

#undef HOSM_BATCH_COMMON
#undef HOSM_BATCH_COMMON_DEFAULTS

/// One row of the table, read by column name.
class BatchRow {
 public:
  BatchRow(const BatchLayout& layout, std::span<const double> values)
      : layout_(layout), values_(values) {}
  /// The value of column `name`; NaN (which every check rejects) for a column the
  /// scenario does not have.
  [[nodiscard]] double operator[](std::string_view name) const noexcept {
    const std::size_t i = layout_.index(name);
    return i < values_.size() ? values_[i] : std::numeric_limits<double>::quiet_NaN();
  }

 private:
  const BatchLayout& layout_;
  std::span<const double> values_;
};

[[nodiscard]] inline ConfigStatus check_seed(double seed) noexcept {
  return config::require(std::isfinite(seed) && seed >= 0.0 && seed <= 0x1p53 &&
                             seed == std::floor(seed),
                         "simulate_batch", "seed", seed, "an integer in [0, 2^53]");
}

[[nodiscard]] inline BatchMetrics to_batch_metrics(const ScenarioMetrics<double>& m) noexcept {
  return {m.max_abs_sigma, m.hf_fraction, m.mean_abs_dudot_change,
          m.max_abs_estimation_error.value_or(std::numeric_limits<double>::quiet_NaN())};
}

/// Builds the row's plant and noisy controller (which checks them) and, unless `dry`, runs
/// and measures the loop. A trace with a non-finite sample (the loop diverged) gives NaNs.
template <class Integ, class C, class A>
[[nodiscard]] BatchMetrics measure_run(Scenario id, const RunSettings<double>& settings,
                                       const BatchRow& row, C controller, A actuator,
                                       bool dry) {
  const DisturbanceFamily f{row["f_a"], row["f_b"], row["f_omega"], row["f_phase"],
                            row["f_offset"]};
  enforce(f.check());
  enforce(check_seed(row["seed"]));
  NoisyMeasurement<C> noisy(std::move(controller), row["noise"],
                            static_cast<std::uint64_t>(row["seed"]));
  using PlantT = SlidingVariablePlant<double, DisturbanceFamily>;
  PlantT plant(settings.sigma0, f);
  if (dry) return {};
  const ScenarioTrace<double> trace = record_plant_run<Integ>(
      id, settings, std::move(plant), std::move(noisy), std::move(actuator));
  try {
    return to_batch_metrics(measure(trace));
  } catch (const std::invalid_argument&) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan, nan};
  }
}

/// Calls run_row(i) for every i < rows on `threads` std::threads (0: hardware_concurrency);
/// each row is run by exactly one thread, so what a row writes does not depend on `threads`.
/// The first exception a row throws is rethrown after every thread has joined.
template <class RunRow>
void for_each_row(std::size_t rows, unsigned threads, RunRow run_row) {
  if (threads == 0) threads = std::max(1U, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(rows, 1)));
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto work = [&] {
    for (std::size_t i = next.fetch_add(1); i < rows; i = next.fetch_add(1)) {
      try {
        run_row(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  if (threads == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    pool.reserve(threads);
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
    for (std::thread& t : pool) t.join();
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace detail

/// The parameter table's columns for scenario `id`.
[[nodiscard]] inline BatchLayout batch_layout(Scenario id) noexcept {
  switch (id) {
    case Scenario::smooth: return {detail::smooth_columns, detail::smooth_defaults};
    case Scenario::smooth_actuator:
      return {detail::smooth_actuator_columns, detail::smooth_actuator_defaults};
    case Scenario::super_twisting:
      return {detail::super_twisting_columns, detail::super_twisting_defaults};
    case Scenario::super_twisting_actuator:
      return {detail::super_twisting_actuator_columns, detail::super_twisting_actuator_defaults};
    case Scenario::first_order:
    case Scenario::smooth_no_filter:      // study variants of the accuracy-order sweep: not
    case Scenario::smooth_levant_filter:  // batch scenarios (run_batch_row rejects them)
      break;
  }
  return {detail::first_order_columns, detail::first_order_defaults};
}

/// One closed loop of scenario `id` with the parameters of one row (batch_layout(id) order)
/// and `substeps` plant sub-steps per sample of the integrator `Integ`. With `dry`, only
/// builds (and so checks) the components and returns zeros.
/// @throws std::invalid_argument naming the parameter if the row is not a valid
///         configuration; a run whose σ leaves the finite numbers gives NaN measures instead.
template <class Integ = ExplicitEuler>
[[nodiscard]] BatchMetrics run_batch_row(Scenario id, std::span<const double> values,
                                         int substeps, bool dry = false) {
  if (id == Scenario::smooth_no_filter || id == Scenario::smooth_levant_filter)
    throw std::invalid_argument("simulate_batch: scenario '" + std::string(info(id).name) +
                                "' is a study variant of the accuracy-order sweep, not a batch "
                                "scenario (smooth, smooth_actuator, super_twisting, "
                                "super_twisting_actuator, first_order)");
  const BatchLayout layout = batch_layout(id);
  if (values.size() != layout.names.size())
    throw std::invalid_argument("simulate_batch: a row of scenario '" +
                                std::string(info(id).name) + "' has " +
                                std::to_string(layout.names.size()) + " columns, got " +
                                std::to_string(values.size()));
  const detail::BatchRow row(layout, values);
  RunSettings<double> settings;
  settings.sample_period = row["T"];
  settings.substeps = substeps;
  settings.tf = row["tf"];
  settings.sigma0 = row["sigma0"];
  enforce(settings.check());
  const double T = settings.sample_period;
  // The chattering measure's 50 Hz cutoff must lie below the Nyquist frequency 1/(2T).
  enforce(config::require(T < 0.5 / chattering_cutoff_hz, "simulate_batch", "T", T,
                          "< 0.01 (the 50 Hz chattering cutoff below the Nyquist rate)"));
  // A run records its trace: at most 1e7 samples (as paper_figures), ~0.5 GB.
  enforce(config::require(settings.tf / T <= 1e7, "simulate_batch", "tf", settings.tf,
                          "at most 1e7 sample periods"));
  switch (id) {
    case Scenario::smooth: {
      const Eq14Gains g{row["k"], row["alpha1"], row["alpha0"], row["obs_rho1"], row["obs_rho0"]};
      return detail::measure_run<Integ>(id, settings, row,
                                        SampledController<Eq14Law<double>>{make_law(g), T},
                                        IdealActuator<double>{}, dry);
    }
    case Scenario::smooth_actuator: {
      const Eq18Gains g{row["k"],        row["alpha1"],   row["alpha0"],
                        row["deadband"], row["obs_rho1"], row["obs_rho0"]};
      return detail::measure_run<Integ>(id, settings, row,
                                        SampledController<Eq18Law<double>>{make_law(g), T},
                                        SecondOrderLag<double>{row["mu"]}, dry);
    }
      case Scenario::super_twisting:
      case Scenario::super_twisting_actuator: {
        SampledController<Eq19Law<double>> c{make_law(Eq19Gains{row["k"], row["rho1"], row["rho0"]}), T};
        if (id == Scenario::super_twisting)
          return detail::measure_run<Integ>(id, settings, row, std::move(c),
                                            IdealActuator<double>{}, dry);
        return detail::measure_run<Integ>(id, settings, row, std::move(c),
                                          SecondOrderLag<double>{row["mu"]}, dry);
      }
      case Scenario::first_order:
      case Scenario::smooth_no_filter:
      case Scenario::smooth_levant_filter:
        break;
    }
    auto law = Linear<double>{row["k"]} + ContinuousFirstOrder<double>{row["rho"]};
    return detail::measure_run<Integ>(id, settings, row, sampled(std::move(law), T),
                                      IdealActuator<double>{}, dry);
}

/// Checks every row of `table` (row-major, rows × batch_layout(id).names.size()) through the
/// constructors the runs use, without running any.
/// @throws std::invalid_argument "row i: <what>" for the first bad row, or for a table whose
///         size is not a multiple of the row width.
inline void check_batch(Scenario id, std::span<const double> table, int substeps) {
  const std::size_t width = batch_layout(id).names.size();
  if (table.size() % width != 0)
    throw std::invalid_argument("simulate_batch: the table must have " + std::to_string(width) +
                                " columns");
  for (std::size_t i = 0; i < table.size() / width; ++i) {
    try {
      (void)run_batch_row(id, table.subspan(i * width, width), substeps, true);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("row " + std::to_string(i) + ": " + e.what());
    }
  }
}

/// Runs every row of `table` (row-major, rows × batch_layout(id).names.size()) into `out`
/// (one BatchMetrics per row) on `threads` std::threads (0: hardware_concurrency). Rows are
/// independent and each is run by one thread, so `out` does not depend on `threads`.
/// Every row is checked (check_batch) before any is run.
/// @throws std::invalid_argument as check_batch, or for an `out` of the wrong size.
template <class Integ = ExplicitEuler>
void run_batch(Scenario id, std::span<const double> table, int substeps,
               std::span<BatchMetrics> out, unsigned threads = 0) {
  const std::size_t width = batch_layout(id).names.size();
  if (table.size() % width != 0 || table.size() / width != out.size())
    throw std::invalid_argument("simulate_batch: the table must have " + std::to_string(width) +
                                " columns and one row per result");
  check_batch(id, table, substeps);
  detail::for_each_row(out.size(), threads, [&](std::size_t i) {
    out[i] = run_batch_row<Integ>(id, table.subspan(i * width, width), substeps);
  });
}

}  // namespace hosm::paper
