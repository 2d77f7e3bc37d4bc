#pragma once
/// @file
/// HOSM_HOT_PATH, on a controller's per-sample entry points (`SampledController::compute` and
/// `commit`): inline them into the caller, and everything they call into them (GCC and Clang
/// when optimizing; nothing otherwise, so Debug builds compile as before).
///
/// Measured (GCC 12 -O2, the eq. 14 controller; bench/README.md, "Inlining the hot path"):
/// without it GCC keeps `compute`, the law's advance inside `commit` and
/// `FilterCascade::advance` out of line, so a result's bookkeeping (owner, ticket, index)
/// is stored and re-read instead of folded: 619 against 559 instructions per update
/// (callgrind), and 1.13–1.15× against 1.03–1.07× the hand-written update's time (three
/// runs of 41 alternated timings each). The fault paths are inlined too: kept out of line and
/// `cold`, eq. 19's nan_burst p99 was 1.93× and 1.16× its sliding p99 against 1.29× and 0.98×
/// inlined (bench/latency.cpp, two alternated runs each).
/// HOSM_OUT_OF_LINE marks the one function that must not be inlined: the recompute of a stale
/// result, which calls `commit` again (inlining it would be recursive).
/// Infrastructure: no equation.

#if defined(__GNUC__) && defined(__OPTIMIZE__)
/// Inline into the caller, and inline every call inside.
#define HOSM_HOT_PATH [[gnu::always_inline, gnu::flatten]]
/// Never inline (a function that calls a HOSM_HOT_PATH function of which it is part).
#define HOSM_OUT_OF_LINE [[gnu::noinline]]
#else
/// Inline into the caller, and inline every call inside (off: not optimizing).
#define HOSM_HOT_PATH
/// Never inline (off: not optimizing).
#define HOSM_OUT_OF_LINE
#endif
