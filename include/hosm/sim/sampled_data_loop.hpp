#pragma once
/// @file
/// The sampled-data loop of the paper's Section VII: a discrete-time controller, a zero-order
/// hold, an actuator and a continuous plant integrated with N fixed sub-steps per sample.
/// Equations: `docs/equations.md#sampled-data-loop`, `docs/equations.md#zoh`,
/// `docs/equations.md#sensor`.

#include "hosm/actuators/ideal.hpp"
#include "hosm/core/concepts.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/core/explicit_euler.hpp"
#include "hosm/sim/joint_state.hpp"
#include "hosm/sim/loop_settings.hpp"
#include "hosm/sim/sensor.hpp"

#include <cmath>
#include <concepts>
#include <cstdint>
#include <type_traits>
#include <utility>

namespace hosm {

/// What a `run`/`step` callback sees at sample k, after the controller's compute and before
/// its commit (so the controller's cached values, e.g. the observer's f̂_k, belong to k).
/// References are valid only during the callback.
template <class Loop>
struct LoopSample {
  /// The loop's scalar type.
  using scalar_type = typename Loop::scalar_type;
  std::int64_t index;                                ///< k
  scalar_type time;                                  ///< t_k = k·T
  const typename Loop::output_type& sigma;           ///< σ_k, what the controller saw (the sensor's reading)
  const typename Loop::signal_type& u;               ///< u_k, held on [t_k, t_{k+1})
  typename Loop::plant_input_type u_act;             ///< actuator output at t_k
  /// The plant (its parameters, e.g. a disturbance to evaluate at t_k).
  const typename Loop::plant_type& plant;
  /// The plant's state x(t_k).
  const typename Loop::plant_state_type& plant_state;
  /// The actuator's state at t_k (NoState for the ideal actuator).
  const typename Loop::actuator_state_type& actuator_state;
  /// The controller, between compute and commit: its cached values belong to sample k.
  const typename Loop::controller_type& controller;
  /// The plant's true output y_k = plant.output(t_k, x(t_k)), before the sensor (equal to
  /// `sigma` with the ideal sensor).
  const typename Loop::output_type& true_output;
  /// What the controller's compute found at sample k: `result.status` (the worst channel's),
  /// `result.channel_status(i)`, u_k.
  const typename Loop::controller_type::result_type& result;
};

/// A callback that records nothing.
struct NoRecording {
  /// Does nothing.
  template <class Sample>
  constexpr void operator()(const Sample&) const noexcept {}
};

/// Zero-order-hold loop: at t_k = k·T the controller reads σ_k = plant.output(t_k, x(t_k)) and
/// returns u_k; u_k is held constant over [t_k, t_{k+1}) while plant and actuator are
/// integrated jointly with `substeps` steps of τ = T/N of `Integ` (every RK4 stage sees the
/// same held u_k). The controller never runs inside the right-hand side.
///
/// At t = 0 the controller sees σ(0) from the plant's initial state, with all of its own
/// states at their initial values (`docs/equations.md#initial-conditions`: σ(0) = 1, states 0); the first
/// control u_0 is held over [0, T).
///
/// The continuous parts never see the controller's internals, and the controller sees the
/// plant only through σ. A full-state controller is composed by making the plant's
/// `output_type` the full state (or the pair σ, x) and the controller's `signal_type` that
/// type, with an actuator that maps the controller's signal to the plant's input.
///
/// T comes from the controller (`sample_period()`); N is an integer the user gives, never
/// derived from a floating-point ratio.
///
/// The sensor `Sn` (sim/sensor.hpp) stands between the plant's output and the controller: the
/// controller sees σ_k = sensor.measure(t_k, plant.output(t_k, x(t_k))), once per sample. The
/// default IdealSensor passes y_k through unchanged.
template <Plant P, Controller C, Actuator A = IdealActuator<typename C::signal_type>,
          class Integ = ExplicitEuler, class Sn = IdealSensor>
  requires Integrator<Integ> && Sensor<Sn, typename P::output_type, typename C::scalar_type> &&
           std::same_as<typename P::output_type, typename C::signal_type> &&
           std::same_as<typename A::input_type, typename C::signal_type> &&
           std::same_as<typename A::output_type, typename P::input_type> &&
           std::same_as<typename P::scalar_type, typename C::scalar_type>
class SampledDataLoop {
 public:
  /// The plant P.
  using plant_type = P;
  /// The controller C.
  using controller_type = C;
  /// The actuator A.
  using actuator_type = A;
  /// The sub-step integrator (Euler or RK4).
  using integrator_type = Integ;
  /// The sensor between the plant's output and the controller.
  using sensor_type = Sn;
  /// The scalar type shared by plant and controller.
  using scalar_type = typename C::scalar_type;
  /// The controller's signal type (what it outputs, and what it reads as σ).
  using signal_type = typename C::signal_type;
  /// The plant's measured output σ.
  using output_type = typename P::output_type;
  /// What the plant takes as input: the actuator's output u_act.
  using plant_input_type = typename P::input_type;
  /// The plant's continuous state.
  using plant_state_type = typename P::state_type;
  /// The actuator's continuous state.
  using actuator_state_type = typename A::state_type;
  /// Plant and actuator state, integrated jointly on each sub-step.
  using state_type = JointState<plant_state_type, actuator_state_type>;

