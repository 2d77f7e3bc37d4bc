#pragma once
/// @file
/// A control law made into a discrete-time controller with a sample period T: the adapter
/// between the laws of the paper (which hold gains and states) and a sampled-data loop or a
/// user's own real-time loop, with its fault policy for bad measurements.
/// Equations: `docs/equations.md#sampled-data-loop`, `docs/equations.md#order-of-operations`.

#include "hosm/core/concepts.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/core/hot_path.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/sample_status.hpp"
#include "hosm/core/signal.hpp"
#include "hosm/core/tuning.hpp"

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>

namespace hosm {

/// The control of a channel whose sample is faulted, from the last control applied on that
/// channel on a good sample (0 before the first): `p.faulted_output(last_applied_i, i)`. A
/// function of its arguments: `compute` may call it more than once per sample.
template <class P, class S>
concept FaultPolicy = std::copyable<P> && requires(const P& p, S last_applied, int i) {
  { p.faulted_output(last_applied, i) } -> std::convertible_to<S>;
};

/// Fault policy: a faulted channel holds the last control applied on it (the default).
struct HoldLast {
  /// The last control applied on channel i, unchanged.
  template <std::floating_point S>
  [[nodiscard]] constexpr S faulted_output(S last_applied, int) const noexcept {
    return last_applied;
  }
};

/// Fault policy: a faulted channel outputs 0 (the actuator's safe value).
struct ZeroOutput {
  /// 0 on every faulted channel.
  template <std::floating_point S>
  [[nodiscard]] constexpr S faulted_output(S, int) const noexcept {
    return S{0};
  }
};

namespace detail {
struct SampleResultAccess;
}  // namespace detail

/// What `SampledController::compute(σ_k)` found at sample k, for `commit`: the control u_k
/// and the statuses (`docs/equations.md#order-of-operations`). A plain value: it holds σ_k,
/// so `commit(result, u_applied)` needs no σ. Its bookkeeping (which controller and which
/// compute it came from, the fault path's findings) is the controller's own and private. A
/// default-constructed result belongs to no sample.
template <class V>
class SampleResult {
 public:
  /// Number of channels of V.
  static constexpr int channels = channels_of<V>;
  /// u_k: the law's output, or on a held channel the fault policy's. A wrapper may change it
  /// (`Saturated` saturates it); `commit` does not read it.
  V u = zero_signal<V>();
  /// The worst channel status (law_reset > held_nonfinite > held_implausible >
  /// out_of_range > ok).
  SampleStatus status = SampleStatus::ok;

  /// A result of no sample (commit computes one from σ = 0; see SampledController::commit).
  SampleResult() = default;

  /// The status of channel i. Precondition: 0 ≤ i < channels.
  [[nodiscard]] constexpr SampleStatus channel_status(int i) const noexcept {
    return book_.statuses[static_cast<std::size_t>(i)];
  }
  /// True when a channel's control came from the fault policy.
  [[nodiscard]] constexpr bool held() const noexcept { return is_held(status); }
  /// σ_k as given to compute.
  [[nodiscard]] const V& sigma() const noexcept { return book_.sigma; }
  /// k (−1: no sample).
  [[nodiscard]] std::int64_t sample_index() const noexcept { return book_.index; }

