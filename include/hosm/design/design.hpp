#pragma once
/// @file
/// hosm::design: gains from the bounds a user can state (|ḟ| ≤ L1, |f̈| ≤ L2, T, μ, the input
/// gain band), each with the published condition it satisfies, its margin and source, and
/// the predicted accuracy band, calibrated on a family of plants. See README "Choosing gains".
/// Equations: `docs/equations.md#gain-design`.

#include "hosm/design/bounds.hpp"
#include "hosm/design/calibration.hpp"
#include "hosm/design/components.hpp"
#include "hosm/design/controllers.hpp"