  /// Precondition: check_loop_timing(T, substeps) (sim/loop_settings.hpp: 1 ≤ substeps ≤
  /// 10⁶, T and τ = T/N in the range the scalar type resolves), else std::invalid_argument.
  /// The sensor defaults to a default-constructed Sn (the ideal sensor).
  SampledDataLoop(P plant, C controller, A actuator, int substeps, Sn sensor = Sn{})
      : plant_(std::move(plant)),
        controller_(std::move(controller)),
        actuator_(std::move(actuator)),
        sensor_(std::move(sensor)),
        substeps_(substeps),
        x_{plant_.initial_state(), actuator_.initial_state()} {
    enforce(check_loop_timing(controller_.sample_period(), substeps));
  }

  /// The loop with the ideal actuator (u_act = u_held). Precondition: substeps ≥ 1.
  SampledDataLoop(P plant, C controller, int substeps)
    requires std::same_as<A, IdealActuator<signal_type>>
      : SampledDataLoop(std::move(plant), std::move(controller), A{}, substeps) {}

  /// The check of `substeps` (≥ 1) that the constructors enforce, without throwing.
  [[nodiscard]] static ConfigStatus check(int substeps) noexcept {
    return config::require(substeps >= 1 && substeps <= loop_limits::max_substeps,
                           "SampledDataLoop", "substeps", static_cast<double>(substeps),
                           ">= 1 and at most 1e6 (hosm/sim/loop_settings.hpp)");
  }
  /// The checks of the two constructors' argument lists, for `try_make<SampledDataLoop>(...)`
  /// (no exceptions). Plant, controller and actuator were validated when they were built.
  [[nodiscard]] static ConfigStatus check(const P&, const C& c, const A&, int substeps) noexcept {
    return check_loop_timing(c.sample_period(), substeps);
  }
  /// The check of the constructor with a sensor, for `try_make` (the sensor was validated when
  /// it was built).
  [[nodiscard]] static ConfigStatus check(const P&, const C& c, const A&, int substeps,
                                          const Sn&) noexcept {
    return check_loop_timing(c.sample_period(), substeps);
  }
  /// The check of the ideal-actuator constructor's argument list, for `try_make`.
  [[nodiscard]] static ConfigStatus check(const P&, const C& c, int substeps) noexcept
    requires std::same_as<A, IdealActuator<signal_type>>
  {
    return check_loop_timing(c.sample_period(), substeps);
  }

  /// Advance one sample period; `on_sample(LoopSample)` is called at t_k between the
  /// controller's compute and its commit.
  template <class Callback = NoRecording>
  void step(Callback&& on_sample = Callback{}) {
    const scalar_type T = controller_.sample_period();
    const scalar_type t_k = static_cast<scalar_type>(k_) * T;
    const output_type y = plant_.output(t_k, x_.plant);
    const output_type sigma = sensor_.measure(t_k, y);
    const auto result = controller_.compute(sigma);
    const signal_type& u = result.u;
    on_sample(LoopSample<SampledDataLoop>{k_, t_k, sigma, u, actuator_.output(x_.actuator, u),
                                          plant_, x_.plant, x_.actuator, controller_, y,
                                          result});
    controller_.commit(result, u);
    hold_and_integrate(u, T);
    ++k_;
  }

  /// Run until t = tf (samples k < ceil(tf/T), counting from the current sample), calling
  /// `on_sample` at every sample. Precondition: tf finite and ≥ 0.
  template <class Callback = NoRecording>
  void run(scalar_type tf, Callback&& on_sample = Callback{}) {
    const std::int64_t last = samples_until(tf);
    while (k_ < last) step(on_sample);
  }

  /// Number of samples from t = 0 up to (not including) tf: ceil(tf/T) with a 1e-9 relative
  /// allowance, so tf = 10, T = 1e-3 gives exactly 10 000. Precondition: check_horizon(tf).
  [[nodiscard]] std::int64_t samples_until(scalar_type tf) const {
    enforce(check_horizon(tf));
    const double ratio = static_cast<double>(tf) / static_cast<double>(controller_.sample_period());
    return static_cast<std::int64_t>(std::ceil(ratio - 1e-9 * (ratio > 1.0 ? ratio : 1.0)));
  }