 private:
  friend struct detail::SampleResultAccess;
  struct Bookkeeping {
    std::array<SampleStatus, static_cast<std::size_t>(channels)> statuses{};
    V sigma = zero_signal<V>();
    std::int64_t index = -1;
    const void* owner = nullptr;  // the controller that computed it
    std::uint64_t ticket = 0;     // which of its computes (commit recomputes when stale)
    bool faulted_path = false;    // compute took the fault path
    std::array<bool, static_cast<std::size_t>(channels)> non_finite_output{};  // on finite σ_i
  };
  SampleResult(const V& sigma, std::int64_t index, const void* owner, std::uint64_t ticket) noexcept
      : book_{{}, sigma, index, owner, ticket, false, {}} {}
  Bookkeeping book_;
};

namespace detail {
/// SampledController's access to a result's bookkeeping.
struct SampleResultAccess {
  template <class V>
  [[nodiscard]] static SampleResult<V> make(const V& sigma, std::int64_t index,
                                            const void* owner, std::uint64_t ticket) noexcept {
    return SampleResult<V>(sigma, index, owner, ticket);
  }
  template <class V>
  [[nodiscard]] static auto& book(SampleResult<V>& r) noexcept {
    return r.book_;
  }
  template <class V>
  [[nodiscard]] static const auto& book(const SampleResult<V>& r) noexcept {
    return r.book_;
  }
};
}  // namespace detail

/// Runs a ControlLaw once per sample period T, counting samples (t_k = k·T, never
/// accumulated). Models Controller.
///
/// One-way protocol, once per sample (`docs/equations.md#order-of-operations`):
/// @code
///   auto s = controller.compute(sigma_k);  // s.u = u_k, s.status; the controller unchanged
///   V applied = my_saturation(s.u);        // optional: whatever really reaches the plant
///   controller.commit(s, applied);         // every state to sample k+1
/// @endcode
/// `compute` changes nothing that can be observed: the same σ_k gives the same result twice,
/// and `state()`, `telemetry()` and the fault counters move only at `commit`. σ_k is given
/// once; `commit` takes it from the result. When anything changed the controller between the
/// two (another `compute`, `reset`, `set_state`, `set_gains`), or the result belongs to
/// another sample, `commit` computes again from the result's σ_k before it advances.
///
/// Subnormal σ: every channel of σ_k with 0 < |σ_i| < the smallest normal number is given to
/// the law as ±0 (flush_subnormal, core/math.hpp), so an update costs the same for every σ.
///
/// Fault policy, channel by channel. A channel i whose σ_i is NaN or ±Inf, or outside the
/// optional plausible range ±max_abs_sigma, or whose law output would be non-finite, is
/// held: its control is `policy.faulted_output(last applied u_i, i)` (`HoldLast`: the last
/// control applied on that channel, 0 before the first good sample; `ZeroOutput`: 0; or the
/// user's own FaultPolicy), `commit` leaves that channel's states untouched, and the result's
/// statuses, then `status()`, `channel_status(i)`, `fault_count()`, `last_sample_faulted()`
/// report it. The other channels keep working: the laws' channels are independent (paper,
/// Section II). This needs a law with channel kernels (ChannelwiseLaw; a scalar signal
/// trivially); for any other vector law a held channel holds the whole sample. A non-finite
/// `u_applied_i` at `commit` holds channel i. Once σ_i is good again the law resumes from the
/// states it held.
///
/// A σ that really left the range: when channel i has been finite but beyond ±max_abs_sigma
/// for more than `out_of_range_time` seconds in a row, the measurement is taken as real: the
/// law runs on it again (status `out_of_range`), so that the loop is not locked out with a
/// held control while σ grows. Back inside the range the status is `ok` again. Default +Inf:
/// never.
///
/// States that have overflowed: a finite but absurd σ held for long (say 1e306 for thousands
/// of samples) can drive an integral state to ±Inf, after which the law's output is
/// non-finite for every σ. When a channel's output is non-finite on `recovery_samples`
/// consecutive samples whose σ was finite, the law is probed on that channel with σ = 0: if
/// its output is non-finite there too, the states have overflowed and the law is reset to its
/// initial states at `commit` (status `law_reset`; the sample counter and the held control
/// are kept; `law_resets()` counts it), so the loop recovers by itself. If the probe is
/// finite, the states are healthy and only σ is absurd (a sensor saturated or stuck at
/// ±DBL_MAX): nothing is reset, the channel stays held. The reset is of the whole law (every
/// channel's states, and every channel holds for that sample): laws have no per-channel
/// reset.
template <ControlLaw Law, class Policy = HoldLast>
  requires FaultPolicy<Policy, scalar_of<typename Law::signal_type>>
class SampledController {
 public:
  /// The control law run at each sample.
  using law_type = Law;
  /// The fault policy (HoldLast, ZeroOutput or a FaultPolicy of one's own).
  using policy_type = Policy;
  /// The law's signal: σ and u (a scalar or a fixed-size vector).
  using signal_type = typename Law::signal_type;
  /// The floating-point type of signal_type's channels.
  using scalar_type = scalar_of<signal_type>;
  /// Number of channels m of signal_type (1 for a scalar).
  static constexpr int channels = channels_of<signal_type>;
  /// What `compute` returns and `commit` takes.
  using result_type = SampleResult<signal_type>;

