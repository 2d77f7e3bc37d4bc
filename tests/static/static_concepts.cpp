// Compile-time tests of include/hosm/core/concepts.hpp and the Signal concept of
// include/hosm/core/signal.hpp: every component models its concept, and small types that
// lack one valid expression (or associated type) each do not. A failing static_assert fails
// the build.

#include <hosm/hosm.hpp>

#include <Eigen/Core>

#include <cstdint>

// A named namespace (not an anonymous one): the probe types' members are never called, and
// internal linkage would make compilers warn about that.
namespace hosm_static_test {

using hosm::Sample;
using V3 = Eigen::Vector3d;

// ---------------------------------------------------------------------------------------------
// Signal
// ---------------------------------------------------------------------------------------------
static_assert(hosm::Signal<float>);
static_assert(hosm::Signal<double>);
static_assert(hosm::Signal<Eigen::Vector3d>);
static_assert(hosm::Signal<Eigen::Vector2f>);
static_assert(hosm::Signal<Eigen::Matrix<double, 1, 1>>);
static_assert(!hosm::Signal<int>);
static_assert(!hosm::Signal<bool>);
static_assert(!hosm::Signal<Eigen::VectorXd>);
static_assert(!hosm::Signal<Eigen::Matrix2d>);
static_assert(!hosm::Signal<Eigen::RowVector3d>);
static_assert(!hosm::Signal<Eigen::Vector3i>);

// ---------------------------------------------------------------------------------------------
// ContinuousState
// ---------------------------------------------------------------------------------------------
static_assert(hosm::ContinuousState<double, double>);
static_assert(hosm::ContinuousState<V3, double>);
static_assert(hosm::ContinuousState<hosm::NoState, double>);
static_assert(hosm::ContinuousState<hosm::JointState<double, hosm::NoState>, double>);
static_assert(hosm::ContinuousState<hosm::JointState<V3, hosm::LagStates<V3, 2>>, double>);
static_assert(hosm::ContinuousState<hosm::LagStates<float, 3>, float>);

struct AddOnly {
  friend AddOnly operator+(AddOnly, AddOnly) { return {}; }
};
struct ScaleOnly {
  friend ScaleOnly operator*(double, ScaleOnly) { return {}; }
};
static_assert(!hosm::ContinuousState<AddOnly, double>);
static_assert(!hosm::ContinuousState<ScaleOnly, double>);

// ---------------------------------------------------------------------------------------------
// Plant
// ---------------------------------------------------------------------------------------------
static_assert(hosm::Plant<hosm::SlidingVariablePlant<double>>);
static_assert(hosm::Plant<hosm::SlidingVariablePlant<float>>);
static_assert(hosm::Plant<hosm::SlidingVariablePlant<V3>>);
static_assert(hosm::Plant<hosm::SlidingVariablePlant<double, hosm::ZeroDisturbance>>);
static_assert(hosm::Plant<hosm::LinearPlant<double>>);
static_assert(hosm::Plant<hosm::LinearPlant<float>>);
static_assert(hosm::Plant<hosm::LinearPlant<Eigen::Vector2f>>);

/// The smallest plant; every bad plant below differs from it in one thing.
struct GoodPlant {
  using scalar_type = double;
  using state_type = double;
  using input_type = double;
  using output_type = double;
  double derivative(double, double x, double u) const { return -x + u; }
  double output(double, double x) const { return x; }
  double initial_state() const { return 1.0; }
};
static_assert(hosm::Plant<GoodPlant>);

struct PlantWithoutScalarType {
  using state_type = double;
  using input_type = double;
  using output_type = double;
  double derivative(double, double x, double u) const { return -x + u; }
  double output(double, double x) const { return x; }
  double initial_state() const { return 1.0; }
};
struct PlantWithIntegerTime : GoodPlant {
  using scalar_type = int;
};
struct PlantWithoutOutputType {
  using scalar_type = double;
  using state_type = double;
  using input_type = double;
  double derivative(double, double x, double u) const { return -x + u; }
  double output(double, double x) const { return x; }
  double initial_state() const { return 1.0; }
};
struct PlantWithoutDerivative {
  using scalar_type = double;
  using state_type = double;
  using input_type = double;
  using output_type = double;
  double output(double, double x) const { return x; }
  double initial_state() const { return 1.0; }
};
struct PlantWithMutatingDerivative {  // derivative must be callable on a const plant
  using scalar_type = double;
  using state_type = double;
  using input_type = double;
  using output_type = double;
  double derivative(double, double x, double u) { return -x + u; }
  double output(double, double x) const { return x; }
  double initial_state() const { return 1.0; }
};
struct PlantWithVoidDerivative {
  using scalar_type = double;
  using state_type = double;
  using input_type = double;
  using output_type = double;
  void derivative(double, double, double) const {}
  double output(double, double x) const { return x; }
  double initial_state() const { return 1.0; }
};
struct PlantWithoutOutput {
  using scalar_type = double;
  using state_type = double;
  using input_type = double;
  using output_type = double;
  double derivative(double, double x, double u) const { return -x + u; }
  double initial_state() const { return 1.0; }
};
struct PlantWithoutInitialState {
  using scalar_type = double;
  using state_type = double;
  using input_type = double;
  using output_type = double;
  double derivative(double, double x, double u) const { return -x + u; }
  double output(double, double x) const { return x; }
};
struct PlantWithNonVectorState {
  using scalar_type = double;
  using state_type = AddOnly;
  using input_type = double;
  using output_type = double;
  AddOnly derivative(double, AddOnly, double) const { return {}; }
  double output(double, AddOnly) const { return 0.0; }
  AddOnly initial_state() const { return {}; }
};
static_assert(!hosm::Plant<PlantWithoutScalarType>);
static_assert(!hosm::Plant<PlantWithIntegerTime>);
static_assert(!hosm::Plant<PlantWithoutOutputType>);
static_assert(!hosm::Plant<PlantWithoutDerivative>);
static_assert(!hosm::Plant<PlantWithMutatingDerivative>);
static_assert(!hosm::Plant<PlantWithVoidDerivative>);
static_assert(!hosm::Plant<PlantWithoutOutput>);
static_assert(!hosm::Plant<PlantWithoutInitialState>);
static_assert(!hosm::Plant<PlantWithNonVectorState>);
static_assert(!hosm::Plant<double>);

// ---------------------------------------------------------------------------------------------
// Actuator
// ---------------------------------------------------------------------------------------------
static_assert(hosm::Actuator<hosm::IdealActuator<double>>);
static_assert(hosm::Actuator<hosm::IdealActuator<float>>);
static_assert(hosm::Actuator<hosm::IdealActuator<V3>>);
static_assert(hosm::Actuator<hosm::SecondOrderLag<double>>);
static_assert(hosm::Actuator<hosm::SecondOrderLag<V3>>);
static_assert(hosm::Actuator<hosm::LagCascade<float, 4>>);

struct GoodActuator {
  using scalar_type = double;
  using state_type = double;
  using input_type = double;
  using output_type = double;
  double derivative(double, double xa, double u) const { return u - xa; }
  double output(double xa, double) const { return xa; }
  double initial_state() const { return 0.0; }
};
static_assert(hosm::Actuator<GoodActuator>);

struct ActuatorWithoutInputType {
  using scalar_type = double;
  using state_type = double;
  using output_type = double;
  double derivative(double, double xa, double u) const { return u - xa; }
  double output(double xa, double) const { return xa; }
  double initial_state() const { return 0.0; }
};
struct ActuatorWithoutDerivative {
  using scalar_type = double;
  using state_type = double;
  using input_type = double;
  using output_type = double;
  double output(double xa, double) const { return xa; }
  double initial_state() const { return 0.0; }
};
struct ActuatorWithoutOutput {
  using scalar_type = double;
  using state_type = double;
  using input_type = double;
  using output_type = double;
  double derivative(double, double xa, double u) const { return u - xa; }
  double initial_state() const { return 0.0; }
};
struct ActuatorWithStateOnlyOutput {  // output must take (xa, u_held)
  using scalar_type = double;
  using state_type = double;
  using input_type = double;
  using output_type = double;
  double derivative(double, double xa, double u) const { return u - xa; }
  double output(double xa) const { return xa; }
  double initial_state() const { return 0.0; }
};
struct ActuatorWithoutInitialState {
  using scalar_type = double;
  using state_type = double;
  using input_type = double;
  using output_type = double;
  double derivative(double, double xa, double u) const { return u - xa; }
  double output(double xa, double) const { return xa; }
};
static_assert(!hosm::Actuator<ActuatorWithoutInputType>);
static_assert(!hosm::Actuator<ActuatorWithoutDerivative>);
static_assert(!hosm::Actuator<ActuatorWithoutOutput>);
static_assert(!hosm::Actuator<ActuatorWithStateOnlyOutput>);
static_assert(!hosm::Actuator<ActuatorWithoutInitialState>);

// ---------------------------------------------------------------------------------------------
// ControlLaw
// ---------------------------------------------------------------------------------------------
using Compensation = hosm::DisturbanceCompensation<hosm::SuperTwistingObserver<double>,
                                                   hosm::PaperFilterCascade<double>>;
static_assert(hosm::ControlLaw<hosm::Linear<double>>);
static_assert(hosm::ControlLaw<hosm::Linear<V3>>);
static_assert(hosm::ControlLaw<hosm::ContinuousFirstOrder<double>>);
static_assert(hosm::ControlLaw<hosm::ContinuousFirstOrder<Eigen::Vector2f>>);
static_assert(hosm::ControlLaw<hosm::IdealFiniteTime<double, hosm::PaperDisturbance>>);
static_assert(hosm::ControlLaw<hosm::IdealFiniteTime<V3, hosm::PaperDisturbance>>);
static_assert(hosm::ControlLaw<hosm::SuperTwisting<double>>);
static_assert(hosm::ControlLaw<hosm::SuperTwisting<V3, hosm::IntegralClamp<double>>>);
static_assert(hosm::ControlLaw<hosm::SmoothPI<float>>);
static_assert(hosm::ControlLaw<hosm::SmoothPI<V3, hosm::IntegralClamp<double>>>);
static_assert(hosm::ControlLaw<hosm::Deadbanded<hosm::SmoothPI<double>>>);
static_assert(hosm::ControlLaw<Compensation>);
static_assert(hosm::ControlLaw<hosm::LawSum<hosm::Linear<double>, hosm::SmoothPI<double>>>);
static_assert(hosm::ControlLaw<hosm::LawSum<hosm::Linear<double>>>);
static_assert(hosm::ControlLaw<hosm::paper::Eq14Law<double>>);
static_assert(hosm::ControlLaw<hosm::paper::Eq14Law<float>>);
static_assert(hosm::ControlLaw<hosm::paper::Eq14Law<V3>>);
static_assert(hosm::ControlLaw<hosm::paper::Eq18Law<double>>);
static_assert(hosm::ControlLaw<hosm::paper::Eq19Law<double>>);
static_assert(hosm::ControlLaw<hosm::paper::Eq19Law<V3>>);

struct GoodLaw {
  using signal_type = double;
  double output(const Sample<double>& s) { return -s.sigma; }
  void advance(const Sample<double>&, const double&) {}
  void reset() {}
};
static_assert(hosm::ControlLaw<GoodLaw>);

struct LawWithoutSignalType {
  double output(const Sample<double>& s) { return -s.sigma; }
  void advance(const Sample<double>&, const double&) {}
  void reset() {}
};
struct LawWithIntegerSignal {
  using signal_type = int;
  int output(const Sample<double>&) { return 0; }
  void advance(const Sample<double>&, const int&) {}
  void reset() {}
};
struct LawWithOtherOutputType {  // output must be exactly the signal type
  using signal_type = double;
  float output(const Sample<double>&) { return 0.0f; }
  void advance(const Sample<double>&, const double&) {}
  void reset() {}
};
struct LawThatChangesItsSample {  // output must take the sample by const&
  using signal_type = double;
  double output(Sample<double>& s) { return -s.sigma; }
  void advance(const Sample<double>&, const double&) {}
  void reset() {}
};
struct LawWithoutAdvance {
  using signal_type = double;
  double output(const Sample<double>& s) { return -s.sigma; }
  void reset() {}
};
struct LawWithValuedAdvance {
  using signal_type = double;
  double output(const Sample<double>& s) { return -s.sigma; }
  bool advance(const Sample<double>&, const double&) { return true; }
  void reset() {}
};
struct LawWithoutReset {
  using signal_type = double;
  double output(const Sample<double>& s) { return -s.sigma; }
  void advance(const Sample<double>&, const double&) {}
};
static_assert(!hosm::ControlLaw<LawWithoutSignalType>);
static_assert(!hosm::ControlLaw<LawWithIntegerSignal>);
static_assert(!hosm::ControlLaw<LawWithOtherOutputType>);
static_assert(!hosm::ControlLaw<LawThatChangesItsSample>);
static_assert(!hosm::ControlLaw<LawWithoutAdvance>);
static_assert(!hosm::ControlLaw<LawWithValuedAdvance>);
static_assert(!hosm::ControlLaw<LawWithoutReset>);
// A controller is not a law (no Sample-taking output), and a law is not a controller.
static_assert(!hosm::ControlLaw<hosm::SampledController<hosm::Linear<double>>>);
static_assert(!hosm::Controller<hosm::Linear<double>>);

// ---------------------------------------------------------------------------------------------
// ChannelwiseLaw: the paper's terms and their sums expose channel kernels; a sum with one
// term that does not (a user's law, the continuous first-order law) falls back to the
// whole-signal path, and is not a ChannelwiseLaw itself.
// ---------------------------------------------------------------------------------------------
static_assert(hosm::ChannelwiseLaw<hosm::Linear<V3>>);
static_assert(hosm::ChannelwiseLaw<hosm::Linear<float>>);
static_assert(hosm::ChannelwiseLaw<hosm::SmoothPI<V3, hosm::IntegralClamp<double>>>);
static_assert(hosm::ChannelwiseLaw<hosm::SuperTwisting<Eigen::Vector2f>>);
static_assert(hosm::ChannelwiseLaw<hosm::Deadbanded<hosm::SmoothPI<V3>>>);
static_assert(hosm::ChannelwiseLaw<Compensation>);
static_assert(hosm::ChannelwiseLaw<hosm::paper::Eq14Law<V3>>);
static_assert(hosm::ChannelwiseLaw<hosm::paper::Eq14Law<double>>);
static_assert(hosm::ChannelwiseLaw<hosm::paper::Eq18Law<Eigen::Vector4f>>);
static_assert(hosm::ChannelwiseLaw<hosm::paper::Eq19Law<V3>>);
static_assert(hosm::paper::Eq14Law<V3>::channelwise);
static_assert(!hosm::ChannelwiseLaw<GoodLaw>);
static_assert(!hosm::ChannelwiseLaw<hosm::ContinuousFirstOrder<V3>>);
static_assert(!hosm::ChannelwiseLaw<hosm::Deadbanded<hosm::ContinuousFirstOrder<V3>>>);
static_assert(!hosm::LawSum<hosm::Linear<double>, GoodLaw>::channelwise);
static_assert(!hosm::ChannelwiseLaw<hosm::LawSum<hosm::Linear<double>, GoodLaw>>);
static_assert(hosm::ControlLaw<hosm::LawSum<hosm::Linear<double>, GoodLaw>>);
static_assert(
    !hosm::ChannelwiseLaw<hosm::LawSum<hosm::Linear<V3>, hosm::ContinuousFirstOrder<V3>>>);
static_assert(hosm::ChannelwiseObserver<hosm::SuperTwistingObserver<V3>>);
static_assert(hosm::ChannelwiseFilter<hosm::PaperFilterCascade<V3>>);
static_assert(hosm::ChannelwiseFilter<hosm::SuperTwistingFilter<float>>);
static_assert(hosm::ChannelwiseFilter<hosm::NonlinearManifoldFilter<V3>>);

// ---------------------------------------------------------------------------------------------
// Controller
// ---------------------------------------------------------------------------------------------
static_assert(hosm::Controller<hosm::SampledController<hosm::Linear<double>>>);
static_assert(hosm::Controller<hosm::SampledController<hosm::SmoothPI<float>>>);
static_assert(hosm::Controller<hosm::SampledController<GoodLaw>>);
static_assert(hosm::Controller<hosm::SampledController<hosm::paper::Eq14Law<double>>>);
static_assert(hosm::Controller<hosm::SampledController<hosm::paper::Eq18Law<V3>>>);
static_assert(hosm::Controller<hosm::SampledController<hosm::paper::Eq19Law<float>>>);
static_assert(hosm::Controller<decltype(hosm::paper::eq14<V3>())>);

struct GoodController {
  using scalar_type = double;
  using signal_type = double;
  using result_type = hosm::SampleResult<double>;
  result_type compute(const double&) { return {}; }
  void commit(const result_type&, const double&) {}
  void reset() {}
  double sample_period() const { return 1e-3; }
  std::int64_t sample_index() const { return 0; }
};
static_assert(hosm::Controller<GoodController>);

struct ControllerWithMismatchedScalar : GoodController {
  using scalar_type = float;
};
struct ControllerWithNonSignal : GoodController {
  using signal_type = int;
};
struct ControllerWithoutCompute {
  using scalar_type = double;
  using signal_type = double;
  using result_type = hosm::SampleResult<double>;
  void commit(const result_type&, const double&) {}
  void reset() {}
  double sample_period() const { return 1e-3; }
  std::int64_t sample_index() const { return 0; }
};
struct ControllerWithOneArgumentCommit {  // commit needs the result and the applied u
  using scalar_type = double;
  using signal_type = double;
  using result_type = hosm::SampleResult<double>;
  result_type compute(const double&) { return {}; }
  void commit(const result_type&) {}
  void reset() {}
  double sample_period() const { return 1e-3; }
  std::int64_t sample_index() const { return 0; }
};
struct ControllerWithoutReset {
  using scalar_type = double;
  using signal_type = double;
  using result_type = hosm::SampleResult<double>;
  result_type compute(const double&) { return {}; }
  void commit(const result_type&, const double&) {}
  double sample_period() const { return 1e-3; }
  std::int64_t sample_index() const { return 0; }
};
struct ControllerWithMutatingPeriod {  // sample_period must be const
  using scalar_type = double;
  using signal_type = double;
  using result_type = hosm::SampleResult<double>;
  result_type compute(const double&) { return {}; }
  void commit(const result_type&, const double&) {}
  void reset() {}
  double sample_period() { return 1e-3; }
  std::int64_t sample_index() const { return 0; }
};
struct ControllerWithoutResultType {  // what compute returns is named
  using scalar_type = double;
  using signal_type = double;
  hosm::SampleResult<double> compute(const double&) { return {}; }
  void commit(const hosm::SampleResult<double>&, const double&) {}
  void reset() {}
  double sample_period() const { return 1e-3; }
  std::int64_t sample_index() const { return 0; }
};
struct ControllerWithIntIndex {  // the sample counter is std::int64_t
  using scalar_type = double;
  using signal_type = double;
  using result_type = hosm::SampleResult<double>;
  result_type compute(const double&) { return {}; }
  void commit(const result_type&, const double&) {}
  void reset() {}
  double sample_period() const { return 1e-3; }
  int sample_index() const { return 0; }
};
static_assert(!hosm::Controller<ControllerWithMismatchedScalar>);
static_assert(!hosm::Controller<ControllerWithNonSignal>);
static_assert(!hosm::Controller<ControllerWithoutCompute>);
static_assert(!hosm::Controller<ControllerWithOneArgumentCommit>);
static_assert(!hosm::Controller<ControllerWithoutResultType>);
static_assert(!hosm::Controller<ControllerWithoutReset>);
static_assert(!hosm::Controller<ControllerWithMutatingPeriod>);
static_assert(!hosm::Controller<ControllerWithIntIndex>);

// ---------------------------------------------------------------------------------------------
// Integrator
// ---------------------------------------------------------------------------------------------
static_assert(hosm::Integrator<hosm::ExplicitEuler>);
static_assert(hosm::Integrator<hosm::RK4>);
static_assert(hosm::ExplicitEuler::order == 1);
static_assert(hosm::RK4::order == 4);

struct GoodIntegrator {
  static constexpr int order = 2;
  template <class Rhs, class X, class S>
  static X step(const Rhs& rhs, S t, const X& x, S h) {
    return x + h * rhs(t, x);
  }
};
static_assert(hosm::Integrator<GoodIntegrator>);

struct IntegratorWithoutOrder {
  template <class Rhs, class X, class S>
  static X step(const Rhs& rhs, S t, const X& x, S h) {
    return x + h * rhs(t, x);
  }
};
struct IntegratorWithMemberStep {  // step must be static: integrators are stateless policies
  static constexpr int order = 1;
  template <class Rhs, class X, class S>
  X step(const Rhs& rhs, S t, const X& x, S h) const {
    return x + h * rhs(t, x);
  }
};
struct IntegratorWithoutStep {
  static constexpr int order = 1;
};
struct IntegratorWithVoidStep {
  static constexpr int order = 1;
  template <class Rhs, class X, class S>
  static void step(const Rhs&, S, const X&, S) {}
};
static_assert(!hosm::Integrator<IntegratorWithoutOrder>);
static_assert(!hosm::Integrator<IntegratorWithMemberStep>);
static_assert(!hosm::Integrator<IntegratorWithoutStep>);
static_assert(!hosm::Integrator<IntegratorWithVoidStep>);

// ---------------------------------------------------------------------------------------------
// DisturbanceObserver
// ---------------------------------------------------------------------------------------------
static_assert(hosm::DisturbanceObserver<hosm::SuperTwistingObserver<double>>);
static_assert(hosm::DisturbanceObserver<hosm::SuperTwistingObserver<float>>);
static_assert(hosm::DisturbanceObserver<hosm::SuperTwistingObserver<V3>>);
static_assert(hosm::DisturbanceObserver<
              hosm::SuperTwistingObserver<double, hosm::IntegralClamp<double>>>);

struct GoodObserver {
  using signal_type = double;
  double estimate(const double& sigma) { return sigma; }
  void advance(const double&, const double&, double) {}
  void reset() {}
};
static_assert(hosm::DisturbanceObserver<GoodObserver>);

struct ObserverWithoutEstimate {
  using signal_type = double;
  void advance(const double&, const double&, double) {}
  void reset() {}
};
struct ObserverWithoutPeriod {  // advance takes T: the observer integrates at the sample rate
  using signal_type = double;
  double estimate(const double& sigma) { return sigma; }
  void advance(const double&, const double&) {}
  void reset() {}
};
struct ObserverWithoutReset {
  using signal_type = double;
  double estimate(const double& sigma) { return sigma; }
  void advance(const double&, const double&, double) {}
};
struct ObserverWithoutSignalType {
  double estimate(const double& sigma) { return sigma; }
  void advance(const double&, const double&, double) {}
  void reset() {}
};
static_assert(!hosm::DisturbanceObserver<ObserverWithoutEstimate>);
static_assert(!hosm::DisturbanceObserver<ObserverWithoutPeriod>);
static_assert(!hosm::DisturbanceObserver<ObserverWithoutReset>);
static_assert(!hosm::DisturbanceObserver<ObserverWithoutSignalType>);

// ---------------------------------------------------------------------------------------------
// Filter
// ---------------------------------------------------------------------------------------------
static_assert(hosm::Filter<hosm::SuperTwistingFilter<double>>);
static_assert(hosm::Filter<hosm::SuperTwistingFilter<V3>>);
static_assert(hosm::Filter<hosm::NonlinearManifoldFilter<float>>);
static_assert(hosm::Filter<hosm::NonlinearManifoldFilter<V3, hosm::IntegralClamp<double>>>);
static_assert(hosm::Filter<hosm::PaperFilterCascade<double>>);
static_assert(hosm::Filter<hosm::PaperFilterCascade<V3>>);
static_assert(hosm::Filter<hosm::FilterCascade<hosm::SuperTwistingFilter<double>,
                                               hosm::SuperTwistingFilter<double>>>);

struct GoodFilter {
  using signal_type = double;
  double output() const { return 0.0; }
  void advance(const double&, double) {}
  void reset() {}
};
static_assert(hosm::Filter<GoodFilter>);

struct FilterWithMutatingOutput {  // output() reads the prior state: it must be const
  using signal_type = double;
  double output() { return 0.0; }
  void advance(const double&, double) {}
  void reset() {}
};
struct FilterWithoutPeriod {
  using signal_type = double;
  double output() const { return 0.0; }
  void advance(const double&) {}
  void reset() {}
};
struct FilterWithoutReset {
  using signal_type = double;
  double output() const { return 0.0; }
  void advance(const double&, double) {}
};
struct FilterWithDynamicSignal {
  using signal_type = Eigen::VectorXd;
  Eigen::VectorXd output() const { return {}; }
  void advance(const Eigen::VectorXd&, double) {}
  void reset() {}
};
static_assert(!hosm::Filter<FilterWithMutatingOutput>);
static_assert(!hosm::Filter<FilterWithoutPeriod>);
static_assert(!hosm::Filter<FilterWithoutReset>);
static_assert(!hosm::Filter<FilterWithDynamicSignal>);
// An observer is not a filter and a filter is not an observer.
static_assert(!hosm::Filter<hosm::SuperTwistingObserver<double>>);
static_assert(!hosm::DisturbanceObserver<hosm::SuperTwistingFilter<double>>);

// ---------------------------------------------------------------------------------------------
// SampledDataLoop: composes only parts whose types fit together
// ---------------------------------------------------------------------------------------------
template <class P, class C, class A, class I>
concept LoopComposes = requires { typename hosm::SampledDataLoop<P, C, A, I>; };

using LinearController = hosm::SampledController<hosm::Linear<double>>;
static_assert(LoopComposes<hosm::SlidingVariablePlant<double>, LinearController,
                           hosm::IdealActuator<double>, hosm::ExplicitEuler>);
static_assert(LoopComposes<hosm::SlidingVariablePlant<V3>, hosm::SampledController<hosm::Linear<V3>>,
                           hosm::SecondOrderLag<V3>, hosm::RK4>);
static_assert(LoopComposes<GoodPlant, GoodController, GoodActuator, GoodIntegrator>);
// Scalar types of plant and controller differ.
static_assert(!LoopComposes<hosm::SlidingVariablePlant<float>, LinearController,
                            hosm::IdealActuator<double>, hosm::ExplicitEuler>);
// Channel counts differ.
static_assert(!LoopComposes<hosm::SlidingVariablePlant<V3>, LinearController,
                            hosm::IdealActuator<double>, hosm::ExplicitEuler>);
// The actuator does not take the controller's signal.
static_assert(!LoopComposes<hosm::SlidingVariablePlant<double>, LinearController,
                            hosm::IdealActuator<float>, hosm::ExplicitEuler>);
// Not an integrator.
static_assert(!LoopComposes<hosm::SlidingVariablePlant<double>, LinearController,
                            hosm::IdealActuator<double>, IntegratorWithoutOrder>);

// An observer with the whole-signal interface only has no channel kernels.
static_assert(!hosm::ChannelwiseObserver<GoodObserver>);

}  // namespace hosm_static_test

int main() { return 0; }