  /// The check `run(tf)` and `samples_until(tf)` make, without throwing
  /// (check_loop_horizon, sim/loop_settings.hpp): tf finite, ≥ 0, at most 2^62 and 1/ε
  /// sample periods, and at most 10¹¹ plant sub-steps.
  [[nodiscard]] ConfigStatus check_horizon(scalar_type tf) const noexcept {
    return check_loop_horizon(controller_.sample_period(), substeps_, tf);
  }

  /// Back to t = 0: plant and actuator at their initial states, controller and sensor reset.
  void reset() {
    x_ = state_type{plant_.initial_state(), actuator_.initial_state()};
    controller_.reset();
    sensor_.reset();
    k_ = 0;
  }

  /// The index k of the next sample.
  [[nodiscard]] std::int64_t sample_index() const noexcept { return k_; }
  /// t_k = k·T of the next sample, from the integer counter.
  [[nodiscard]] scalar_type time() const noexcept {
    return static_cast<scalar_type>(k_) * controller_.sample_period();
  }
  /// N, the integrator sub-steps per sample (τ = T/N).
  [[nodiscard]] int substeps() const noexcept { return substeps_; }
  /// The plant's state at the current time.
  [[nodiscard]] const plant_state_type& plant_state() const noexcept { return x_.plant; }
  /// The actuator's state at the current time.
  [[nodiscard]] const actuator_state_type& actuator_state() const noexcept { return x_.actuator; }
  /// The plant.
  [[nodiscard]] const P& plant() const noexcept { return plant_; }
  /// The controller.
  [[nodiscard]] const C& controller() const noexcept { return controller_; }
  /// The controller, mutable (e.g. to read and reset its fault counters).
  [[nodiscard]] C& controller() noexcept { return controller_; }
  /// The actuator.
  [[nodiscard]] const A& actuator() const noexcept { return actuator_; }
  /// The sensor.
  [[nodiscard]] const Sn& sensor() const noexcept { return sensor_; }

 private:
  void hold_and_integrate(const signal_type& u_held, scalar_type T) {
    const scalar_type n = static_cast<scalar_type>(substeps_);
    const scalar_type tau = T / n;
    const auto rhs = [this, &u_held](scalar_type t, const state_type& x) {
      return state_type{
          plant_state_type(plant_.derivative(t, x.plant, actuator_.output(x.actuator, u_held))),
          actuator_state_type(actuator_.derivative(t, x.actuator, u_held))};
    };
    const scalar_type k = static_cast<scalar_type>(k_);
    for (int j = 0; j < substeps_; ++j) {
      const scalar_type t = T * (k + static_cast<scalar_type>(j) / n);
      x_ = Integ::step(rhs, t, x_, tau);
    }
  }

  P plant_;
  C controller_;
  A actuator_;
  Sn sensor_;
  int substeps_;
  state_type x_;
  std::int64_t k_ = 0;
};

/// `make_loop<Integ>(plant, controller, actuator, substeps)`: the loop with every other
/// template argument deduced, e.g. `hosm::make_loop<hosm::RK4>(plant, controller,
/// hosm::SecondOrderLag<double>{}, 100)`. Precondition: substeps ≥ 1.
template <class Integ = ExplicitEuler, Plant P, Controller C, Actuator A>
  requires Integrator<Integ>
[[nodiscard]] SampledDataLoop<P, C, A, Integ> make_loop(P plant, C controller, A actuator,
                                                        int substeps) {
  return SampledDataLoop<P, C, A, Integ>(std::move(plant), std::move(controller),
                                         std::move(actuator), substeps);
}

/// `make_loop<Integ>(plant, controller, actuator, substeps, sensor)`: the same with a sensor
/// between the plant's output and the controller (sim/sensor.hpp).
template <class Integ = ExplicitEuler, Plant P, Controller C, Actuator A, class Sn>
  requires Integrator<Integ> && Sensor<Sn, typename P::output_type, typename C::scalar_type>
[[nodiscard]] SampledDataLoop<P, C, A, Integ, Sn> make_loop(P plant, C controller, A actuator,
                                                            int substeps, Sn sensor) {
  return SampledDataLoop<P, C, A, Integ, Sn>(std::move(plant), std::move(controller),
                                             std::move(actuator), substeps, std::move(sensor));
}

/// `make_loop<Integ>(plant, controller, substeps)`: the same with the ideal actuator.
template <class Integ = ExplicitEuler, Plant P, Controller C>
  requires Integrator<Integ>
[[nodiscard]] SampledDataLoop<P, C, IdealActuator<typename C::signal_type>, Integ> make_loop(
    P plant, C controller, int substeps) {
  return SampledDataLoop<P, C, IdealActuator<typename C::signal_type>, Integ>(
      std::move(plant), std::move(controller), substeps);
}

}  // namespace hosm