 private:
  using access = detail::SampleResultAccess;

 public:

  /// Consecutive samples with finite σ and non-finite output after which the law's states
  /// are probed for an overflow (and reset if they have overflowed).
  static constexpr std::int64_t recovery_samples = 8;

  /// Precondition: sample_period finite and > 0 (else std::invalid_argument).
  /// `max_abs_sigma` is the plausible range of the measurement: a channel with |σ_i| >
  /// max_abs_sigma is a fault like a NaN (default +Inf: only non-finite σ is one).
  /// `out_of_range_time` ≥ 0 [s]: how long a finite σ_i may stay beyond the range before it
  /// is taken as real (default +Inf: never).
  SampledController(Law law, scalar_type sample_period,
                    scalar_type max_abs_sigma = std::numeric_limits<scalar_type>::infinity(),
                    scalar_type out_of_range_time = std::numeric_limits<scalar_type>::infinity(),
                    Policy policy = Policy{})
      : law_(std::move(law)),
        policy_(std::move(policy)),
        period_(sample_period),
        max_abs_sigma_(max_abs_sigma),
        sigma_bound_(max_abs_sigma < std::numeric_limits<scalar_type>::max()
                         ? max_abs_sigma
                         : std::numeric_limits<scalar_type>::max()),
        out_of_range_time_(out_of_range_time) {
    enforce(check(law_, sample_period, max_abs_sigma, out_of_range_time));
    // Samples beyond the range before recovery: ⌈time/T⌉, +Inf → never.
    const double n = std::ceil(static_cast<double>(out_of_range_time) /
                               static_cast<double>(sample_period) - 1e-9);
    out_of_range_samples_ = n < 0x1p62 ? static_cast<std::int64_t>(n < 0.0 ? 0.0 : n)
                                       : std::numeric_limits<std::int64_t>::max();
  }

  /// sample_period finite and > 0, max_abs_sigma > 0, out_of_range_time ≥ 0; the error names the first that is not.
  [[nodiscard]] static ConfigStatus check(
      const Law&, scalar_type sample_period,
      scalar_type max_abs_sigma = std::numeric_limits<scalar_type>::infinity(),
      scalar_type out_of_range_time = std::numeric_limits<scalar_type>::infinity(),
      const Policy& = Policy{}) noexcept {
    return config::first_error(
        config::positive("SampledController", "sample_period", sample_period),
        config::require(max_abs_sigma > scalar_type{0}, "SampledController", "max_abs_sigma",
                        static_cast<double>(max_abs_sigma), "> 0 (+Inf for no range check)"),
        config::require(out_of_range_time >= scalar_type{0}, "SampledController",
                        "out_of_range_time", static_cast<double>(out_of_range_time),
                        ">= 0 (+Inf: never take an out-of-range sigma as real)"));
  }

  /// The same controller settings (period, range, recovery time, policy) around another law:
  /// how wrappers such as `with_input_gain(controller, b)` are built.
  template <ControlLaw Other>
  [[nodiscard]] SampledController<Other, Policy> rebind(Other law) const {
    return SampledController<Other, Policy>(std::move(law), period_, max_abs_sigma_,
                                            out_of_range_time_, policy_);
  }

  /// u_k and its status from the prior state and σ_k. Changes no state, counter or snapshot
  /// (see the class comment); it does refresh the law's per-sample caches that its telemetry
  /// shows (f̂_k), and it is not const and not for concurrent use. Never returns a
  /// non-finite u.
  [[nodiscard]] HOSM_HOT_PATH result_type compute(const signal_type& sigma) noexcept {
    // One named result (NRVO), the law's output written into it.
    result_type r = access::make(sigma, index_, this, ++ticket_);
    if (plausible(sigma)) {
      law_output(sigma, r.u);
      if (all_finite(r.u)) return r;
      faulted_compute(r, true);
      return r;
    }
    faulted_compute(r, false);
    return r;
  }

