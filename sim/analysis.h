// Analysis: the quantities the seed paper reports (docs/model.md section 5), as pure functions and
// accumulators over Snapshots and GasFields, for `fluidbed reproduce`. No I/O, no
// threads. One header per purpose under sim/analysis/; this one includes them all.
//
// --- Index ---
// sim/correlations.h: Ergun and Wen-Yu u_mf · analysis/umf.h: u_mf from a defluidization curve ·
// analysis/mixing.h: DM (seed Eq. 15) in sampling boxes, Lacey · analysis/fraction.h: fractional
// fluidization · analysis/profiles.h: particle velocity profiles and field · analysis/voids.h:
// where the voids rise, what they look like · analysis/bubbles.h: bubbles one by one, tracked
// between snapshots (rise velocity, coalescence, eruption) · analysis/regions.h: connected
// regions of gas cells · analysis/statistics.h: means, batch-mean errors ·
// analysis/restitution.h: the realised restitution of a time step · analysis/spectrum.h: the
// dominant frequency of a series
//
// Conventions (docs/model.md section 1): Y = 0 is the upper wall, Y = W the lower wall; "naturally
// vertical" a_vert = a_z cos(theta) - a_y sin(theta). Accumulators take the snapshots fed to them
// as the independent samples of their standard errors: feed snapshots spaced further apart than
// the flow's correlation time (bubble period, ~0.1-0.5 s here) or the errors come out too small.
// Functions throw std::invalid_argument naming the problem when given inputs they cannot use.
#pragma once

#include "sim/analysis/bubbles.h"
#include "sim/analysis/fraction.h"
#include "sim/analysis/mixing.h"
#include "sim/analysis/profiles.h"
#include "sim/analysis/regions.h"
#include "sim/analysis/restitution.h"
#include "sim/analysis/spectrum.h"
#include "sim/analysis/statistics.h"
#include "sim/analysis/umf.h"
#include "sim/analysis/voids.h"
#include "sim/correlations.h"
