#pragma once
/// @file
/// hosm: higher-order sliding-mode control, header-only. The umbrella header.
///
/// Shtessel, Shkolnikov, Brown, "An Asymptotic Second-Order Smooth Sliding Mode Control",
/// Asian Journal of Control 5(4), 2003; equations as hosm implements them in docs/equations.md.
/// Start at `docs/equations.md#eq-14`, the paper's main law.

#include "hosm/core/concepts.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/core/explicit_euler.hpp"
#include "hosm/core/integral_clamp.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/no_state.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"
#include "hosm/core/zero_order_hold.hpp"

#include "hosm/sim/csv_recorder.hpp"
#include "hosm/sim/joint_state.hpp"
#include "hosm/sim/rk4.hpp"
#include "hosm/sim/sampled_data_loop.hpp"
#include "hosm/sim/sensor.hpp"

#include "hosm/plants/linear_plant.hpp"
#include "hosm/plants/sliding_variable_plant.hpp"

#include "hosm/actuators/ideal.hpp"
#include "hosm/actuators/lag_cascade.hpp"

#include "hosm/controllers/continuous_first_order.hpp"
#include "hosm/controllers/deadband.hpp"
#include "hosm/controllers/disturbance_compensation.hpp"
#include "hosm/controllers/ideal_finite_time.hpp"
#include "hosm/controllers/integral_law.hpp"
#include "hosm/controllers/linear.hpp"
#include "hosm/controllers/sampled_controller.hpp"
#include "hosm/controllers/saturation.hpp"
#include "hosm/controllers/smooth_pi.hpp"
#include "hosm/controllers/sum.hpp"
#include "hosm/controllers/super_twisting.hpp"

#include "hosm/observers/super_twisting_observer.hpp"
#include "hosm/observers/linear_observer.hpp"

#include "hosm/filters/filter_cascade.hpp"
#include "hosm/filters/nonlinear_manifold_filter.hpp"
#include "hosm/filters/super_twisting_filter.hpp"

#include "hosm/paper/laws.hpp"

// Beyond the paper: the standard sliding-mode algorithms, their chattering-free implicit
// discretizations, and Levant's arbitrary-order differentiator.
#include "hosm/differentiators/levant_differentiator.hpp"

#include "hosm/controllers/adaptive_super_twisting.hpp"
#include "hosm/controllers/boundary_layer.hpp"
#include "hosm/controllers/continuous_twisting.hpp"
#include "hosm/controllers/discretization.hpp"
#include "hosm/controllers/first_order_smc.hpp"
#include "hosm/controllers/fixed_time_smc.hpp"
#include "hosm/controllers/hierarchical_smc.hpp"
#include "hosm/controllers/generalized_super_twisting.hpp"
#include "hosm/controllers/implicit_super_twisting.hpp"
#include "hosm/controllers/twisting.hpp"
#include "hosm/controllers/nested_hosm.hpp"
#include "hosm/controllers/quasi_continuous_hosm.hpp"
#include "hosm/controllers/input_gain.hpp"
#include "hosm/controllers/widen.hpp"
#include "hosm/core/parts.hpp"
#include "hosm/surfaces/reference.hpp"
#include "hosm/surfaces/linear_surface.hpp"
#include "hosm/surfaces/sliding_surfaces.hpp"

// Baselines (PID, discrete LQR) and the plant library: docs/equations.md#baselines-and-plants.
#include "hosm/controllers/discrete_lqr.hpp"
#include "hosm/controllers/pid.hpp"
#include "hosm/plants/double_integrator.hpp"
#include "hosm/plants/double_pendulum_crane.hpp"
#include "hosm/plants/inverted_pendulum_cart.hpp"
#include "hosm/plants/overhead_crane.hpp"
#include "hosm/plants/pmsm.hpp"
#include "hosm/plants/quadrotor.hpp"
#include "hosm/plants/surface_vessel.hpp"
#include "hosm/plants/two_link_arm.hpp"