  /// Every state to sample k+1, with σ_k from `result` and the control really applied at
  /// sample k (the channels held at `compute`, and those whose u_applied is non-finite, stay
  /// frozen). A result that is not current (computed by another controller, or before another
  /// `compute`, `reset`, `set_state` or `set_gains` at this sample) is computed again from its
  /// σ_k first. A result of another sample (committed already, of an earlier sample, or
  /// default-constructed) changes nothing: `stale_results()` counts it.
  HOSM_HOT_PATH void commit(const result_type& result, const signal_type& u_applied) noexcept {
    const auto& book = access::book(result);
    if (book.index != index_) [[unlikely]] {
      ++stale_results_;
      return;
    }
    if (book.ticket != ticket_ || book.owner != this) [[unlikely]] {
      commit_recomputed(book.sigma, u_applied);
      return;
    }
    if (!book.faulted_path && all_finite(u_applied)) {
      if (abnormal_) clear_abnormal();
      advance_law_and_hold(book.sigma, u_applied);
    } else {
      faulted_commit(result, u_applied);
    }
    ++index_;
    ++ticket_;
  }

  /// Back to sample 0 with every state of the law at its initial value; clears the faults.
  void reset() noexcept {
    law_.reset();
    ++ticket_;
    index_ = 0;
    held_ = zero_signal<signal_type>();
    faults_ = 0;
    law_resets_ = 0;
    stale_results_ = 0;
    clear_abnormal();
  }

  /// The sample period T [s].
  [[nodiscard]] scalar_type sample_period() const noexcept { return period_; }
  /// The plausible range of |σ_i| (+Inf: no range check).
  [[nodiscard]] scalar_type max_abs_sigma() const noexcept { return max_abs_sigma_; }
  /// How long [s] a finite σ_i may stay beyond the range before it is taken as real.
  [[nodiscard]] scalar_type out_of_range_time() const noexcept { return out_of_range_time_; }
  /// The fault policy.
  [[nodiscard]] const Policy& policy() const noexcept { return policy_; }
  /// The index k of the sample about to be (or being) processed.
  [[nodiscard]] std::int64_t sample_index() const noexcept { return index_; }
  /// t_k = k·T of the sample about to be (or being) processed.
  [[nodiscard]] scalar_type time() const noexcept {
    return static_cast<scalar_type>(index_) * period_;
  }
  /// Samples with a faulted channel (σ, output or applied control) since construction/reset.
  [[nodiscard]] std::int64_t fault_count() const noexcept { return faults_; }
  /// True when a channel was held at the last committed sample.
  [[nodiscard]] bool last_sample_faulted() const noexcept { return is_held(status()); }
  /// Times the law was reset because its states had overflowed (see the class comment).
  [[nodiscard]] std::int64_t law_resets() const noexcept { return law_resets_; }
  /// Results given to `commit` that belonged to another sample (and changed nothing).
  [[nodiscard]] std::int64_t stale_results() const noexcept { return stale_results_; }
  /// The last control applied on a good sample, channel by channel (what HoldLast holds).
  [[nodiscard]] const signal_type& held_output() const noexcept { return held_; }
  /// The status of channel i at the last sample. Precondition: 0 ≤ i < channels.
  [[nodiscard]] SampleStatus channel_status(int i) const noexcept {
    return status_[static_cast<std::size_t>(i)];
  }
  /// The worst status over the channels at the last sample (law_reset > held_nonfinite >
  /// held_implausible > out_of_range > ok).
  [[nodiscard]] SampleStatus status() const noexcept { return worst_of(status_); }

  /// The law, read-only: its states for traces and plots (`law().get<T>()`, `law().term<I>()`).
  [[nodiscard]] const Law& law() const noexcept { return law_; }

  /// A plain snapshot of the controller's own telemetry.
  struct Telemetry {
    /// k, as sample_index().
    std::int64_t sample_index;
    /// t_k = k·T [s], as time().
    scalar_type time;
    /// The worst channel status at the last sample, as status().
    SampleStatus status;
    /// Samples with a faulted channel, as fault_count().
    std::int64_t fault_count;
    /// Resets of the law after an overflow, as law_resets().
    std::int64_t law_resets;
    /// The last control applied on a good sample, per channel, as held_output().
    signal_type held_output;
    /// Results of another sample given to commit, as stale_results().
    std::int64_t stale_results;
  };
  /// The snapshot for the current sample.
  [[nodiscard]] Telemetry telemetry() const noexcept {
    return {index_, time(), status(), faults_, law_resets_, held_, stale_results_};
  }

