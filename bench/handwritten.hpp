#pragma once
/// @file
/// Hand-written baselines: the paper's eq. 14–16 controller and its sampled-data loop as
/// plain C-style code (one struct of doubles, free functions, no templates), the code a
/// control engineer would write by hand. The same arithmetic in the same order as
/// `hosm::paper::eq14<double>` inside `hosm::SampledController` (including its fault policy
/// for non-finite input), and as `hosm::SampledDataLoop` with the paper's plant and Euler,
/// so the results agree bit for bit and the time ratio library/handwritten measures only
/// what hosm's compile-time composition costs. That includes hosm's flush of subnormals
/// (core/math.hpp: σ on entry, the argument of every signed power, the error and integral
/// states after each update), which makes the update cost the same for every input: the
/// hand-written code flushes at the same places (hw_flush). The flush's own cost, measured
/// with it taken out of both (bench/README.md), is part of the library's update time.
///
/// Order per sample (docs/equations.md#order-of-operations):
///  output:  e = σ − σ̂;  f̂ = 3·sig(e)^½ + 4·w;  u = −10σ + (−0.05·sig(σ)^½ − 5·I) + (−z1)
///  advance: I += T·sig(σ)^⅓;
///           filter stage 1 (mid = z3):  z3 += T·(1.5·sig(f̂ − z3)^½ + 2·w3),  w3 += T·sign(·);
///           filter stage 2 (d = mid − z1, J = d + 0.2·q):
///                 z1 += T·(z2 + 10·sig(J)^½),  z2 += T·5·sign(J),  q += T·sig(d)^⅔;
///           observer:  σ̂ += T·(f̂ + u),  w += T·sign(e).

#include <math.h>

namespace hosm_bench {
namespace handwritten {

struct Eq14Controller {
  double T;
  /* smooth PI (eq. 7 part of 14) */
  double pi_integral;
  /* super-twisting observer (eq. 15) */
  double sigma_hat, obs_w, obs_error, f_hat;
  /* filter stage 1, super-twisting filter (eq. 16) */
  double z3, flt_w;
  /* filter stage 2, nonlinear manifold filter (eq. 16) */
  double z1, z2, q, J;
  /* sampling and fault policy */
  long long index;
  double held;
  long long faults;
  int faulted;
};

static inline void eq14_init(Eq14Controller* c, double T) {
  c->T = T;
  c->pi_integral = 0.0;
  c->sigma_hat = 0.0;
  c->obs_w = 0.0;
  c->obs_error = 0.0;
  c->f_hat = 0.0;
  c->z3 = 0.0;
  c->flt_w = 0.0;
  c->z1 = 0.0;
  c->z2 = 0.0;
  c->q = 0.0;
  c->J = 0.0;
  c->index = 0;
  c->held = 0.0;
  c->faults = 0;
  c->faulted = 0;
}

static inline double hw_sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }
/* A subnormal is ±0 (DBL_MIN = 2^-1022, the smallest normal double). */
static inline double hw_flush(double x) { return fabs(x) < 0x1p-1022 ? copysign(0.0, x) : x; }
static inline double hw_sig_half(double x) {
  x = hw_flush(x);
  return copysign(sqrt(fabs(x)), x);
}
/* cbrt at the cost of a normal cbrt for every x (±0 is handed to cbrt as 1). */
static inline double hw_cbrt(double x) {
  x = hw_flush(x);
  const int zero = x == 0.0;
  const double c = cbrt(zero ? 1.0 : x);
  return zero ? x : c;
}
static inline double hw_sig_third(double x) { return hw_cbrt(x); }
static inline double hw_sig_two_thirds(double x) {
  const double c = hw_cbrt(x);
  return c * fabs(c);
}

/* Phase 1: u_k from the prior state and σ_k. */
static inline double eq14_output(Eq14Controller* c, double sigma) {
  c->faulted = !isfinite(sigma);
  sigma = hw_flush(sigma);
  if (!c->faulted) {
    double u = -10.0 * sigma;
    u = u + (-0.05 * hw_sig_half(sigma) - 5.0 * c->pi_integral);
    c->obs_error = hw_flush(sigma - c->sigma_hat);
    c->f_hat = 3.0 * hw_sig_half(c->obs_error) + 4.0 * c->obs_w;
    u = u + (-c->z1);
    if (isfinite(u)) return u;
    c->faulted = 1;
  }
  ++c->faults;
  return c->held;
}

/* Phase 2: every state to sample k+1, with σ_k and the control applied at k. */
static inline void eq14_advance(Eq14Controller* c, double sigma, double u_applied) {
  if (!c->faulted && isfinite(sigma) && isfinite(u_applied)) {
    const double T = c->T;
    sigma = hw_flush(sigma);
    c->pi_integral = hw_flush(c->pi_integral + T * hw_sig_third(sigma));

    const double mid = c->z3;
    const double e3 = c->f_hat - c->z3;
    c->z3 = hw_flush(c->z3 + T * (1.5 * hw_sig_half(e3) + 2.0 * c->flt_w));
    c->flt_w = hw_flush(c->flt_w + T * hw_sign(e3));

    const double d = mid - c->z1;
    c->J = hw_flush(d + 0.2 * c->q);
    c->z1 = hw_flush(c->z1 + T * (c->z2 + 10.0 * hw_sig_half(c->J)));
    c->z2 = hw_flush(c->z2 + T * (5.0 * hw_sign(c->J)));
    c->q = hw_flush(c->q + T * hw_sig_two_thirds(d));

    c->sigma_hat = hw_flush(c->sigma_hat + T * (c->f_hat + u_applied));
    c->obs_w = hw_flush(c->obs_w + T * hw_sign(c->obs_error));
    c->held = u_applied;
  } else if (!c->faulted) {
    ++c->faults;
  }
  c->faulted = 0;
  ++c->index;
}

/* The paper's run, Figs. 1–3: dσ/dt = e^σ − 1 + sin t + u (eq. 1), u from eq. 14 held over
   each T, explicit Euler with n sub-steps of τ = T/n, t = T·(k + j/n). Returns σ(tf).
   sin(t) is evaluated before exp(σ), as in hosm::PaperDisturbance: the order of the two calls
   changes no bit of the result, but sin(t) does not depend on σ, so calling it first keeps it
   off the σ → exp → σ dependency chain (about 10 % of the run time on this machine). */
static inline double paper_loop_smooth_euler(double sigma0, double T, int substeps,
                                             long long samples) {
  Eq14Controller c;
  eq14_init(&c, T);
  double sigma = sigma0;
  const double n = (double)substeps;
  const double tau = T / n;
  for (long long k = 0; k < samples; ++k) {
    const double u = eq14_output(&c, sigma);
    eq14_advance(&c, sigma, u);
    const double kd = (double)k;
    for (int j = 0; j < substeps; ++j) {
      const double t = T * (kd + (double)j / n);
      const double s = sin(t);
      const double f = exp(sigma) - 1.0 + s;
      sigma = sigma + tau * (f + u);
    }
  }
  return sigma;
}

/* True when eq14_output/eq14_advance and hosm::paper::eq14<double> give bit-identical
   outputs over the whole closed-loop σ sequence (bench/baseline_check.cpp). */
bool matches_library();

}  // namespace handwritten
}  // namespace hosm_bench
