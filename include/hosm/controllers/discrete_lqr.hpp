#pragma once
/// @file
/// The discrete LQR baseline: u_k = −K·x_k, K from the discrete algebraic Riccati equation of
/// the zero-order-hold discretization of dx/dt = A·x + B·u at the controller's period T,
/// solved at construction by the structure-preserving doubling algorithm.
/// Equations: `docs/equations.md#discrete-lqr`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/no_state.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"
#include "hosm/core/zero_order_hold.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>
#include <concepts>
#include <limits>
#include <type_traits>

namespace hosm {

namespace detail {

/// What the design of a DiscreteLQR found, in double precision (see DiscreteLQR).
template <int N, int M>
struct LqrDesign {
  ConfigStatus status{};                        ///< ok, or why the design was rejected
  Eigen::Matrix<double, N, N> ad;               ///< A_d = e^{A·T}
  Eigen::Matrix<double, N, M> bd;               ///< B_d = ∫_0^T e^{A·s}ds·B
  Eigen::Matrix<double, N, N> p;                ///< the stabilizing solution P of the DARE
  Eigen::Matrix<double, M, N> k;                ///< K = (R + B_dᵀPB_d)⁻¹B_dᵀPA_d
  double spectral_radius = 0.0;                 ///< max |λ(A_d − B_d·K)|
  int iterations = 0;                           ///< doubling steps taken
};

/// The first non-finite entry of a matrix, as a failed status (ok when all are finite).
template <class Mat>
[[nodiscard]] ConfigStatus finite_entries(const char* parameter, const Mat& m) noexcept {
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    const auto v = static_cast<double>(m.data()[i]);
    if (!std::isfinite(v)) return {"DiscreteLQR", parameter, v, "a matrix of finite entries"};
  }
  return config::ok;
}

/// The spectral radius max|λ(M)| by Gelfand's formula, ρ = lim ‖M^(2^i)‖^(1/2^i), with 60
/// squarings, each power rescaled to max|·| = 1 and the logarithms of the scales accumulated
/// (so nothing overflows). The max-entry norm of M^n lies between ρⁿ/n_rows and a constant
/// times a polynomial in n times ρⁿ, so after 2⁶⁰ the estimate is ρ to rounding; a nilpotent
/// M gives 0. Used instead of Eigen's EigenSolver, whose instantiation cost 31 s of compile
/// time per matrix size (g++ 12 -g, measured). On 60 000 random 2×2, 3×3 and 5×5 matrices (a
/// fifth of them Jordan-like) it agrees with EigenSolver's max|λ| to 2·10⁻¹³ relative
/// (measured).
template <class Mat>
[[nodiscard]] double spectral_radius(const Mat& m) {
  Mat power = m;
  double log_radius = 0.0;
  double weight = 1.0;
  for (int i = 0; i <= 60; ++i) {
    const double scale = power.cwiseAbs().maxCoeff();
    if (!(scale > 0.0)) return 0.0;
    log_radius += weight * std::log(scale);
    weight *= 0.5;
    power /= scale;
    power = (power * power).eval();
  }
  return std::exp(log_radius);
}

}  // namespace detail

