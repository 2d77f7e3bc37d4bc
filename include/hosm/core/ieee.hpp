#pragma once
/// @file
/// hosm needs IEEE 754 NaN and infinity semantics: its fault policy (SampledController) finds
/// a NaN or ±Inf σ or output through comparisons (`max|σ_i| <= bound` is false for NaN) and
/// `std::isfinite`. `-ffinite-math-only` (part of `-ffast-math` and `-Ofast`) lets the
/// compiler assume that no value is ever NaN or ±Inf and delete exactly those checks: a NaN
/// σ then gives a NaN u with no fault counted, and every later output is NaN. hosm therefore
/// refuses to compile under it. `-ffast-math -fno-finite-math-only` compiles: the NaN policy
/// holds there (tests/fastmath/), but results are no longer bit-identical between builds or
/// between vector and scalar channels (reassociation, contraction, signed zeros).
/// Infrastructure, no equation (the fault policy it protects: `docs/equations.md#order-of-operations`).

#if defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__
#error "hosm: compiled with -ffinite-math-only (implied by -ffast-math and -Ofast), which removes the NaN/Inf checks of hosm's fault policy; add -fno-finite-math-only after it (see hosm/core/ieee.hpp)"
#endif
