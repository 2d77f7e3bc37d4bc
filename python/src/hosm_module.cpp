// hosm._core: the nanobind bindings behind the Python package `hosm` (python/hosm/).
//
// A thin layer over the headers: every simulation is a hosm C++ function run with the GIL
// released (nb::gil_scoped_release around the C++ work; Python objects are read before and
// built after). Configuration errors are the C++ ConfigStatus messages, raised as ValueError
// (nanobind translates std::invalid_argument). Arrays must be float64 of the documented shape,
// else ValueError naming the parameter. No Python callable is ever called from a loop: the
// plants are the built-in ones (SlidingVariablePlant with a DisturbanceFamily, the linear
// StateSpacePlant), so a whole run stays in C++.

#include "state_space_plant.hpp"

#include "hosm/actuators/ideal.hpp"
#include "hosm/actuators/lag_cascade.hpp"
#include "hosm/analysis/numeric_derivative.hpp"
#include "hosm/controllers/boundary_layer.hpp"
#include "hosm/controllers/continuous_first_order.hpp"
#include "hosm/controllers/first_order_smc.hpp"
#include "hosm/controllers/implicit_super_twisting.hpp"
#include "hosm/controllers/linear.hpp"
#include "hosm/controllers/sampled_controller.hpp"
#include "hosm/controllers/smooth_pi.hpp"
#include "hosm/controllers/super_twisting.hpp"
#include "hosm/design/family_batch.hpp"
#include "hosm/paper/batch.hpp"
#include "hosm/paper/laws.hpp"
#include "hosm/paper/scenarios.hpp"
#include "hosm/core/explicit_euler.hpp"
#include "hosm/sim/rk4.hpp"

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>

#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace nb = nanobind;
using namespace nb::literals;

namespace hp = hosm::paper;
namespace hdf = hosm::design::family;