  // Run-time gains and state (docs/equations.md#run-time-gains-and-state). Nothing here is
  // on the per-sample path.

  /// The law's gains (`Law::Gains`).
  using Gains = gains_of_t<Law>;
  /// The law's gains now.
  [[nodiscard]] Gains gains() const noexcept
    requires Tunable<Law>
  {
    return law_.gains();
  }
  /// The law's `set_gains(g)`: validates g and changes nothing when it fails (the status
  /// names the parameter and its value); otherwise replaces the gains and keeps every state.
  ConfigStatus set_gains(const Gains& g) noexcept
    requires Tunable<Law>
  {
    ++ticket_;
    return law_.set_gains(g);
  }
  /// A plain snapshot of the law's state and of the controller's own bookkeeping (sample
  /// index, held control, fault counters and per-channel statuses and run counters).
  struct State {
    /// The law's state.
    typename Law::State law;
    /// k, the index of the next sample.
    std::int64_t sample_index;
    /// The last control applied on a good sample, per channel.
    signal_type held_output;
    /// Samples with a faulted channel.
    std::int64_t fault_count;
    /// Resets of the law after an overflow.
    std::int64_t law_resets;
    /// Results of another sample given to commit.
    std::int64_t stale_results;
    /// Each channel's status at the last sample.
    std::array<SampleStatus, static_cast<std::size_t>(channels)> channel_status;
    /// Each channel's run of non-finite outputs on finite σ (the overflow probe's counter).
    std::array<std::int64_t, static_cast<std::size_t>(channels)> overflow_run;
    /// Each channel's run of samples beyond the plausible range.
    std::array<std::int64_t, static_cast<std::size_t>(channels)> out_of_range_run;
    /// Some status or run counter not at rest.
    bool abnormal;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };
  /// A snapshot of the state, taken between samples (after `commit`).
  [[nodiscard]] State state() const noexcept
    requires Restorable<Law>
  {
    return {law_.state(),  index_,           held_,    faults_,  law_resets_, stale_results_,
            status_,       overflow_run_,    out_of_range_run_,  abnormal_};
  }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept
    requires Restorable<Law>
  {
    law_.set_state(s.law);
    index_ = s.sample_index;
    held_ = s.held_output;
    faults_ = s.fault_count;
    law_resets_ = s.law_resets;
    stale_results_ = s.stale_results;
    status_ = s.channel_status;
    overflow_run_ = s.overflow_run;
    out_of_range_run_ = s.out_of_range_run;
    abnormal_ = s.abnormal;
    ++ticket_;
  }

 private:
  using status_array = std::array<SampleStatus, static_cast<std::size_t>(channels)>;
  using count_array = std::array<std::int64_t, static_cast<std::size_t>(channels)>;
  static constexpr std::size_t at(int i) noexcept { return static_cast<std::size_t>(i); }

  /// Severity: ok 0 < out_of_range 1 < held_implausible 2 < held_nonfinite 3 < law_reset 4,
  /// by the enumerator's value (a class member table, not a switch: the fault paths rank every
  /// channel). eq. 19 Vector4d, callgrind, instructions per ±DBL_MAX and per NaN-burst sample:
  /// 774 and 499 with the switch, 744 and 487 with a constexpr local table (rebuilt on the
  /// stack at every call), 684 and 448 with this member and faulted_commit's is_held test
  /// channel by channel.
  static constexpr std::array<std::uint8_t, 5> severity_by_value{0, 3, 2, 4, 1};
  static constexpr int rank(SampleStatus s) noexcept {
    const auto v = static_cast<std::size_t>(s);
    return v < severity_by_value.size() ? severity_by_value[v] : 0;
  }
  /// The worst of the channel statuses.
  static constexpr SampleStatus worst_of(const status_array& statuses) noexcept {
    SampleStatus worst = SampleStatus::ok;
    int worst_rank = 0;
    for (const SampleStatus s : statuses) {
      const int r = rank(s);
      worst = r > worst_rank ? s : worst;
      worst_rank = r > worst_rank ? r : worst_rank;
    }
    return worst;
  }