/// The discrete-time linear-quadratic regulator on the full state x ∈ ℝᴺ with m = M inputs:
///
///     u_k = −K·x_k,   K = (R + B_dᵀ·P·B_d)⁻¹·B_dᵀ·P·A_d,
///     P = Q + A_dᵀ·P·A_d − A_dᵀ·P·B_d·(R + B_dᵀ·P·B_d)⁻¹·B_dᵀ·P·A_d      (the DARE),
///
/// minimizing Σ_k (x_kᵀQx_k + u_kᵀRu_k) for x_{k+1} = A_d·x_k + B_d·u_k, the exact ZOH
/// discretization of dx/dt = A·x + B·u at the period T: exp([[A, B], [0, 0]]·T) =
/// [[A_d, B_d], [0, I]] (Van Loan 1978; core/zero_order_hold.hpp).
/// The DARE is solved at construction, in double precision whatever S is, by the
/// structure-preserving doubling algorithm (Chu, Fan, Lin & Wang, Int. J. Control 77(8), 2004;
/// reviewed by Poloni, "Iterative and doubling algorithms for Riccati-type matrix equations: a
/// comparative introduction", arXiv:2005.08903, 2020), with G = B_d·R⁻¹·B_dᵀ:
///
///     A_0 = A_d,  G_0 = B_d·R⁻¹·B_dᵀ,  H_0 = Q,  W_j = I + G_j·H_j,
///     A_{j+1} = A_j·W_j⁻¹·A_j,  G_{j+1} = G_j + A_j·W_j⁻¹·G_j·A_jᵀ,  H_{j+1} = H_j + A_jᵀ·H_j·W_j⁻¹·A_j,
///
/// H_j = X_{2^j} of the Riccati difference iteration X_{i+1} = Q + A_dᵀX_iA_d − … from X_0 = 0,
/// converging quadratically to P when (A_d, B_d) is stabilizable and (A_d, Q) detectable. It
/// stops when max|H_{j+1} − H_j| ≤ 10⁻¹²·max|H_{j+1}| (entrywise; at most 100 steps), and the
/// design is then checked: the DARE's residual max|·| ≤ 10⁻⁸·(max|P| + 1) and the closed loop
/// A_d − B_d·K of spectral radius < 1 (Gelfand's formula, see detail::spectral_radius).
///
/// As a ControlLaw its signal is the state: σ_k = x_k (the plant's output is its full state),
/// and its output is the N-vector whose first M rows are u_k = −K·x_k and whose other rows are
/// 0 (a SampledController's signal is both what it reads and what it outputs). Put the
/// `StateFeedbackInput<S, N, M>` actuator between it and the plant: it applies those M rows.
/// Stateless; one update is an M×N matrix-vector product, allocation-free and the same cost
/// for every x. Models ControlLaw (not channelwise: the channels of x are coupled).
template <std::floating_point S, int N, int M>
  requires(N >= 1 && M >= 1 && M <= N)
class DiscreteLQR {
 public:
  /// The state x (what the law reads) and the padded control (what it outputs).
  using signal_type = Eigen::Matrix<S, N, 1>;
  /// The scalar type.
  using scalar_type = S;
  /// u ∈ ℝᴹ.
  using input_vector = Eigen::Matrix<S, M, 1>;
  /// A, A_d, Q, P.
  using state_matrix = Eigen::Matrix<S, N, N>;
  /// B, B_d.
  using input_matrix = Eigen::Matrix<S, N, M>;
  /// R.
  using input_weight = Eigen::Matrix<S, M, M>;
  /// K.
  using gain_matrix = Eigen::Matrix<S, M, N>;

  /// The gain K, for `gains()` / `set_gains()` (a K designed elsewhere, or a redesign at
  /// another operating point, replaces the constructor's; P, A_d and B_d stay those of the
  /// design). K couples the state's entries, so it is not a per-channel gain (core/gain.hpp).
  struct Gains {
    /// K (M×N), finite.
    gain_matrix k;
    /// Every entry of K finite; the error names 'K' and the first entry that is not.
    [[nodiscard]] ConfigStatus check() const noexcept { return detail::finite_entries("K", k); }
    /// Entry-by-entry comparison.
    bool operator==(const Gains& other) const { return k == other.k; }
  };
  /// Stateless: the state is empty.
  using State = NoState;

  /// Designs K for dx/dt = A·x + B·u, weights Q (N×N, symmetric ≥ 0) and R (M×M, symmetric
  /// > 0), sampled with a zero-order hold at `sample_period` T. Preconditions as in `check`
  /// (else std::invalid_argument naming the parameter).
  DiscreteLQR(const state_matrix& a, const input_matrix& b, const state_matrix& q,
              const input_weight& r, S sample_period) {
    const detail::LqrDesign<N, M> d = design(a, b, q, r, sample_period);
    enforce(d.status);
    k_ = d.k.template cast<S>();
    p_ = d.p.template cast<S>();
    ad_ = d.ad.template cast<S>();
    bd_ = d.bd.template cast<S>();
    spectral_radius_ = static_cast<S>(d.spectral_radius);
    iterations_ = d.iterations;
    period_ = sample_period;
  }

  /// The check the constructor enforces, without throwing (for try_make): T finite and > 0;
  /// A, B, Q, R finite; R symmetric positive definite ('R'); Q symmetric positive
  /// semidefinite ('Q'); the doubling iteration converged to a solution of the DARE ('B':
  /// (A, B) not stabilizable, the value is the number of steps taken); the closed loop stable
  /// ('Q': (A, Q) not detectable, the value is the spectral radius). It runs the design.
  [[nodiscard]] static ConfigStatus check(const state_matrix& a, const input_matrix& b,
                                          const state_matrix& q, const input_weight& r,
                                          S sample_period) noexcept {
    return design(a, b, q, r, sample_period).status;
  }

