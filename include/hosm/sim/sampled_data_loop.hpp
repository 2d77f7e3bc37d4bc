#pragma once
/// @file
/// The sampled-data loop of the paper's Section VII: a discrete-time controller, a zero-order
/// hold, an actuator and a continuous plant integrated with N fixed sub-steps per sample.

#include "hosm/actuators/ideal.hpp"
#include "hosm/core/concepts.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/sim/euler.hpp"
#include "hosm/sim/joint_state.hpp"

#include <cmath>
#include <concepts>
#include <cstdint>
#include <type_traits>
#include <utility>

namespace hosm {

/// What a `run`/`step` observer sees at sample k, after the controller's output and before
/// its advance (so the controller's cached values, e.g. the observer's f̂_k, belong to k).
/// References are valid only during the callback.
template <class Loop>
struct LoopSample {
  using scalar_type = typename Loop::scalar_type;
  std::int64_t index;                                ///< k
  scalar_type time;                                  ///< t_k = k·T
  const typename Loop::output_type& sigma;           ///< σ_k, what the controller saw
  const typename Loop::signal_type& u;               ///< u_k, held on [t_k, t_{k+1})
  typename Loop::plant_input_type u_act;             ///< actuator output at t_k
  const typename Loop::plant_type& plant;
  const typename Loop::plant_state_type& plant_state;
  const typename Loop::actuator_state_type& actuator_state;
  const typename Loop::controller_type& controller;
};

/// Observer that records nothing.
struct NoRecording {
  template <class Sample>
  constexpr void operator()(const Sample&) const noexcept {}
};

/// Zero-order-hold loop: at t_k = k·T the controller reads σ_k = plant.output(t_k, x(t_k)) and
/// returns u_k; u_k is held constant over [t_k, t_{k+1}) while plant and actuator are
/// integrated jointly with `substeps` steps of τ = T/N of `Integ` (every RK4 stage sees the
/// same held u_k). The controller never runs inside the right-hand side.
///
/// At t = 0 the controller sees σ(0) from the plant's initial state, with all of its own
/// states at their initial values (paper-spec: σ(0) = 1, controller states 0); the first
/// control u_0 is held over [0, T).
///
/// The continuous parts never see the controller's internals, and the controller sees the
/// plant only through σ. A full-state controller is composed by making the plant's
/// `output_type` the full state (or the pair σ, x) and the controller's `signal_type` that
/// type, with an actuator that maps the controller's signal to the plant's input.
///
/// T comes from the controller (`sample_period()`); N is an integer the user gives, never
/// derived from a floating-point ratio.
template <Plant P, Controller C, Actuator A = IdealActuator<typename C::signal_type>,
          class Integ = Euler>
  requires Integrator<Integ> &&
           std::same_as<typename P::output_type, typename C::signal_type> &&
           std::same_as<typename A::input_type, typename C::signal_type> &&
           std::same_as<typename A::output_type, typename P::input_type> &&
           std::same_as<typename P::scalar_type, typename C::scalar_type>
class SampledDataLoop {
 public:
  using plant_type = P;
  using controller_type = C;
  using actuator_type = A;
  using integrator_type = Integ;
  using scalar_type = typename C::scalar_type;
  using signal_type = typename C::signal_type;
  using output_type = typename P::output_type;
  using plant_input_type = typename P::input_type;
  using plant_state_type = typename P::state_type;
  using actuator_state_type = typename A::state_type;
  using state_type = JointState<plant_state_type, actuator_state_type>;

  /// Precondition: substeps ≥ 1 (else std::invalid_argument).
  SampledDataLoop(P plant, C controller, A actuator, int substeps)
      : plant_(std::move(plant)),
        controller_(std::move(controller)),
        actuator_(std::move(actuator)),
        substeps_(substeps),
        x_{plant_.initial_state(), actuator_.initial_state()} {
    enforce(check(substeps));
  }

  SampledDataLoop(P plant, C controller, int substeps)
    requires std::same_as<A, IdealActuator<signal_type>>
      : SampledDataLoop(std::move(plant), std::move(controller), A{}, substeps) {}

  [[nodiscard]] static ConfigStatus check(int substeps) noexcept {
    return config::require(substeps >= 1, "SampledDataLoop", "substeps",
                           static_cast<double>(substeps), ">= 1");
  }
  /// The checks of the two constructors' argument lists, for `try_make<SampledDataLoop>(...)`
  /// (no exceptions). Plant, controller and actuator were validated when they were built.
  [[nodiscard]] static ConfigStatus check(const P&, const C&, const A&, int substeps) noexcept {
    return check(substeps);
  }
  [[nodiscard]] static ConfigStatus check(const P&, const C&, int substeps) noexcept
    requires std::same_as<A, IdealActuator<signal_type>>
  {
    return check(substeps);
  }