  /// A vector law with channel kernels (ChannelwiseLaw) is run channel by channel straight
  /// from σ's channels: the same arithmetic as `law_.output(current_sample(σ))`, without
  /// building the whole-signal Sample (a copy of σ) first.
  static constexpr bool by_channel =
      ChannelwiseLaw<Law> && !std::floating_point<signal_type>;
  /// Faults are handled channel by channel (else a faulted channel holds the whole sample).
  static constexpr bool per_channel = by_channel || std::floating_point<signal_type>;

  /// The law's output on σ, written into u (in one pass over the channels for a
  /// ChannelwiseLaw on a vector signal: no whole-signal temporary to copy).
  HOSM_HOT_PATH void law_output(const signal_type& sigma, signal_type& u) {
    if constexpr (by_channel) {
      const scalar_type t = time();
      for_each_channel<signal_type>([&](int i) {
        channel(u, i) = law_.output_channel(
            channel_sample_at(channel(sigma, i), t), i);
      });
    } else {
      u = law_.output(current_sample(sigma));
    }
  }

  /// Channel i of the law's output on σ_i.
  [[nodiscard]] HOSM_HOT_PATH scalar_type channel_output(scalar_type sigma_i, int i) {
    if constexpr (by_channel) {
      return law_.output_channel(channel_sample_at(sigma_i, time()), i);
    } else if constexpr (std::floating_point<signal_type>) {
      return law_.output(current_sample(sigma_i));
    } else {
      // No channel kernel: the whole law on σ_i in every channel (only the overflow probe).
      return channel(law_.output(current_sample(constant_signal<signal_type>(sigma_i))), i);
    }
  }

  /// The law's advance, and u_applied becomes the held control (channel by channel, in
  /// the same pass, for a ChannelwiseLaw on a vector signal).
  HOSM_HOT_PATH void advance_law_and_hold(const signal_type& sigma, const signal_type& u_applied) {
    if constexpr (by_channel) {
      const scalar_type t = time();
      for_each_channel<signal_type>([&](int i) {
        const scalar_type u_i = channel(u_applied, i);
        law_.advance_channel(channel_sample_at(channel(sigma, i), t), u_i, i);
        channel(held_, i) = u_i;
      });
    } else {
      law_.advance(current_sample(sigma), u_applied);
      held_ = u_applied;
    }
  }

  /// The status of channel i from σ_i alone (before the law runs), from how long a finite
  /// σ_i has been beyond the range (the run is counted at commit).
  [[nodiscard]] HOSM_HOT_PATH SampleStatus classify(scalar_type sigma_i, int i) const noexcept {
    const scalar_type a = std::fabs(sigma_i);
    if (!(a <= std::numeric_limits<scalar_type>::max())) return SampleStatus::held_nonfinite;
    if (a <= sigma_bound_) return SampleStatus::ok;
    if (out_of_range_run_[at(i)] < out_of_range_samples_) return SampleStatus::held_implausible;
    return SampleStatus::out_of_range;
  }

  /// Channel i's output was non-finite on a finite σ_i: held, and on the recovery_samples-th
  /// such sample in a row the law is probed with σ_i = 0; only states that give a non-finite
  /// output there too (overflowed) are reset (at commit).
  [[nodiscard]] HOSM_HOT_PATH SampleStatus non_finite_output(int i) noexcept {
    if (overflow_run_[at(i)] + 1 < recovery_samples) return SampleStatus::held_nonfinite;
    if (std::isfinite(channel_output(scalar_type{0}, i))) return SampleStatus::held_nonfinite;
    return SampleStatus::law_reset;
  }

  /// commit of a result that is not current: computed again from its σ_k, then committed
  /// (out of line: it calls commit, which HOSM_HOT_PATH inlines).
  HOSM_OUT_OF_LINE void commit_recomputed(const signal_type& sigma, const signal_type& u_applied) noexcept {
    commit(compute(sigma), u_applied);
  }