  /// u_k = −K·x_k in rows 0…M−1, 0 in rows M…N−1.
  [[nodiscard]] signal_type output(const Sample<signal_type>& s) const noexcept {
    signal_type u = signal_type::Zero();
    u.template head<M>().noalias() = -k_ * s.sigma;
    return u;
  }
  /// Stateless: nothing to advance.
  void advance(const Sample<signal_type>&, const signal_type&) noexcept {}
  /// Stateless: nothing to reset.
  void reset() noexcept {}

  /// u = the first M rows of the law's output.
  [[nodiscard]] static input_vector input(const signal_type& output) noexcept {
    return output.template head<M>();
  }

  /// K (M×N).
  [[nodiscard]] const gain_matrix& gain() const noexcept { return k_; }
  /// P, the stabilizing solution of the DARE.
  [[nodiscard]] const state_matrix& riccati_solution() const noexcept { return p_; }
  /// A_d = e^{A·T}.
  [[nodiscard]] const state_matrix& discrete_a() const noexcept { return ad_; }
  /// B_d = ∫_0^T e^{A·s}ds·B.
  [[nodiscard]] const input_matrix& discrete_b() const noexcept { return bd_; }
  /// max |λ(A_d − B_d·K)| < 1.
  [[nodiscard]] S closed_loop_spectral_radius() const noexcept { return spectral_radius_; }
  /// The doubling steps the design took.
  [[nodiscard]] int iterations() const noexcept { return iterations_; }
  /// The gain now.
  [[nodiscard]] Gains gains() const noexcept { return {k_}; }
  /// Replaces K when `g.check()` passes and returns its status; otherwise changes nothing.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) k_ = g.k;
    return status;
  }
  /// The empty state.
  [[nodiscard]] State state() const noexcept { return {}; }
  /// Nothing to restore.
  void set_state(const State&) noexcept {}
  /// The period T the gain was designed for (the SampledController must run at it).
  [[nodiscard]] S design_period() const noexcept { return period_; }

  /// The whole design in double precision (used by the constructor and `check`).
  [[nodiscard]] static detail::LqrDesign<N, M> design(const state_matrix& a, const input_matrix& b,
                                                      const state_matrix& q,
                                                      const input_weight& r,
                                                      S sample_period) noexcept {
    using DN = Eigen::Matrix<double, N, N>;
    using DM = Eigen::Matrix<double, M, M>;
    using DNM = Eigen::Matrix<double, N, M>;
    detail::LqrDesign<N, M> d{};
    d.status = config::first_error(config::positive("DiscreteLQR", "sample_period", sample_period),
                                   detail::finite_entries("A", a), detail::finite_entries("B", b),
                                   detail::finite_entries("Q", q), detail::finite_entries("R", r));
    if (!d.status.ok()) return d;
    const DN A = a.template cast<double>();
    const DNM B = b.template cast<double>();
    const DN Q = q.template cast<double>();
    const DM R = r.template cast<double>();

    const double tol_sym = 1e-12;
    if (!((R - R.transpose()).norm() <= tol_sym * R.norm())) {
      d.status = {"DiscreteLQR", "R", (R - R.transpose()).norm(), "symmetric positive definite"};
      return d;
    }
    // Positive definite: the pivoted LDLᵀ exists with every pivot > 0 (the value: the smallest).
    const Eigen::LDLT<DM> r_ldlt(R);
    const double r_min = r_ldlt.info() == Eigen::Success ? r_ldlt.vectorD().minCoeff()
                                                          : -std::numeric_limits<double>::infinity();
    if (!(r_min > 0.0)) {
      d.status = {"DiscreteLQR", "R", r_min,
                  "symmetric positive definite (the value is the smallest pivot of its LDLT "
                  "factorization)"};
      return d;
    }
    if (!((Q - Q.transpose()).norm() <= tol_sym * (Q.norm() + 1.0))) {
      d.status = {"DiscreteLQR", "Q", (Q - Q.transpose()).norm(), "symmetric positive semidefinite"};
      return d;
    }
    // Semidefinite: the pivoted LDLᵀ exists with every pivot ≥ 0 (Sylvester's law of inertia:
    // D has as many negative entries as Q has negative eigenvalues). The value is the smallest
    // pivot, −∞ when the factorization breaks down (an indefinite Q such as [[0, 1], [1, 0]]).
    const Eigen::LDLT<DN> q_ldlt(Q);
    const double q_min = q_ldlt.info() == Eigen::Success
                             ? q_ldlt.vectorD().minCoeff()
                             : -std::numeric_limits<double>::infinity();
    if (!(q_min >= -1e-12 * (Q.norm() + 1.0))) {
      d.status = {"DiscreteLQR", "Q", q_min,
                  "symmetric positive semidefinite (the value is the smallest pivot of its LDLT "
                  "factorization)"};
      return d;
    }

    const DiscreteLinearSystem<N, M> zoh = zero_order_hold(A, B, static_cast<double>(sample_period));
    d.ad = zoh.a;
    d.bd = zoh.b;

    // Structure-preserving doubling.
    DN Aj = d.ad;
    DN G = d.bd * r_ldlt.solve(d.bd.transpose());
    DN H = Q;
    bool converged = false;
    constexpr int max_iterations = 100;
    for (int j = 1; j <= max_iterations && !converged; ++j) {
      const Eigen::PartialPivLU<DN> w(DN::Identity() + G * H);
      const DN w_a = w.solve(Aj);
      const DN w_g = w.solve(G);
      DN H_next = H + Aj.transpose() * H * w_a;
      DN G_next = G + Aj * w_g * Aj.transpose();
      H_next = (0.5 * (H_next + H_next.transpose())).eval();
      G_next = (0.5 * (G_next + G_next.transpose())).eval();
      const DN A_next = Aj * w_a;
      d.iterations = j;
      if (!H_next.allFinite() || !G_next.allFinite() || !A_next.allFinite()) break;
      // Max-abs norms: a Frobenius norm of a diverging H overflows to inf ≤ inf.
      converged = (H_next - H).cwiseAbs().maxCoeff() <= 1e-12 * H_next.cwiseAbs().maxCoeff();
      H = H_next;
      G = G_next;
      Aj = A_next;
    }
    const char* stabilizable =
        "such that (A, B) is stabilizable: the doubling iteration of the DARE must converge "
        "(the value is the number of steps taken)";
    if (!converged) {
      d.status = {"DiscreteLQR", "B", static_cast<double>(d.iterations), stabilizable};
      return d;
    }
    d.p = H;
    const DM s = R + d.bd.transpose() * d.p * d.bd;
    d.k = s.ldlt().solve(d.bd.transpose() * d.p * d.ad);
    const DN residual = Q + d.ad.transpose() * d.p * d.ad -
                        d.ad.transpose() * d.p * d.bd * d.k - d.p;
    if (!(residual.cwiseAbs().maxCoeff() <= 1e-8 * (d.p.cwiseAbs().maxCoeff() + 1.0))) {
      d.status = {"DiscreteLQR", "B", static_cast<double>(d.iterations), stabilizable};
      return d;
    }
    const DN closed = d.ad - d.bd * d.k;
    d.spectral_radius = detail::spectral_radius(closed);
    if (!(d.spectral_radius < 1.0)) {
      d.status = {"DiscreteLQR", "Q", d.spectral_radius,
                  "such that (A, Q) is detectable: the closed loop A_d - B_d*K must have "
                  "spectral radius < 1 (the value)"};
    }
    return d;
  }

 private:
  gain_matrix k_ = gain_matrix::Zero();
  state_matrix p_ = state_matrix::Zero();
  state_matrix ad_ = state_matrix::Zero();
  input_matrix bd_ = input_matrix::Zero();
  S spectral_radius_{0};
  int iterations_ = 0;
  S period_{0};
};

/// The actuator between a DiscreteLQR (or any full-state law whose N-vector output carries
/// the control in its first M rows) and a plant with M inputs: u_act = the first M rows of
/// the held output (a scalar when M = 1). No dynamics. Models Actuator.
template <std::floating_point S, int N, int M>
  requires(N >= 1 && M >= 1 && M <= N)
struct StateFeedbackInput {
  /// The scalar type.
  using scalar_type = S;
  /// No state.
  using state_type = NoState;
  /// The law's padded output (an N-vector).
  using input_type = Eigen::Matrix<S, N, 1>;
  /// The plant's input: S for M = 1, else an M-vector.
  using output_type = std::conditional_t<M == 1, S, Eigen::Matrix<S, M, 1>>;

  /// The empty state.
  [[nodiscard]] constexpr state_type initial_state() const noexcept { return {}; }
  /// No dynamics.
  [[nodiscard]] constexpr state_type derivative(S, state_type, const input_type&) const noexcept {
    return {};
  }
  /// The first M rows of the held output.
  [[nodiscard]] output_type output(state_type, const input_type& u_held) const noexcept {
    if constexpr (M == 1) {
      return u_held[0];
    } else {
      return u_held.template head<M>();
    }
  }
};

}  // namespace hosm
