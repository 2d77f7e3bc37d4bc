#pragma once
/// @file
/// Hierarchical sliding-mode control of a second-order underactuated system (Wang, Yi, Zhao &
/// Liu 2004): two first-layer surfaces, one on each subsystem, combined into a second-layer
/// surface that one input drives to zero. Written for the overhead crane
/// (plants/overhead_crane.hpp) and any model with the same `affine_form`.
/// Equations: `docs/equations.md#hierarchical-smc`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/no_state.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/plants/overhead_crane.hpp"

#include <Eigen/Core>

#include <cmath>
#include <concepts>
#include <utility>

namespace hosm {

/// A model in the form ẋ1 = x2, ẋ2 = f1 + b1·u, ẋ3 = x4, ẋ4 = f2 + b2·u: a 4-state and
/// `affine_form(x)` with members f1, b1, f2, b2 (OverheadCrane).
template <class M>
concept UnderactuatedModel = requires(const M& m, const typename M::state_type& x) {
  typename M::scalar_type;
  requires std::same_as<typename M::state_type, Eigen::Matrix<typename M::scalar_type, 4, 1>>;
  { m.affine_form(x).f1 } -> std::convertible_to<typename M::scalar_type>;
  { m.affine_form(x).b1 } -> std::convertible_to<typename M::scalar_type>;
  { m.affine_form(x).f2 } -> std::convertible_to<typename M::scalar_type>;
  { m.affine_form(x).b2 } -> std::convertible_to<typename M::scalar_type>;
};

/// Hierarchical SMC after Wang, Yi, Zhao & Liu, "Design of a stable sliding-mode controller
/// for a class of second-order underactuated systems", IEE Proc. Control Theory Appl. 151(6),
/// 2004, on the full state x = (x1, x2, x3, x4) (crane: x, ẋ, θ, θ̇), regulating x1 to `target`:
///
///     first layer:  s1 = c1·(x1 − target) + x2,   s2 = c2·x3 + x4
///     second layer: S = α·s1 + s2
///     u = (α·b1·u_eq1 + b2·u_eq2 − κ·S − η·sat(S/φ)) / (α·b1 + b2),
///     u_eq1 = −(c1·x2 + f1)/b1,   u_eq2 = −(c2·x4 + f2)/b2,
///
/// so that dS/dt = −κ·S − η·sat(S/φ) on the model (f, b from `Model::affine_form`). The paper's
/// switching term −η·sign(S) is replaced here by the continuous −η·sat(S/φ) (boundary layer
/// φ > 0, Slotine & Li 1991), so that the held control does not switch at the sampling rate;
/// the proportional term −κ·S is the paper's. Needs α·b1 + b2 ≠ 0: on the crane
/// α·b1 + b2 = (α − cos θ/l)/D, never 0 for α < 0 and |θ| < π/2 (the sign of α that makes the
/// sliding motion stable there, see `docs/equations.md#hierarchical-smc`); where it is 0 the
/// output is non-finite and a SampledController holds the last control.
///
/// As a ControlLaw its signal is the state (σ_k = x_k) and its output the 4-vector (u_k, 0, 0, 0):
/// put `StateFeedbackInput<S, 4, 1>` (controllers/discrete_lqr.hpp) between it and the plant.
/// Stateless; one update is one `affine_form` (a sin, a cos) and a few products, the same for
/// every x. Models ControlLaw (not channelwise: the rows of x are coupled).
template <UnderactuatedModel Model>
class HierarchicalSMC {
 public:
  /// The scalar type.
  using scalar_type = typename Model::scalar_type;
  /// The state (what the law reads) and the padded control (what it outputs).
  using signal_type = Eigen::Matrix<scalar_type, 4, 1>;
  /// The model of the plant.
  using model_type = Model;