  /// The fault path of `compute`: statuses channel by channel, the law's output on the usable
  /// channels, the policy's output on the others. Every channel of `r.u` is written here;
  /// `law_ran`: σ was plausible and r.u is already the law's output on every channel (it is
  /// not computed again).
  HOSM_OUT_OF_LINE void faulted_compute(result_type& r, bool law_ran) noexcept {
    auto& book = access::book(r);
    book.faulted_path = true;
    const signal_type& sigma = book.sigma;
    signal_type& u = r.u;
    auto& status = book.statuses;
    bool reset = false;
    if constexpr (per_channel) {
      for (int i = 0; i < channels; ++i) {
        SampleStatus st = classify(channel(sigma, i), i);
        if (!is_held(st)) {
          const scalar_type u_i = law_ran ? channel(u, i) : channel_output(channel(sigma, i), i);
          channel(u, i) = u_i;
          if (!std::isfinite(u_i)) {
            book.non_finite_output[at(i)] = true;
            st = non_finite_output(i);
            reset = reset || st == SampleStatus::law_reset;
          }
        }
        status[at(i)] = st;
      }
    } else {
      bool usable = true;
      for (int i = 0; i < channels; ++i) {
        status[at(i)] = classify(channel(sigma, i), i);
        usable = usable && !is_held(status[at(i)]);
      }
      if (usable) {
        if (!law_ran) law_output(sigma, u);
        for (int i = 0; i < channels; ++i) {
          if (!std::isfinite(channel(u, i))) {
            book.non_finite_output[at(i)] = true;
            status[at(i)] = non_finite_output(i);
            reset = reset || status[at(i)] == SampleStatus::law_reset;
          }
        }
      }
      // One held channel holds them all: the others take the same status.
      const SampleStatus worst = worst_of(status);
      if (is_held(worst))
        for (SampleStatus& st : status)
          if (!is_held(st)) st = worst;
    }
    if (reset) {
      // The law is reset at commit: nothing advances, every channel takes the policy.
      for (SampleStatus& st : status)
        if (!is_held(st)) st = SampleStatus::held_nonfinite;
    }
    for (int i = 0; i < channels; ++i)
      if (is_held(status[at(i)]))
        channel(u, i) = static_cast<scalar_type>(policy_.faulted_output(channel(held_, i), i));
    r.status = worst_of(status);
  }

  /// The fault path of `commit`: the run counters and statuses from the result, a reset of
  /// overflowed states, and only the channels that were usable at `compute` and whose applied
  /// control is finite advance.
  HOSM_OUT_OF_LINE void faulted_commit(const result_type& r, const signal_type& u_applied) noexcept {
    const auto& book = access::book(r);
    abnormal_ = true;
    status_ = book.statuses;
    bool reset = false;
    // Each channel's status from σ_i alone, as compute classified it. (Not kept in the result:
    // one more per-channel array there made GCC zero the result with `rep stos`, 10 ns more
    // per eq. 19 Vector4d update on the fast path.)
    status_array seen_at{};
    bool all_usable = true;
    for (int i = 0; i < channels; ++i) {
      seen_at[at(i)] = classify(channel(book.sigma, i), i);
      all_usable = all_usable && !is_held(seen_at[at(i)]);
    }
    for (int i = 0; i < channels; ++i) {
      const SampleStatus seen = seen_at[at(i)];
      if (seen == SampleStatus::ok) out_of_range_run_[at(i)] = 0;
      if (seen == SampleStatus::held_implausible) ++out_of_range_run_[at(i)];
      // The law ran on channel i: its run of non-finite outputs goes on, or ends (with a
      // finite output, or with the probe that compute made on its recovery_samples-th one).
      if (!is_held(seen) && (per_channel || all_usable)) {
        const bool goes_on = book.non_finite_output[at(i)] &&
                             overflow_run_[at(i)] + 1 < recovery_samples;
        overflow_run_[at(i)] = goes_on ? overflow_run_[at(i)] + 1 : 0;
      }
      reset = reset || status_[at(i)] == SampleStatus::law_reset;
    }
    if (reset) {
      law_.reset();
      overflow_run_.fill(0);
      ++law_resets_;
    }
    bool any_held = false;
    for (int i = 0; i < channels; ++i) {
      if (!is_held(status_[at(i)]) && !std::isfinite(channel(u_applied, i)))
        status_[at(i)] = SampleStatus::held_nonfinite;
      any_held = any_held || is_held(status_[at(i)]);
    }
    if constexpr (!per_channel) {
      // A whole-signal law: one held channel holds them all (none advances).
      const SampleStatus worst = worst_of(status_);
      if (any_held)
        for (SampleStatus& st : status_)
          if (!is_held(st)) st = worst;
    }
    if (any_held) ++faults_;
    if constexpr (by_channel) {
      const scalar_type t = time();
      for (int i = 0; i < channels; ++i) {
        if (is_held(status_[at(i)])) continue;
        const scalar_type u_i = channel(u_applied, i);
        law_.advance_channel(channel_sample_at(channel(book.sigma, i), t), u_i, i);
        channel(held_, i) = u_i;
      }
    } else {
      if (!any_held) {
        law_.advance(current_sample(book.sigma), u_applied);
        held_ = u_applied;
      }
    }
  }

