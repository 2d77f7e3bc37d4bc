#pragma once
/// @file
/// HOSM_HOT_PATH, on a controller's per-sample path: inline the function into its caller,
/// and everything it calls into it (GCC and Clang when optimizing; nothing otherwise, so Debug
/// builds compile as before). It is on
/// - `SampledController::compute` and `commit` and their private per-sample helpers;
/// - the whole-signal per-sample functions (`output`, `advance`) of the types that compose
///   components: `LawSum`, `Deadbanded`, `InputGain`, `DisturbanceCompensation`,
///   `FilterCascade`, `paper::ObserverCompensation` and the surfaces' law adapters.
/// Leaf components (a law, observer, filter or differentiator of its own) do not carry it, nor
/// do the composing types' channel kernels (`output_channel`, `advance_channel`), which a
/// vector signal runs in a loop over the channels: forced inline there, they pushed the manifold
/// filter's kernel out of line, and eq. 14 on 16 and 64 channels cost 39.0 and 38.0 ns per
/// channel against 37.9 and 36.8 without (`vector_channels`, two alternated runs).
///
/// Why every composing type: GCC 12 at -O2 inlines a function declared inline only while its
/// body, with what it has inlined already, stays under `max-inline-insns-single` (70), and
/// `flatten` on `commit` is lost once `commit` itself is inlined into the user's loop. So
/// each composing level of a composed law became the one call that stayed: with the attribute
/// on `compute`/`commit` alone, `FilterCascade::advance` of eq. 14 was still a call per
/// sample (583 instructions per update, callgrind), and putting it on one level only moved
/// the call one level up. On every composing level the eq. 14 update is one function with no
/// call but sqrt/cbrt: 559 instructions against the hand-written 499, and the update ratio of
/// `bench/check_ratios.py` went from 1.074, 1.052, 1.047 (and 1.046, 1.048 in a later pair of
/// runs) to 1.024, 1.030, 1.048 (bench/README.md, "Inlining the hot path").
/// HOSM_OUT_OF_LINE marks what must stay out of line: the recompute of a stale result, which
/// calls `commit` again (inlining it would be recursive), and the fault paths of `compute`
/// and `commit`. Inlined, the fault paths made the update so large that GCC put the manifold
/// filter's `advance` back out of line (583 instructions per update against 559).
/// Infrastructure: no equation.

#if defined(__GNUC__) && defined(__OPTIMIZE__)
/// Inline into the caller, and inline every call inside.
#define HOSM_HOT_PATH [[gnu::always_inline, gnu::flatten]]
/// Never inline (the stale-result recompute and the fault paths; see above).
#define HOSM_OUT_OF_LINE [[gnu::noinline]]
#else
/// Inline into the caller, and inline every call inside (off: not optimizing).
#define HOSM_HOT_PATH
/// Never inline (off: not optimizing).
#define HOSM_OUT_OF_LINE
#endif
