#pragma once
/// @file
/// A control law made into a discrete-time controller with a sample period T: the adapter
/// between the laws of the paper (which hold gains and states) and a sampled-data loop or a
/// user's own real-time loop.
/// Equations: `docs/equations.md#sampled-data-loop`, `docs/equations.md#order-of-operations`.

#include "hosm/core/concepts.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/core/lanes.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"

#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <utility>

namespace hosm {

/// Runs a ControlLaw once per sample period T, counting samples (t_k = k·T, never
/// accumulated). Models Controller.
///
/// Two-phase use, once per sample:
/// @code
///   V u = controller.output(sigma_k);      // u_k from the prior state and σ_k
///   V applied = my_saturation(u);          // optional: whatever really reaches the plant
///   controller.advance(sigma_k, applied);  // every state to sample k+1
/// @endcode
///
/// Subnormal σ: every channel of σ_k with 0 < |σ_i| < the smallest normal number is given to
/// the law as ±0 (flush_subnormal, core/math.hpp), so an update costs the same for every σ.
///
/// Fault policy for bad input: when σ_k has a NaN or ±Inf channel (or one outside the
/// optional plausible range ±max_abs_sigma), or the law's output
/// would be non-finite, `output` returns the last control that was applied (0 before the
/// first good sample), `advance` leaves every state of the law untouched (only the sample
/// counter moves on), and `fault_count()` / `last_sample_faulted()` report it. A non-finite
/// `u_applied` is treated the same way. Once σ is finite again the law resumes from the
/// states it held.
///
/// States that have overflowed: a finite but absurd σ held for long (say 1e306 for
/// thousands of samples) can drive an integral state to ±Inf, after which the law's output
/// is non-finite for every σ. When the output is non-finite on `recovery_samples`
/// consecutive samples whose σ was finite, the law is reset to its initial states (the
/// sample counter and the held control are kept) and `law_resets()` counts it, so the loop
/// recovers by itself instead of holding forever. One such sample alone (an overflow of
/// −k·σ at σ = 1e308) is an ordinary fault and leaves the states untouched.
template <ControlLaw Law>
class SampledController {
 public:
  /// The control law.
  using law_type = Law;
  /// The law's signal type.
  using signal_type = typename Law::signal_type;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<signal_type>;

  /// Consecutive samples with finite σ and non-finite output after which the law's states
  /// are taken as overflowed and reset.
  static constexpr std::int64_t recovery_samples = 8;

  /// Precondition: sample_period finite and > 0 (else std::invalid_argument).
  /// `max_abs_sigma` is the plausible range of the measurement: a sample with any channel
  /// |σ_i| > max_abs_sigma is a fault like a NaN (default +Inf: only non-finite σ is one).
  SampledController(Law law, scalar_type sample_period,
                    scalar_type max_abs_sigma = std::numeric_limits<scalar_type>::infinity())
      : law_(std::move(law)),
        period_(sample_period),
        max_abs_sigma_(max_abs_sigma),
        sigma_bound_(max_abs_sigma < std::numeric_limits<scalar_type>::max()
                         ? max_abs_sigma
                         : std::numeric_limits<scalar_type>::max()) {
    enforce(check(law_, sample_period, max_abs_sigma));
  }

  /// The check the constructor enforces (T finite and > 0, max_abs_sigma > 0), without throwing.
  [[nodiscard]] static ConfigStatus check(
      const Law&, scalar_type sample_period,
      scalar_type max_abs_sigma = std::numeric_limits<scalar_type>::infinity()) noexcept {
    return config::first_error(
        config::positive("SampledController", "sample_period", sample_period),
        config::require(max_abs_sigma > scalar_type{0}, "SampledController", "max_abs_sigma",
                        static_cast<double>(max_abs_sigma), "> 0 (+Inf for no range check)"));
  }

  /// Phase 1: u_k from the prior state and σ_k. Never returns a non-finite value.
  [[nodiscard]] signal_type output(const signal_type& sigma) noexcept
    requires std::floating_point<signal_type>
  {
    faulted_ = !plausible(sigma);
    if (!faulted_) {
      const signal_type u = law_output(sigma);
      if (all_finite(u)) {
        overflowed_samples_ = 0;
        return u;
      }
      non_finite_output();
    }
    ++faults_;
    return held_;
  }
  /// The same for a vector signal, written with one named result for every path so that
  /// it is built in place (NRVO) rather than copied out (a whole-signal copy per sample).
  [[nodiscard]] signal_type output(const signal_type& sigma) noexcept
    requires(!std::floating_point<signal_type>)
  {
    faulted_ = !plausible(sigma);
    signal_type u = faulted_ ? held_ : law_output(sigma);
    if (!faulted_ && all_finite(u)) {
      overflowed_samples_ = 0;
      return u;
    }
    if (!faulted_) {
      non_finite_output();
      u = held_;
    }
    ++faults_;
    return u;
  }

  /// Phase 2: advance every state with σ_k and the control really applied at sample k.
  void advance(const signal_type& sigma, const signal_type& u_applied) noexcept {
    if (!faulted_ && plausible(sigma) && all_finite(u_applied)) {
      advance_law_and_hold(sigma, u_applied);
    } else if (!faulted_) {
      ++faults_;
    }
    faulted_ = false;
    ++index_;
  }

  /// Back to sample 0 with every state of the law at its initial value; clears the faults.
  void reset() noexcept {
    law_.reset();
    index_ = 0;
    held_ = zero_signal<signal_type>();
    faults_ = 0;
    faulted_ = false;
    overflowed_samples_ = 0;
    law_resets_ = 0;
  }

