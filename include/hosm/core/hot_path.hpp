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
/// runs of 41 alternated timings each). The fault paths stay out of line (`gnu::cold`).
/// Infrastructure: no equation.

#if defined(__GNUC__) && defined(__OPTIMIZE__)
/// Inline into the caller, and inline every call inside.
#define HOSM_HOT_PATH [[gnu::always_inline, gnu::flatten]]
/// A fault path: out of line, laid out away from the hot code.
#define HOSM_COLD_PATH [[gnu::noinline, gnu::cold]]
#else
/// Inline into the caller, and inline every call inside (off: not optimizing).
#define HOSM_HOT_PATH
/// A fault path (off: not optimizing).
#define HOSM_COLD_PATH
#endif
