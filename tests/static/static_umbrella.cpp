// Compile-time test of the umbrella headers: <hosm/hosm.hpp> alone declares every component
// of the library, and <hosm/analysis/analysis.hpp> alone every measure. Each line names one
// header's main entity, so dropping an #include from an umbrella fails this build (a mutant
// in tests/mutation/mutants.tsv checks it).

#include <hosm/analysis/analysis.hpp>
#include <hosm/hosm.hpp>

#include <optional>
#include <span>
#include <type_traits>
#include <vector>

namespace hosm_static_umbrella {

template <class T>
concept Complete = requires { sizeof(T); };

// core/
static_assert(hosm::Signal<double>);                                       // signal.hpp
static_assert(!hosm::ControlLaw<int>);                                     // concepts.hpp
static_assert(Complete<hosm::ConfigStatus>);                               // config_error.hpp
static_assert(Complete<hosm::IntegralClamp<double>>);                      // integral_clamp.hpp
static_assert(hosm::sign(-2.0) == -1.0);                                   // math.hpp
static_assert(Complete<hosm::Sample<double>>);                             // sample.hpp
static_assert(Complete<hosm::NoState>);                                    // no_state.hpp
static_assert(Complete<hosm::ExplicitEuler>);                              // explicit_euler.hpp
static_assert(Complete<hosm::DiscreteLinearSystem<2, 1>>);                 // zero_order_hold.hpp
// sim/
static_assert(Complete<hosm::RK4>);                                        // rk4.hpp
static_assert(Complete<hosm::JointState<double, hosm::NoState>>);          // joint_state.hpp
static_assert(Complete<hosm::IdealSensor>);                                // sensor.hpp
static_assert(Complete<hosm::RecorderColumn<int>>);                        // csv_recorder.hpp
// plants/, actuators/
static_assert(Complete<hosm::LinearPlant<double>>);                        // linear_plant.hpp
static_assert(Complete<hosm::SlidingVariablePlant<double>>);               // sliding_variable_plant.hpp
static_assert(Complete<hosm::IdealActuator<double>>);                      // ideal.hpp
static_assert(Complete<hosm::SecondOrderLag<double>>);                     // lag_cascade.hpp
// controllers/
static_assert(Complete<hosm::ContinuousFirstOrder<double>>);
static_assert(Complete<hosm::Deadband<double>>);
static_assert(Complete<hosm::IdealFiniteTime<double, hosm::PaperDisturbance>>);
static_assert(Complete<hosm::Linear<double>>);
static_assert(Complete<hosm::SampledController<hosm::Linear<double>>>);
static_assert(Complete<hosm::Saturation<double>>);
static_assert(Complete<hosm::SmoothPI<double>>);
static_assert(Complete<hosm::SuperTwisting<double>>);
static_assert(Complete<hosm::IntegralLaw<double, hosm::SmoothPIShape<double>>>);  // integral_law.hpp
static_assert(Complete<hosm::AdaptiveSuperTwisting<double>>);
static_assert(Complete<hosm::BoundaryLayer<double>>);
static_assert(Complete<hosm::FirstOrderSMC<double>>);
static_assert(Complete<hosm::GeneralizedSuperTwisting<double>>);
static_assert(Complete<hosm::ImplicitSuperTwisting<double>>);
static_assert(Complete<hosm::Twisting<double>>);
static_assert(Complete<hosm::ContinuousTwisting<double>>);
static_assert(Complete<hosm::SuperTwistingObserver<double>>);             // observers/
static_assert(Complete<hosm::ExtendedStateObserver<double>>);             // linear_observer.hpp
static_assert(Complete<hosm::SuperTwistingFilter<double>>);               // filters/
static_assert(Complete<hosm::NonlinearManifoldFilter<double>>);
static_assert(Complete<hosm::PaperFilterCascade<double>>);
static_assert(Complete<hosm::LevantDifferentiator<double, 2>>);           // differentiators/
static_assert(Complete<hosm::paper::Eq14Law<double>>);                    // paper/laws.hpp
static_assert(Complete<hosm::SurfaceFeedback<hosm::PIDSurface<double>,
                                            hosm::Linear<double>>>);    // sliding_surfaces.hpp
static_assert(Complete<hosm::PID<double>>);                                // pid.hpp
static_assert(Complete<hosm::DiscreteLQR<double, 2, 1>>);                 // discrete_lqr.hpp
static_assert(Complete<hosm::DoubleIntegrator<double>>);                  // double_integrator.hpp
static_assert(Complete<hosm::InvertedPendulumCart<double>>);              // inverted_pendulum_cart.hpp
static_assert(Complete<hosm::TwoLinkArm<double>>);                        // two_link_arm.hpp
static_assert(Complete<hosm::PMSM<double>>);                              // pmsm.hpp
static_assert(Complete<hosm::SurfaceVessel<double>>);                     // surface_vessel.hpp
static_assert(Complete<hosm::Quadrotor<double>>);                         // quadrotor.hpp
// analysis/
using Span = std::span<const double>;
static_assert(std::is_same_v<decltype(hosm::analysis::accuracy_order(Span{}, Span{})), double>);
static_assert(std::is_same_v<decltype(hosm::analysis::hf_energy_fraction(Span{}, 1.0)), double>);
static_assert(std::is_same_v<decltype(hosm::analysis::max_abs_error_second_half(Span{}, Span{})),
                             double>);
static_assert(std::is_same_v<decltype(hosm::analysis::numeric_derivative(Span{}, 1.0)),
                             std::vector<double>>);
static_assert(std::is_same_v<decltype(hosm::analysis::reaching_time(Span{}, 1.0, 1.0)),
                             std::optional<double>>);
static_assert(std::is_same_v<decltype(hosm::analysis::max_abs_second_half(Span{})), double>);
static_assert(std::is_same_v<decltype(hosm::analysis::integral_squared_error(Span{}, 1.0)),
                             double>);                                    // standard_metrics.hpp
static_assert(std::is_same_v<decltype(hosm::analysis::summary(
                                 hosm::analysis::TrackingTrace<double>{})),
                             hosm::analysis::TraceSummary<double>>);       // summary.hpp

}  // namespace hosm_static_umbrella