  /// The surface and reaching gains and the target, for `gains()` / `set_gains()`. One set for
  /// the whole coupled state: not per-channel gains (core/gain.hpp).
  struct Gains {
    /// c1 > 0, the slope of the actuated subsystem's surface s1.
    scalar_type c1;
    /// c2 > 0, the slope of the unactuated subsystem's surface s2.
    scalar_type c2;
    /// α, the weight of s1 in S = α·s1 + s2: finite, ≠ 0 (< 0 for the crane).
    scalar_type alpha;
    /// κ ≥ 0, the proportional reaching gain on S.
    scalar_type kappa;
    /// η ≥ 0, the switching gain (on sat(S/φ)).
    scalar_type eta;
    /// φ > 0, the boundary layer of the switching term.
    scalar_type boundary_layer;
    /// The set point of x1 (units of x1), finite.
    scalar_type target;
    /// c1, c2, φ finite and > 0; κ, η finite and ≥ 0; α finite and ≠ 0; target finite; the
    /// error names the first that is not.
    [[nodiscard]] ConfigStatus check() const noexcept {
      constexpr const char* c = "HierarchicalSMC";
      return config::first_error(
          config::positive(c, "c1", c1), config::positive(c, "c2", c2),
          config::require(std::isfinite(alpha) && alpha != scalar_type{0}, c, "alpha",
                          static_cast<double>(alpha), "finite and non-zero"),
          config::non_negative(c, "kappa", kappa), config::non_negative(c, "eta", eta),
          config::positive(c, "boundary_layer", boundary_layer),
          config::finite(c, "target", target));
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// Stateless: the state is empty.
  using State = NoState;

  /// The model (its parameters give f1, b1, f2, b2) and the gains; preconditions as in
  /// `Gains::check` (else std::invalid_argument naming the parameter).
  HierarchicalSMC(Model model, const Gains& g) : model_(std::move(model)), g_(g) {
    enforce(g_.check());
  }
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(const Model&, const Gains& g) noexcept {
    return g.check();
  }

  /// The second-layer surface S = α·(c1·(x1 − target) + x2) + c2·x3 + x4 at x.
  [[nodiscard]] scalar_type surface(const signal_type& x) const noexcept {
    return g_.alpha * (g_.c1 * (x[0] - g_.target) + x[1]) + g_.c2 * x[2] + x[3];
  }
  /// (u_k, 0, 0, 0), u_k the hierarchical law at σ_k = x_k (class comment).
  [[nodiscard]] signal_type output(const Sample<signal_type>& s) const noexcept {
    const signal_type& x = s.sigma;
    const auto a = model_.affine_form(x);
    const scalar_type S = surface(x);
    // α·b1·u_eq1 + b2·u_eq2 = −α·(c1·x2 + f1) − (c2·x4 + f2).
    const scalar_type equivalent = -g_.alpha * (g_.c1 * x[1] + a.f1) - (g_.c2 * x[3] + a.f2);
    const scalar_type switching =
        -g_.kappa * S - g_.eta * clamp_channels(S / g_.boundary_layer, scalar_type{-1},
                                                scalar_type{1});
    signal_type u = signal_type::Zero();
    u[0] = (equivalent + switching) / (g_.alpha * a.b1 + a.b2);
    return u;
  }
  /// Stateless: nothing to advance.
  void advance(const Sample<signal_type>&, const signal_type&) noexcept {}
  /// Stateless: nothing to reset.
  void reset() noexcept {}

  /// The model.
  [[nodiscard]] const Model& model() const noexcept { return model_; }
  /// The gains now.
  [[nodiscard]] Gains gains() const noexcept { return g_; }
  /// Replaces the gains (a new target included: stateless, so bumpless) when `g.check()`
  /// passes and returns its status; otherwise changes nothing.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) g_ = g;
    return status;
  }
  /// The empty state.
  [[nodiscard]] State state() const noexcept { return {}; }
  /// Nothing to restore.
  void set_state(const State&) noexcept {}

 private:
  Model model_;
  Gains g_;
};

}  // namespace hosm