namespace {

using Array1 = nb::ndarray<nb::numpy, double, nb::ndim<1>>;
using Array2 = nb::ndarray<nb::numpy, double, nb::ndim<2>>;
using AnyArray = nb::ndarray<nb::ro, nb::device::cpu>;

// --- arrays ----------------------------------------------------------------------------------

/// A NumPy array that owns `v`.
Array1 to_numpy(std::vector<double>&& v) {
  auto* owned = new std::vector<double>(std::move(v));
  nb::capsule owner(owned, [](void* p) noexcept { delete static_cast<std::vector<double>*>(p); });
  return Array1(owned->data(), {owned->size()}, owner);
}

Array2 to_numpy_2d(std::vector<double>&& v, std::size_t rows, std::size_t cols) {
  auto* owned = new std::vector<double>(std::move(v));
  nb::capsule owner(owned, [](void* p) noexcept { delete static_cast<std::vector<double>*>(p); });
  return Array2(owned->data(), {rows, cols}, owner);
}

std::string shape_text(const AnyArray& a) {
  std::string s = "(";
  for (std::size_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

[[noreturn]] void bad_array(const char* where, const char* parameter, const std::string& want,
                            const AnyArray& a) {
  throw std::invalid_argument(std::string(where) + ": parameter '" + parameter + "' must be " +
                              want + ", got an array of shape " + shape_text(a) +
                              (a.dtype() == nb::dtype<double>() ? " (float64)" : " (not float64)"));
}

/// Element (i, j) of a float64 array of ndim 1 (j ignored) or 2, any strides.
double at(const AnyArray& a, std::size_t i, std::size_t j = 0) {
  const auto* d = static_cast<const double*>(a.data());
  if (a.ndim() == 0) return d[0];
  if (a.ndim() == 1) return d[static_cast<std::int64_t>(i) * a.stride(0)];
  return d[static_cast<std::int64_t>(i) * a.stride(0) + static_cast<std::int64_t>(j) * a.stride(1)];
}

void require_float64(const char* where, const char* parameter, const std::string& want,
                     const AnyArray& a) {
  if (a.dtype() != nb::dtype<double>()) bad_array(where, parameter, want, a);
}

std::vector<double> to_vector(const char* where, const char* parameter, const AnyArray& a) {
  const std::string want = "a 1-D float64 array";
  require_float64(where, parameter, want, a);
  if (a.ndim() != 1) bad_array(where, parameter, want, a);
  std::vector<double> v(a.shape(0));
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = at(a, i);
  return v;
}

// --- names -----------------------------------------------------------------------------------

hp::Scenario scenario_named(const std::string& name) {
  if (const auto s = hp::scenario_from_name(name)) return *s;
  std::string known;
  for (const auto& i : hp::scenario_table) known += (known.empty() ? "" : ", ") + std::string(i.name);
  throw std::invalid_argument("hosm: parameter 'scenario' must be one of " + known + ", got '" +
                              name + "'");
}

bool is_rk4(const std::string& integrator) {
  if (integrator == "rk4") return true;
  if (integrator == "euler") return false;
  throw std::invalid_argument("hosm: parameter 'integrator' must be 'euler' or 'rk4', got '" +
                              integrator + "'");
}

// --- traces ----------------------------------------------------------------------------------

nb::dict metrics_dict(const hp::ScenarioTrace<double>& tr, const hp::ScenarioMetrics<double>& m) {
  nb::dict d;
  d["scenario"] = std::string(hp::info(tr.scenario).name);
  d["T"] = tr.settings.sample_period;
  d["substeps"] = tr.settings.substeps;
  d["integrator"] = std::string(tr.integrator);
  d["tf"] = tr.settings.tf;
  d["max_abs_sigma"] = m.max_abs_sigma;
  d["hf_fraction"] = m.hf_fraction;
  d["mean_abs_dudot_change"] = m.mean_abs_dudot_change;
  if (m.max_abs_estimation_error) d["max_abs_estimation_error"] = *m.max_abs_estimation_error;
  else d["max_abs_estimation_error"] = nb::none();
  return d;
}

/// A recorded run and its measures (computed with the GIL released by the caller).
struct Recorded {
  hp::ScenarioTrace<double> trace;
  std::vector<double> u_dot;  ///< K values: the K − 1 forward differences, then NaN
  std::optional<hp::ScenarioMetrics<double>> metrics;
};

Recorded finish(hp::ScenarioTrace<double>&& trace, bool measures_must_work) {
  Recorded r{std::move(trace), {}, std::nullopt};
  const double T = r.trace.settings.sample_period;
  try {
    r.u_dot = hosm::analysis::numeric_derivative(r.trace.u, T);
    r.metrics = hp::measure(r.trace);
  } catch (const std::invalid_argument&) {
    if (measures_must_work) throw;
    r.u_dot.clear();
  }
  r.u_dot.resize(r.trace.size(), std::numeric_limits<double>::quiet_NaN());
  return r;
}

nb::dict to_dict(Recorded&& r) {
  nb::dict d;
  hp::ScenarioTrace<double>& tr = r.trace;
  const std::size_t K = tr.size();
  d["metrics"] = r.metrics ? nb::object(metrics_dict(tr, *r.metrics)) : nb::none();
  const auto estimate = [K](std::vector<double>& v) {
    if (v.empty()) v.assign(K, std::numeric_limits<double>::quiet_NaN());
    return to_numpy(std::move(v));
  };
  d["t"] = to_numpy(std::move(tr.t));
  d["sigma"] = to_numpy(std::move(tr.sigma));
  d["u"] = to_numpy(std::move(tr.u));
  d["u_dot"] = to_numpy(std::move(r.u_dot));
  d["u_act"] = to_numpy(std::move(tr.u_act));
  d["f"] = to_numpy(std::move(tr.f));
  d["f_hat"] = estimate(tr.f_hat);
  d["f_hat_smooth"] = estimate(tr.f_hat_smooth);
  return d;
}

nb::dict paper_run(const std::string& scenario, double T, int substeps, std::optional<double> tf,
                   double sigma0, const std::string& integrator) {
  const hp::Scenario s = scenario_named(scenario);
  const bool rk4 = is_rk4(integrator);
  hp::RunSettings<double> settings = hp::paper_settings(s);
  settings.sample_period = T;
  settings.substeps = substeps;
  if (tf) settings.tf = *tf;
  settings.sigma0 = sigma0;
  hosm::enforce(settings.check());
  hosm::enforce(hosm::config::require(settings.tf / settings.sample_period <= 1e7, "paper.run",
                                      "tf", settings.tf, "at most 1e7 sample periods (as paper_figures)"));
  std::optional<Recorded> r;
  {
    nb::gil_scoped_release release;
    r = finish(rk4 ? hp::run_scenario<hosm::RK4>(s, settings)
                   : hp::run_scenario<hosm::ExplicitEuler>(s, settings),
               true);
  }
  return to_dict(std::move(*r));
}

// --- batches ---------------------------------------------------------------------------------

/// The batch scenario of the designed eq. (14) controller on the calibration family
/// (hosm::design::family, design/family_batch.hpp); the other batch scenarios are the paper's.
constexpr const char* designed_scenario = "smooth_designed";

bool is_designed(const std::string& scenario) { return scenario == designed_scenario; }

/// The table layout of a batch scenario (a paper scenario or "smooth_designed").
hp::BatchLayout batch_layout_named(const std::string& scenario) {
  if (is_designed(scenario)) return hdf::batch_layout();
  return hp::batch_layout(scenario_named(scenario));
}

/// The table of a batch as a span, after checking its dtype and shape.
std::span<const double> batch_table(const std::string& scenario, const AnyArray& table) {
  const std::size_t width = batch_layout_named(scenario).names.size();
  const std::string want = "a C-contiguous float64 array of shape (B, " + std::to_string(width) + ")";
  require_float64("simulate_batch", "params", want, table);
  if (table.ndim() != 2 || table.shape(1) != width ||
      (table.shape(0) > 1 && table.stride(0) != static_cast<std::int64_t>(width)) ||
      (table.shape(1) > 1 && table.stride(1) != 1))
    bad_array("simulate_batch", "params", want, table);
  return {static_cast<const double*>(table.data()), table.shape(0) * width};
}

/// "smooth_designed" rows: hosm::design::family::run_batch, (B, 6) metrics.
Array2 simulate_designed_batch(std::span<const double> values, std::size_t rows, int substeps,
                               bool rk4, unsigned threads) {
  std::vector<hdf::BatchMetrics> out(rows);
  {
    nb::gil_scoped_release release;
    if (rk4) hdf::run_batch<hosm::RK4>(values, substeps, out, threads);
    else hdf::run_batch<hosm::ExplicitEuler>(values, substeps, out, threads);
  }
  constexpr std::size_t n = hdf::batch_metric_names.size();
  std::vector<double> flat;
  flat.reserve(rows * n);
  for (const hdf::BatchMetrics& m : out)
    flat.insert(flat.end(), {m.max_abs_sigma, m.predicted_max_abs_sigma, m.inside,
                             m.observer_converged, m.filter_converged, m.diverged});
  return to_numpy_2d(std::move(flat), rows, n);
}

Array2 simulate_batch(const std::string& scenario, const AnyArray& table, int substeps,
                      const std::string& integrator, unsigned threads) {
  const bool rk4 = is_rk4(integrator);
  const std::span<const double> values = batch_table(scenario, table);
  const std::size_t rows = table.shape(0);
  if (is_designed(scenario)) return simulate_designed_batch(values, rows, substeps, rk4, threads);
  const hp::Scenario s = scenario_named(scenario);
  std::vector<hp::BatchMetrics> out(rows);
  {
    nb::gil_scoped_release release;
    if (rk4) hp::run_batch<hosm::RK4>(s, values, substeps, out, threads);
    else hp::run_batch<hosm::ExplicitEuler>(s, values, substeps, out, threads);
  }
  std::vector<double> flat;
  flat.reserve(rows * 4);
  for (const hp::BatchMetrics& m : out)
    flat.insert(flat.end(), {m.max_abs_sigma, m.hf_fraction, m.mean_abs_dudot_change,
                             m.max_abs_estimation_error});
  return to_numpy_2d(std::move(flat), rows, 4);
}

/// Rows first … first + n − 1 of the calibration family drawn from `seed`
/// (hosm::design::family::draw_rows), (n, 20) in "smooth_designed" column order.
Array2 draw_design_family(std::uint32_t seed, std::int64_t first, std::int64_t n) {
  if (n < 0) throw std::invalid_argument("draw_design_family: parameter 'n' must be >= 0, got " +
                                         std::to_string(n));
  if (first < 0)
    throw std::invalid_argument("draw_design_family: parameter 'first' must be >= 0, got " +
                                std::to_string(first));
  const std::size_t rows = static_cast<std::size_t>(n);
  std::vector<double> flat(rows * hdf::batch_columns.size());
  {
    nb::gil_scoped_release release;
    hdf::draw_rows(seed, first, flat);
  }
  return to_numpy_2d(std::move(flat), rows, hdf::batch_columns.size());
}

// --- controllers -----------------------------------------------------------------------------

/// The Python name of a bound law.
template <class Law>
const char* name_of();

/// A controller as Python sees it: the C++ SampledController (its gains, states and counters).
template <class Law>
struct PyController {
  hosm::SampledController<Law> controller;
};

/// One gain of a bound law as Python names it, and where it sits in the law's nested
/// `Gains` aggregate (controllers/sum.hpp, deadband.hpp, disturbance_compensation.hpp).
template <class Law>
struct GainField {
  const char* name;
  double& (*at)(typename Law::Gains&);
};

/// The Python gains of a bound law, in constructor order (specialised per law below).
template <class Law>
struct GainFields;

/// The gains of the law now, by their Python names (a new dict).
template <class Law>
nb::dict gains_dict(const Law& law) {
  typename Law::Gains g = law.gains();
  nb::dict d;
  for (const auto& f : GainFields<Law>::list) d[f.name] = f.at(g);
  return d;
}

/// `set_gains(**gains)`: the law's gains now with the named ones replaced, then the C++
/// set_gains, which validates them all and changes nothing when one is bad (its message, naming
/// the parameter and value, becomes the ValueError). Unknown names are a ValueError too.
template <class Law>
void set_gains_from(const char* type, hosm::SampledController<Law>& c, const nb::kwargs& kw) {
  typename Law::Gains g = c.gains();
  for (const auto& [key, value] : kw) {
    const std::string name = nb::cast<std::string>(key);
    const GainField<Law>* field = nullptr;
    for (const auto& f : GainFields<Law>::list)
      if (name == f.name) field = &f;
    if (field == nullptr) {
      std::string known;
      for (const auto& f : GainFields<Law>::list)
        known += std::string(known.empty() ? "" : ", ") + f.name;
      throw std::invalid_argument(std::string(type) + ".set_gains: unknown gain '" + name +
                                  "' (the gains are " + known + ")");
    }
    field->at(g) = nb::cast<double>(value);
  }
  hosm::enforce(c.set_gains(g));
}

/// What the law exposes of its states (telemetry), by what it has.
template <class Law>
void law_telemetry(const Law& law, nb::dict& d) {
  using Comp = hp::detail::compensation_of<Law>;
  if constexpr (Comp::present) {
    d["f_hat"] = Comp::get(law).estimate();
    d["f_hat_smooth"] = Comp::get(law).smooth_estimate();
  }
  if constexpr (requires { law.integral(); }) {
    if (!d.contains("integral")) d["integral"] = law.integral();
  }
  if constexpr (requires { law.term(); }) law_telemetry(law.term(), d);  // Deadbanded
  if constexpr (requires { law.terms(); })  // LawSum: each term's own
    std::apply([&d](const auto&... term) { (law_telemetry(term, d), ...); }, law.terms());
}

template <class Law>
nb::class_<PyController<Law>> bind_controller(nb::module_& m, const char* name, const char* doc) {
  using P = PyController<Law>;
  nb::class_<P> cls(m, name, doc);
  cls.def("compute", [](P& p, double sigma) { return p.controller.compute(sigma); }, "sigma"_a,
          "u_k and its status from the prior state and sigma_k, as a SampleResult; changes "
          "nothing (the same sigma_k gives the same result twice).")
      .def(
          "commit",
          [](P& p, const hosm::SampleResult<double>& result, double u_applied) {
            p.controller.commit(result, u_applied);
          },
          "result"_a, "u_applied"_a,
          "Every state to sample k+1, with sigma_k from the result and the control really "
          "applied.")
      .def("reset", [](P& p) { p.controller.reset(); }, "Back to the initial states.")
      .def(
          "process",
          [](P& p, const AnyArray& sigma) {
            std::vector<double> s = to_vector(name_of<Law>(), "sigma", sigma);
            {
              nb::gil_scoped_release release;
              for (double& x : s) {
                const auto result = p.controller.compute(x);
                p.controller.commit(result, result.u);
                x = result.u;
              }
            }
            return to_numpy(std::move(s));
          },
          "sigma"_a,
          "compute then commit (with u_applied = u) for each sigma_k of a float64 array, in "
          "C++ with the GIL released; returns the controls u_k.")
      .def("copy", [](const P& p) { return P(p); }, "An independent copy (states included).")
      .def_prop_ro("sample_period", [](const P& p) { return p.controller.sample_period(); })
      .def_prop_ro("sample_index", [](const P& p) { return p.controller.sample_index(); })
      .def_prop_ro(
          "gains", [](const P& p) { return gains_dict(p.controller.law()); },
          "The gains now, by name (a new dict; set_gains changes them).")
      .def(
          "set_gains",
          [](P& p, const nb::kwargs& kw) { set_gains_from(name_of<Law>(), p.controller, kw); },
          "set_gains(**gains): replaces the named gains and keeps every state (bumpless: the "
          "integrals and observer states carry on). All gains are checked first; a bad one "
          "raises ValueError naming it and its value, and changes nothing.")
      .def_prop_ro(
          "telemetry",
          [](const P& p) {
            nb::dict d;
            d["sample_index"] = p.controller.sample_index();
            d["fault_count"] = p.controller.fault_count();
            d["law_resets"] = p.controller.law_resets();
            d["stale_results"] = p.controller.stale_results();
            d["last_sample_faulted"] = p.controller.last_sample_faulted();
            law_telemetry(p.controller.law(), d);
            return d;
          },
          "The controller's counters (SampledController's fault policy) and the law's "
          "estimates: f_hat / f_hat_smooth for the laws with the observer (15) and filter (16), "
          "integral for the super-twisting and smooth PI terms.");
  return cls;
}

// The laws bound, each with its Python name.
using Eq14L = hp::Eq14Law<double>;
using Eq18L = hp::Eq18Law<double>;
using Eq19L = hp::Eq19Law<double>;
using SuperTwistingL = hosm::SuperTwisting<double>;
using ImplicitSuperTwistingL = hosm::ImplicitSuperTwisting<double>;
using SmoothPIL = hosm::SmoothPI<double>;
using FirstOrderSMCL = hosm::FirstOrderSMC<double>;
using ContinuousFirstOrderL = hosm::ContinuousFirstOrder<double>;
using BoundaryLayerL = hosm::BoundaryLayer<double>;
using LinearL = hosm::Linear<double>;

template <> const char* name_of<Eq14L>() { return "Eq14"; }
template <> const char* name_of<Eq18L>() { return "Eq18"; }
template <> const char* name_of<Eq19L>() { return "Eq19"; }
template <> const char* name_of<SuperTwistingL>() { return "SuperTwisting"; }
template <> const char* name_of<ImplicitSuperTwistingL>() { return "ImplicitSuperTwisting"; }
template <> const char* name_of<SmoothPIL>() { return "SmoothPI"; }
template <> const char* name_of<FirstOrderSMCL>() { return "FirstOrderSMC"; }
template <> const char* name_of<ContinuousFirstOrderL>() { return "ContinuousFirstOrder"; }
template <> const char* name_of<BoundaryLayerL>() { return "BoundaryLayer"; }
template <> const char* name_of<LinearL>() { return "Linear"; }

// The Python gain names: the constructors' keyword names, and for eqs. (14)/(18) also the gains
// of the filter cascade (16), which the constructors take at the paper's values.
#define HOSM_GAIN(NAME, EXPR) \
  GainField<L> { NAME, [](typename L::Gains& g) -> double& { return EXPR; } }
template <class L>
  requires std::same_as<L, Eq14L> || std::same_as<L, Eq18L>
struct GainFields<L> {
  static constexpr bool deadbanded = std::same_as<L, Eq18L>;
  static auto& smooth(typename L::Gains& g) {
    if constexpr (deadbanded) return std::get<1>(g.terms).term;
    else return std::get<1>(g.terms);
  }
  static std::vector<GainField<L>> make() {
    std::vector<GainField<L>> v{
        HOSM_GAIN("k", std::get<0>(g.terms).k),
        HOSM_GAIN("alpha1", smooth(g).alpha1),
        HOSM_GAIN("alpha0", smooth(g).alpha0),
        HOSM_GAIN("obs_rho1", std::get<2>(g.terms).observer.rho1),
        HOSM_GAIN("obs_rho0", std::get<2>(g.terms).observer.rho0),
        HOSM_GAIN("filter_lambda1", std::get<2>(g.terms).filter.first.lambda1),
        HOSM_GAIN("filter_lambda0", std::get<2>(g.terms).filter.first.lambda0),
        HOSM_GAIN("filter_manifold_gain", std::get<2>(g.terms).filter.second.manifold_gain),
        HOSM_GAIN("filter_k1", std::get<2>(g.terms).filter.second.k1),
        HOSM_GAIN("filter_k2", std::get<2>(g.terms).filter.second.k2)};
    if constexpr (deadbanded)
      v.insert(v.begin() + 3, HOSM_GAIN("deadband", std::get<1>(g.terms).width));
    return v;
  }
  static inline const std::vector<GainField<L>> list = make();
};
template <>
struct GainFields<Eq19L> {
  using L = Eq19L;
  static inline const std::vector<GainField<L>> list{
      HOSM_GAIN("k", std::get<0>(g.terms).k), HOSM_GAIN("rho1", std::get<1>(g.terms).rho1),
      HOSM_GAIN("rho0", std::get<1>(g.terms).rho0)};
};
#define HOSM_GAINS_2(LAW, A, B)                                                          \
  template <>                                                                           \
  struct GainFields<LAW> {                                                              \
    using L = LAW;                                                                      \
    static inline const std::vector<GainField<L>> list{HOSM_GAIN(#A, g.A), HOSM_GAIN(#B, g.B)}; \
  }
#define HOSM_GAINS_1(LAW, A)                                        \
  template <>                                                      \
  struct GainFields<LAW> {                                         \
    using L = LAW;                                                 \
    static inline const std::vector<GainField<L>> list{HOSM_GAIN(#A, g.A)}; \
  }
HOSM_GAINS_2(SuperTwistingL, rho1, rho0);
HOSM_GAINS_2(ImplicitSuperTwistingL, rho1, rho0);
HOSM_GAINS_2(SmoothPIL, alpha1, alpha0);
HOSM_GAINS_2(BoundaryLayerL, rho, epsilon);
HOSM_GAINS_1(FirstOrderSMCL, rho);
HOSM_GAINS_1(ContinuousFirstOrderL, rho);
HOSM_GAINS_1(LinearL, k);
#undef HOSM_GAINS_1
#undef HOSM_GAINS_2
#undef HOSM_GAIN

template <class... Laws>
struct LawList {};
using BoundLaws = LawList<Eq14L, Eq18L, Eq19L, SuperTwistingL, ImplicitSuperTwistingL, SmoothPIL,
                          FirstOrderSMCL, ContinuousFirstOrderL, BoundaryLayerL, LinearL>;

// --- loops -----------------------------------------------------------------------------------

using SlidingPlant = hosm::SlidingVariablePlant<double, hp::DisturbanceFamily>;
using hosm::python::StateSpacePlant;
using Lag = hosm::SecondOrderLag<double>;

hosm::ConfigStatus config_horizon(const hp::RunSettings<double>& s) {
  return hosm::config::first_error(
      hosm::config::require(s.substeps >= 1, "simulate", "substeps", s.substeps, ">= 1"),
      hosm::config::require(std::isfinite(s.tf) && s.tf >= 0.0 &&
                                s.tf / s.sample_period <= 1e7,
                            "simulate", "tf", s.tf, "finite, >= 0 and at most 1e7 samples"));
}

template <class Integ, class Plant, class Law, class Act>
Recorded record(const Plant& plant, const hosm::SampledController<Law>& c, const Act& actuator,
                int substeps, double tf) {
  hp::RunSettings<double> settings;
  settings.sample_period = c.sample_period();
  settings.substeps = substeps;
  settings.tf = tf;
  if constexpr (std::same_as<Plant, SlidingPlant>) settings.sigma0 = plant.initial_state();
  else settings.sigma0 = plant.output(0.0, plant.initial_state());
  hosm::enforce(config_horizon(settings));
  nb::gil_scoped_release release;
  // The scenario id is only a label here; the trace holds this plant, law and actuator.
  return finish(hp::detail::record_plant_run<Integ>(hp::Scenario::smooth, settings, plant, c,
                                                    actuator),
                false);
}

template <class Law>
nb::object simulate_with(const PyController<Law>& c, nb::handle plant, nb::handle actuator,
                         int substeps, double tf, bool rk4) {
  const auto with_plant = [&](const auto& p) -> nb::object {
    const auto with_actuator = [&](const auto& a) -> nb::object {
      if (rk4) return to_dict(record<hosm::RK4>(p, c.controller, a, substeps, tf));
      return to_dict(record<hosm::ExplicitEuler>(p, c.controller, a, substeps, tf));
    };
    if (actuator.is_none()) return with_actuator(hosm::IdealActuator<double>{});
    if (nb::isinstance<Lag>(actuator)) return with_actuator(nb::cast<const Lag&>(actuator));
    throw nb::type_error("simulate: 'actuator' must be None or hosm.SecondOrderLag");
  };
  if (nb::isinstance<SlidingPlant>(plant)) return with_plant(nb::cast<const SlidingPlant&>(plant));
  if (nb::isinstance<StateSpacePlant>(plant))
    return with_plant(nb::cast<const StateSpacePlant&>(plant));
  throw nb::type_error("simulate: 'plant' must be hosm.SlidingVariablePlant or hosm.StateSpacePlant");
}

template <class... Laws>
nb::object simulate_any(LawList<Laws...>, nb::handle controller, nb::handle plant,
                        nb::handle actuator, int substeps, double tf, bool rk4) {
  nb::object result;
  const bool found =
      ((nb::isinstance<PyController<Laws>>(controller)
            ? (result = simulate_with<Laws>(nb::cast<const PyController<Laws>&>(controller), plant,
                                            actuator, substeps, tf, rk4),
               true)
            : false) ||
       ...);
  if (!found) throw nb::type_error("simulate: 'controller' must be one of hosm's controllers");
  return result;
}

StateSpacePlant make_state_space(const AnyArray& A, const AnyArray& B, const AnyArray& C,
                                 std::optional<AnyArray> D, std::optional<AnyArray> x0,
                                 const hp::DisturbanceFamily& f) {
  constexpr const char* where = "StateSpacePlant";
  const std::string square = "a float64 array of shape (n, n), 1 <= n <= " +
                             std::to_string(StateSpacePlant::max_states);
  require_float64(where, "A", square, A);
  if (A.ndim() != 2 || A.shape(0) != A.shape(1) || A.shape(0) < 1 ||
      A.shape(0) > static_cast<std::size_t>(StateSpacePlant::max_states))
    bad_array(where, "A", square, A);
  const std::size_t n = A.shape(0);
  const std::string ns = std::to_string(n);
  const auto column = [&](const char* name, const AnyArray& a, bool row) {
    const std::string want = "a float64 array of shape (" + ns + ",) or " +
                             (row ? "(1, " + ns + ")" : "(" + ns + ", 1)");
    require_float64(where, name, want, a);
    const bool ok = (a.ndim() == 1 && a.shape(0) == n) ||
                    (a.ndim() == 2 && a.shape(row ? 0 : 1) == 1 && a.shape(row ? 1 : 0) == n);
    if (!ok) bad_array(where, name, want, a);
    StateSpacePlant::Vec v(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i)
      v(static_cast<Eigen::Index>(i)) = a.ndim() == 1 ? at(a, i) : (row ? at(a, 0, i) : at(a, i, 0));
    return v;
  };
  StateSpacePlant::Mat a(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      a(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = at(A, i, j);
  const StateSpacePlant::Vec b = column("B", B, false);
  const StateSpacePlant::Vec c = column("C", C, true);
  if (D) {
    const std::string want = "a float64 array of shape (1, 1), (1,) or (), equal to 0";
    require_float64(where, "D", want, *D);
    std::size_t size = 1;
    for (std::size_t i = 0; i < D->ndim(); ++i) size *= D->shape(i);
    if (D->ndim() > 2 || size != 1) bad_array(where, "D", want, *D);
    const double d = *static_cast<const double*>(D->data());
    hosm::enforce(hosm::config::require(
        d == 0.0, where, "D", d,
        "0 (no direct feedthrough: the loop reads sigma_k before it computes u_k)"));
  }
  StateSpacePlant::Vec x = StateSpacePlant::Vec::Zero(static_cast<Eigen::Index>(n));
  if (x0) x = column("x0", *x0, false);
  return StateSpacePlant(std::move(a), b, c, x, f);
}

template <class Array>
nb::object eigen_to_numpy(const Array& v, bool matrix) {
  std::vector<double> data;
  for (Eigen::Index i = 0; i < v.rows(); ++i)
    for (Eigen::Index j = 0; j < v.cols(); ++j) data.push_back(v(i, j));
  if (matrix)
    return nb::cast(to_numpy_2d(std::move(data), static_cast<std::size_t>(v.rows()),
                                static_cast<std::size_t>(v.cols())));
  return nb::cast(to_numpy(std::move(data)));
}

}  // namespace

NB_MODULE(_core, m) {
  m.doc() = "hosm's C++ core (nanobind): paper scenarios, batches, controllers and loops.";

  // --- the controllers' protocol ---
  nb::class_<hosm::SampleResult<double>>(
      m, "SampleResult",
      "What a controller's compute(sigma_k) found: u (u_k) and status; pass it to commit.")
      .def_ro("u", &hosm::SampleResult<double>::u, "u_k, the control to apply.")
      .def_prop_ro(
          "status",
          [](const hosm::SampleResult<double>& r) { return std::string(hosm::to_string(r.status)); },
          "'ok', 'held_nonfinite', 'held_implausible', 'law_reset' or 'out_of_range'.")
      .def_prop_ro(
          "sigma", [](const hosm::SampleResult<double>& r) { return r.sigma(); },
          "sigma_k as given to compute.")
      .def_prop_ro(
          "sample_index", [](const hosm::SampleResult<double>& r) { return r.sample_index(); },
          "k.");

  // --- scenarios ---
  nb::list names;
  for (const auto& i : hp::scenario_table) names.append(std::string(i.name));
  m.attr("scenario_names") = names;
  m.def("scenario_tf", [](const std::string& s) { return hp::info(scenario_named(s)).tf; },
        "scenario"_a, "The paper's run length of a scenario [s].");
  m.def("paper_run", &paper_run, "scenario"_a, "T"_a, "substeps"_a, "tf"_a.none(), "sigma0"_a,
        "integrator"_a, "hosm::paper::run_scenario + measure (GIL released); a dict of arrays.");

  // --- batches ---
  nb::list batch_scenarios;
  for (const auto& i : hp::scenario_table)
    if (i.id != hp::Scenario::smooth_no_filter && i.id != hp::Scenario::smooth_levant_filter)
      batch_scenarios.append(std::string(i.name));  // the study variants are not batch scenarios
  batch_scenarios.append(designed_scenario);
  m.attr("batch_scenario_names") = batch_scenarios;
  m.def(
      "batch_columns",
      [](const std::string& s) {
        nb::list l;
        for (const auto n : batch_layout_named(s).names) l.append(std::string(n));
        return l;
      },
      "scenario"_a);
  m.def(
      "batch_defaults",
      [](const std::string& s) {
        nb::list l;
        for (const double d : batch_layout_named(s).defaults) l.append(d);
        return l;
      },
      "scenario"_a);
  nb::list metric_names;
  for (const auto n : hp::batch_metric_names) metric_names.append(std::string(n));
  m.attr("batch_metric_names") = metric_names;
  m.def(
      "scenario_metric_names",
      [](const std::string& s) {
        nb::list l;
        if (is_designed(s)) {
          for (const auto n : hdf::batch_metric_names) l.append(std::string(n));
        } else {
          (void)scenario_named(s);
          for (const auto n : hp::batch_metric_names) l.append(std::string(n));
        }
        return l;
      },
      "scenario"_a, "The metric names of a batch scenario's result, in column order.");
  m.def(
      "batch_default_substeps",
      [](const std::string& s) {
        if (is_designed(s)) return hdf::default_substeps;
        return hp::paper_settings<double>(scenario_named(s)).substeps;
      },
      "scenario"_a, "Sub-steps per sample of a scenario's runs (the paper's 100; 10 for smooth_designed).");
  m.def(
      "check_batch",
      [](const std::string& scenario, const AnyArray& table, int substeps) {
        const std::span<const double> values = batch_table(scenario, table);
        if (is_designed(scenario)) hdf::check_batch(values, substeps);
        else hp::check_batch(scenario_named(scenario), values, substeps);
      },
      "scenario"_a, "params"_a, "substeps"_a,
      "check_batch: ValueError 'row i: ...' for the first bad row; runs nothing.");
  m.def("simulate_batch", &simulate_batch, "scenario"_a, "params"_a, "substeps"_a,
        "integrator"_a, "threads"_a,
        "hosm::paper::run_batch (or hosm::design::family::run_batch for smooth_designed) on "
        "std::threads (GIL released); (B, M) metrics.");
  m.def("draw_design_family", &draw_design_family, "seed"_a, "first"_a, "n"_a,
        "hosm::design::family::draw_rows (GIL released): rows first..first+n-1 of the "
        "calibration family of seed `seed`, (n, 20) in smooth_designed column order.");

  // --- disturbance, plants, actuator ---
  nb::class_<hp::DisturbanceFamily>(m, "DisturbanceFamily",
                                    "f(sigma, t) = a*(exp(sigma) - 1) + b*sin(omega*t + phase) + "
                                    "offset; the defaults are the paper's f (Section II).")
      .def(
          "__init__",
          [](hp::DisturbanceFamily* self, double a, double b, double omega, double phase,
             double offset) {
            const hp::DisturbanceFamily f{a, b, omega, phase, offset};
            hosm::enforce(f.check());
            new (self) hp::DisturbanceFamily(f);
          },
          "a"_a = 1.0, "b"_a = 1.0, "omega"_a = 1.0, "phase"_a = 0.0, "offset"_a = 0.0)
      .def("__call__", [](const hp::DisturbanceFamily& f, double sigma, double t) { return f(sigma, t); },
           "sigma"_a, "t"_a)
      .def_ro("a", &hp::DisturbanceFamily::a)
      .def_ro("b", &hp::DisturbanceFamily::b)
      .def_ro("omega", &hp::DisturbanceFamily::omega)
      .def_ro("phase", &hp::DisturbanceFamily::phase)
      .def_ro("offset", &hp::DisturbanceFamily::offset);

  nb::class_<SlidingPlant>(m, "SlidingVariablePlant",
                           "The paper's plant (1): dsigma/dt = f(sigma, t) + u_act.")
      .def(nb::init<double, hp::DisturbanceFamily>(), "sigma0"_a = 1.0,
           "disturbance"_a = hp::DisturbanceFamily{})
      .def_prop_ro("sigma0", [](const SlidingPlant& p) { return p.initial_state(); })
      .def("disturbance", [](const SlidingPlant& p, double t, double sigma) { return p.disturbance(t, sigma); },
           "t"_a, "sigma"_a);

  nb::class_<StateSpacePlant>(m, "StateSpacePlant",
                              "dx/dt = A x + B (u_act + f(sigma, t)), sigma = C x (SISO, n <= 16, "
                              "D must be 0).")
      .def(
          "__init__",
          [](StateSpacePlant* self, const AnyArray& A, const AnyArray& B, const AnyArray& C,
             std::optional<AnyArray> D, std::optional<AnyArray> x0,
             const hp::DisturbanceFamily& f) {
            new (self) StateSpacePlant(make_state_space(A, B, C, D, x0, f));
          },
          "A"_a, "B"_a, "C"_a, "D"_a.none() = nb::none(), "x0"_a.none() = nb::none(),
          "disturbance"_a = hp::DisturbanceFamily{0.0, 0.0, 1.0, 0.0, 0.0})
      .def_prop_ro("states", &StateSpacePlant::states)
      .def_prop_ro("A", [](const StateSpacePlant& p) { return eigen_to_numpy(p.A(), true); })
      .def_prop_ro("B", [](const StateSpacePlant& p) { return eigen_to_numpy(p.B(), false); })
      .def_prop_ro("C", [](const StateSpacePlant& p) { return eigen_to_numpy(p.C(), false); })
      .def_prop_ro("x0", [](const StateSpacePlant& p) { return eigen_to_numpy(p.x0(), false); });

  nb::class_<Lag>(m, "SecondOrderLag", "The paper's actuator (17): 1/(mu s + 1)^2.")
      .def(nb::init<double>(), "mu"_a = 0.001)
      .def_prop_ro("mu", &Lag::time_constant);

  // --- controllers ---
  bind_controller<Eq14L>(m, "Eq14", "Eq. (14): -k sigma - alpha1 sig(sigma)^1/2 - alpha0 "
                                    "int sig(sigma)^1/3 - f_smooth, observer (15), filter (16).")
      .def(
          "__init__",
          [](PyController<Eq14L>* self, double T, double k, double alpha1, double alpha0,
             double obs_rho1, double obs_rho0) {
            const hp::Eq14Gains g{k, alpha1, alpha0, obs_rho1, obs_rho0};
            new (self) PyController<Eq14L>{
                hosm::SampledController<Eq14L>(hp::make_law(g), T)};
          },
          "T"_a = 1e-3, "k"_a = 10.0, "alpha1"_a = 0.05, "alpha0"_a = 5.0, "obs_rho1"_a = 3.0,
          "obs_rho0"_a = 4.0);
  bind_controller<Eq18L>(m, "Eq18", "Eq. (18): eq. (14)'s form with a deadband on the smooth "
                                    "term (for the actuator 17).")
      .def(
          "__init__",
          [](PyController<Eq18L>* self, double T, double k, double alpha1, double alpha0,
             double deadband, double obs_rho1, double obs_rho0) {
            const hp::Eq18Gains g{k, alpha1, alpha0, deadband, obs_rho1, obs_rho0};
            new (self) PyController<Eq18L>{
                hosm::SampledController<Eq18L>(hp::make_law(g), T)};
          },
          "T"_a = 1e-3, "k"_a = 10.0, "alpha1"_a = 0.01, "alpha0"_a = 1.0, "deadband"_a = 2.5e-6,
          "obs_rho1"_a = 3.0, "obs_rho0"_a = 4.0);
  bind_controller<Eq19L>(m, "Eq19", "Eq. (19): -k sigma - rho1 sig(sigma)^1/2 - rho0 "
                                    "int sign(sigma) (super-twisting).")
      .def(
          "__init__",
          [](PyController<Eq19L>* self, double T, double k, double rho1, double rho0) {
            new (self) PyController<Eq19L>{
                hosm::SampledController<Eq19L>(hp::make_law(hp::Eq19Gains{k, rho1, rho0}), T)};
          },
          "T"_a = 1e-3, "k"_a = 10.0, "rho1"_a = 1.05, "rho0"_a = 1.4);

  // Single-term laws: (gain names, the law from the gains).
  const auto two_gain = [&m]<class Law>(const char* name, const char* doc, const char* g1,
                                        const char* g2) {
    bind_controller<Law>(m, name, doc)
        .def(
            "__init__",
            [](PyController<Law>* self, double a, double b, double T) {
              new (self) PyController<Law>{hosm::SampledController<Law>(Law(a, b), T)};
            },
            nb::arg(g1), nb::arg(g2), "T"_a = 1e-3);
  };
  const auto one_gain = [&m]<class Law>(const char* name, const char* doc, const char* g1) {
    bind_controller<Law>(m, name, doc)
        .def(
            "__init__",
            [](PyController<Law>* self, double a, double T) {
              new (self) PyController<Law>{hosm::SampledController<Law>(Law(a), T)};
            },
            nb::arg(g1), "T"_a = 1e-3);
  };
  two_gain.operator()<SuperTwistingL>(
      "SuperTwisting", "Eq. (6): -rho1 sig(sigma)^1/2 - rho0 int sign(sigma), explicit Euler.",
      "rho1", "rho0");
  two_gain.operator()<ImplicitSuperTwistingL>(
      "ImplicitSuperTwisting", "Eq. (6) discretized implicitly (no chattering from sampling).",
      "rho1", "rho0");
  two_gain.operator()<SmoothPIL>(
      "SmoothPI", "The smooth terms of eq. (14): -alpha1 sig(sigma)^1/2 - alpha0 int sig(sigma)^1/3.",
      "alpha1", "alpha0");
  two_gain.operator()<BoundaryLayerL>(
      "BoundaryLayer", "-rho sat(sigma/epsilon), the boundary-layer first-order law.", "rho",
      "epsilon");
  one_gain.operator()<FirstOrderSMCL>("FirstOrderSMC", "Eq. (4)'s sign law: -rho sign(sigma).",
                                      "rho");
  one_gain.operator()<ContinuousFirstOrderL>(
      "ContinuousFirstOrder", "Eq. (4): -rho sig(sigma)^1/2.", "rho");
  one_gain.operator()<LinearL>("Linear", "-k sigma.", "k");

  m.def(
      "simulate",
      [](nb::handle controller, nb::handle plant, double tf, nb::handle actuator, int substeps,
         const std::string& integrator) {
        return simulate_any(BoundLaws{}, controller, plant, actuator, substeps, tf,
                            is_rk4(integrator));
      },
      "controller"_a, "plant"_a, "tf"_a, "actuator"_a.none() = nb::none(), "substeps"_a = 100,
      "integrator"_a = "euler",
      "A closed loop (sim/sampled_data_loop.hpp) of a copy of `controller` (its current state "
      "included; the object passed is not changed) with `plant` and `actuator`, recorded at "
      "every sample, in C++ with the GIL released.");
}