  /// Every channel back to ok (after a good sample following faults).
  HOSM_HOT_PATH void clear_abnormal() noexcept {
    status_.fill(SampleStatus::ok);
    overflow_run_.fill(0);
    out_of_range_run_.fill(0);
    abnormal_ = false;
  }

  /// σ finite on every channel and within ±max_abs_sigma: one comparison of the largest
  /// |σ_i| (a vectorised, NaN-propagating reduction for a vector), since x ≤ sigma_bound_
  /// (≤ the largest finite value) is false for NaN and ±Inf as well.
  [[nodiscard]] HOSM_HOT_PATH bool plausible(const signal_type& sigma) const noexcept {
    return max_abs_channel(sigma) <= sigma_bound_;
  }

  /// Channel i's sample at t = t_k: σ_i flushed of subnormals (t hoisted out of channel loops).
  [[nodiscard]] HOSM_HOT_PATH Sample<scalar_type> channel_sample_at(scalar_type sigma_i,
                                                                   scalar_type t) const noexcept {
    return Sample<scalar_type>{index_, t, flush_subnormal(sigma_i), period_};
  }

  template <class V>
  [[nodiscard]] HOSM_HOT_PATH Sample<V> current_sample(const V& sigma) const noexcept {
    return Sample<V>{index_, time(), flush_subnormal(sigma), period_};
  }

  Law law_;
  Policy policy_;
  scalar_type period_;
  scalar_type max_abs_sigma_;
  scalar_type sigma_bound_;
  scalar_type out_of_range_time_;
  std::int64_t out_of_range_samples_ = 0;
  std::int64_t index_ = 0;
  signal_type held_ = zero_signal<signal_type>();
  std::int64_t faults_ = 0;
  std::int64_t law_resets_ = 0;
  status_array status_{};
  count_array overflow_run_{};
  count_array out_of_range_run_{};
  std::int64_t stale_results_ = 0;
  std::uint64_t ticket_ = 1;  ///< counts computes and changes: a result is current when equal
  bool abnormal_ = false;     ///< some status or run counter is not at rest
};

/// `sampled(law, T)`: the controller that runs `law` every T seconds.
template <ControlLaw Law>
[[nodiscard]] SampledController<Law> sampled(Law law, scalar_of<typename Law::signal_type> T) {
  return SampledController<Law>(std::move(law), T);
}

/// `sampled(law, T, max_abs_sigma[, out_of_range_time])`: the same, with a plausible range
/// for σ (and the time after which a σ beyond it is taken as real).
template <ControlLaw Law>
[[nodiscard]] SampledController<Law> sampled(
    Law law, scalar_of<typename Law::signal_type> T,
    scalar_of<typename Law::signal_type> max_abs_sigma,
    scalar_of<typename Law::signal_type> out_of_range_time =
        std::numeric_limits<scalar_of<typename Law::signal_type>>::infinity()) {
  return SampledController<Law>(std::move(law), T, max_abs_sigma, out_of_range_time);
}

/// `sampled<Policy>(law, T, max_abs_sigma, out_of_range_time, policy)`: with a fault policy.
template <class Policy, ControlLaw Law>
  requires FaultPolicy<Policy, scalar_of<typename Law::signal_type>>
[[nodiscard]] SampledController<Law, Policy> sampled(
    Law law, scalar_of<typename Law::signal_type> T,
    scalar_of<typename Law::signal_type> max_abs_sigma,
    scalar_of<typename Law::signal_type> out_of_range_time, Policy policy) {
  return SampledController<Law, Policy>(std::move(law), T, max_abs_sigma, out_of_range_time,
                                        std::move(policy));
}

}  // namespace hosm