  /// T [s].
  [[nodiscard]] scalar_type sample_period() const noexcept { return period_; }
  /// The plausible range of |σ_i| (+Inf: only non-finite σ is a fault).
  [[nodiscard]] scalar_type max_abs_sigma() const noexcept { return max_abs_sigma_; }
  /// k, the index of the sample about to be (or being) processed.
  [[nodiscard]] std::int64_t sample_index() const noexcept { return index_; }
  /// t_k = k·T of the sample about to be (or being) processed.
  [[nodiscard]] scalar_type time() const noexcept {
    return static_cast<scalar_type>(index_) * period_;
  }
  /// Samples whose σ, output or applied control was non-finite since construction/reset.
  [[nodiscard]] std::int64_t fault_count() const noexcept { return faults_; }
  /// True between an `output` that hit a fault and the `advance` that follows it.
  [[nodiscard]] bool last_sample_faulted() const noexcept { return faulted_; }
  /// Times the law was reset because its states had overflowed (see the class comment).
  [[nodiscard]] std::int64_t law_resets() const noexcept { return law_resets_; }
  /// The last control applied on a good sample (what a faulted sample holds).
  [[nodiscard]] const signal_type& held_output() const noexcept { return held_; }

  /// The law, read-only: its states for traces and plots.
  [[nodiscard]] const Law& law() const noexcept { return law_; }

 private:
  /// The law's output was non-finite on a finite σ: a fault, and after recovery_samples
  /// of them in a row, the law's states are taken as overflowed and reset.
  void non_finite_output() noexcept {
    faulted_ = true;
    if (++overflowed_samples_ >= recovery_samples) {
      law_.reset();
      overflowed_samples_ = 0;
      ++law_resets_;
    }
  }

  /// A vector law with channel kernels (ChannelwiseLaw) is run channel by channel straight
  /// from σ's channels: the same arithmetic as `law_.output(current_sample(σ))`, without
  /// building the whole-signal Sample (a copy of σ) first.
  static constexpr bool by_channel =
      ChannelwiseLaw<Law> && !std::floating_point<signal_type>;
  /// ... and lane_width channels at a time when the law's kernels run on SIMD lanes.
  static constexpr bool by_lanes = by_channel && LaneLaw<Law>;

  [[nodiscard]] signal_type law_output(const signal_type& sigma) {
    if constexpr (by_channel) {
      return channelwise_output(sigma);
    } else {
      return law_.output(current_sample(flush_subnormal(sigma)));
    }
  }

  /// One pass over the channels (one named result: built in place).
  [[nodiscard]] signal_type channelwise_output(const signal_type& sigma) {
    signal_type u;
    const scalar_type t = time();
    for_each_lane_block<signal_type, by_lanes>([&]<class L>(int i) {
      store_channels(
          u, i,
          law_.output_channel(
              Sample<L>{index_, t, flush_subnormal(load_channels<L>(sigma, i)), period_}, i));
    });
    return u;
  }

  /// The law's advance, and u_applied becomes the held control (channel by channel, in
  /// the same pass, for a ChannelwiseLaw on a vector signal).
  void advance_law_and_hold(const signal_type& sigma, const signal_type& u_applied) {
    if constexpr (by_channel) {
      const scalar_type t = time();
      for_each_lane_block<signal_type, by_lanes>([&]<class L>(int i) {
        const L u_i = load_channels<L>(u_applied, i);
        law_.advance_channel(
            Sample<L>{index_, t, flush_subnormal(load_channels<L>(sigma, i)), period_}, u_i, i);
        store_channels(held_, i, u_i);
      });
    } else {
      law_.advance(current_sample(flush_subnormal(sigma)), u_applied);
      held_ = u_applied;
    }
  }

  /// σ finite on every channel and within ±max_abs_sigma: one comparison of the largest
  /// |σ_i| (a vectorised, NaN-propagating reduction for a vector), since x ≤ sigma_bound_
  /// (≤ the largest finite value) is false for NaN and ±Inf as well.
  [[nodiscard]] bool plausible(const signal_type& sigma) const noexcept {
    return max_abs_channel(sigma) <= sigma_bound_;
  }

  [[nodiscard]] Sample<signal_type> current_sample(const signal_type& sigma) const noexcept {
    return Sample<signal_type>{index_, time(), sigma, period_};
  }

  Law law_;
  scalar_type period_;
  scalar_type max_abs_sigma_;
  scalar_type sigma_bound_;
  std::int64_t index_ = 0;
  signal_type held_ = zero_signal<signal_type>();
  std::int64_t faults_ = 0;
  std::int64_t overflowed_samples_ = 0;
  std::int64_t law_resets_ = 0;
  bool faulted_ = false;
};

/// `sampled(law, T)`: the controller that runs `law` every T seconds.
template <ControlLaw Law>
[[nodiscard]] SampledController<Law> sampled(Law law, scalar_of<typename Law::signal_type> T) {
  return SampledController<Law>(std::move(law), T);
}

/// `sampled(law, T, max_abs_sigma)`: the same, with a plausible range for σ.
template <ControlLaw Law>
[[nodiscard]] SampledController<Law> sampled(Law law, scalar_of<typename Law::signal_type> T,
                                             scalar_of<typename Law::signal_type> max_abs_sigma) {
  return SampledController<Law>(std::move(law), T, max_abs_sigma);
}

}  // namespace hosm