  /// Advance one sample period; `observe(LoopSample)` is called at t_k between the
  /// controller's output and its advance.
  template <class Observer = NoRecording>
  void step(Observer&& observe = Observer{}) {
    const scalar_type T = controller_.sample_period();
    const scalar_type t_k = static_cast<scalar_type>(k_) * T;
    const output_type sigma = plant_.output(t_k, x_.plant);
    const signal_type u = controller_.output(sigma);
    observe(LoopSample<SampledDataLoop>{k_, t_k, sigma, u, actuator_.output(x_.actuator, u),
                                        plant_, x_.plant, x_.actuator, controller_});
    controller_.advance(sigma, u);
    hold_and_integrate(u, T);
    ++k_;
  }

  /// Run until t = tf (samples k < ceil(tf/T), counting from the current sample), calling
  /// `observe` at every sample. Precondition: tf finite and ≥ 0.
  template <class Observer = NoRecording>
  void run(scalar_type tf, Observer&& observe = Observer{}) {
    const std::int64_t last = samples_until(tf);
    while (k_ < last) step(observe);
  }

  /// Number of samples from t = 0 up to (not including) tf: ceil(tf/T) with a 1e-9 relative
  /// allowance, so tf = 10, T = 1e-3 gives exactly 10 000. Precondition: check_horizon(tf).
  [[nodiscard]] std::int64_t samples_until(scalar_type tf) const {
    enforce(check_horizon(tf));
    const double ratio = static_cast<double>(tf) / static_cast<double>(controller_.sample_period());
    return static_cast<std::int64_t>(std::ceil(ratio - 1e-9 * (ratio > 1.0 ? ratio : 1.0)));
  }

  /// The check `run(tf)` and `samples_until(tf)` make, without throwing: tf finite, ≥ 0, and
  /// at most 2^62 sample periods (so that the sample count fits the integer counter).
  [[nodiscard]] ConfigStatus check_horizon(scalar_type tf) const noexcept {
    const ConfigStatus s = config::non_negative("SampledDataLoop", "tf", tf);
    if (!s.ok()) return s;
    const double ratio = static_cast<double>(tf) / static_cast<double>(controller_.sample_period());
    return config::require(ratio <= 0x1p62, "SampledDataLoop", "tf", static_cast<double>(tf),
                           "finite, >= 0 and at most 2^62 sample periods");
  }

  /// Back to t = 0: plant and actuator at their initial states, controller reset.
  void reset() {
    x_ = state_type{plant_.initial_state(), actuator_.initial_state()};
    controller_.reset();
    k_ = 0;
  }

  [[nodiscard]] std::int64_t sample_index() const noexcept { return k_; }
  [[nodiscard]] scalar_type time() const noexcept {
    return static_cast<scalar_type>(k_) * controller_.sample_period();
  }
  [[nodiscard]] int substeps() const noexcept { return substeps_; }
  [[nodiscard]] const plant_state_type& plant_state() const noexcept { return x_.plant; }
  [[nodiscard]] const actuator_state_type& actuator_state() const noexcept { return x_.actuator; }
  [[nodiscard]] const P& plant() const noexcept { return plant_; }
  [[nodiscard]] const C& controller() const noexcept { return controller_; }
  [[nodiscard]] C& controller() noexcept { return controller_; }
  [[nodiscard]] const A& actuator() const noexcept { return actuator_; }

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
  int substeps_;
  state_type x_;
  std::int64_t k_ = 0;
};

/// `make_loop<Integ>(plant, controller, actuator, substeps)`: the loop with every other
/// template argument deduced, e.g. `hosm::make_loop<hosm::RK4>(plant, controller,
/// hosm::SecondOrderLag<double>{}, 100)`. Precondition: substeps ≥ 1.
template <class Integ = Euler, Plant P, Controller C, Actuator A>
  requires Integrator<Integ>
[[nodiscard]] SampledDataLoop<P, C, A, Integ> make_loop(P plant, C controller, A actuator,
                                                        int substeps) {
  return SampledDataLoop<P, C, A, Integ>(std::move(plant), std::move(controller),
                                         std::move(actuator), substeps);
}

/// `make_loop<Integ>(plant, controller, substeps)`: the same with the ideal actuator.
template <class Integ = Euler, Plant P, Controller C>
  requires Integrator<Integ>
[[nodiscard]] SampledDataLoop<P, C, IdealActuator<typename C::signal_type>, Integ> make_loop(
    P plant, C controller, int substeps) {
  return SampledDataLoop<P, C, IdealActuator<typename C::signal_type>, Integ>(
      std::move(plant), std::move(controller), substeps);
}

}  // namespace hosm
