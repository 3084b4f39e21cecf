// The paper's joint position controller, eq. (5), as pure functions:
//
//   u = k1 (theta_d − theta) − k2 theta_dot − k3 tau + k4 theta_d
//
// k1..k3 are state-feedback gains, k4 corrects the steady-state error (k_ff = k1 + k4 in the
// paper's first form). A GainRow is one mode (low, middle or high); a GainTable holds the three
// modes of one joint, and blendGains() interpolates between them with the scheduler's blend
// s in [-1, 1] (-1 low, 0 middle, +1 high), each gain linearly, as section III.C describes.
#pragma once

#include "hydroleg/actuation/hydraulic_actuator.h"
#include "hydroleg/model/gain_table.h"

#include <array>
#include <string>

namespace hydroleg {

/// Gains at blend s: s ≥ 0 → middle + s·(high − middle); s < 0 → middle + |s|·(low − middle).
/// s is clamped to [-1, 1].
GainRow blendGains(const GainTable& table, double s);

/// Share of `mode` in the blend s (clamped to [-1, 1]): blendGains(t, s) = Σ_mode w·t.row(mode).
/// Low max(0, −s), middle 1 − |s|, high max(0, s); the three sum to 1.
double modeWeight(GainMode mode, double s);

/// Eq. (5): valve command before saturation [D/A units].
double stateFeedback(const GainRow& k, double theta_desired, double theta, double theta_dot,
                     double tau);

/// A load feed-forward added to eq. (5) (beyond the paper): the valve command that makes a joint
/// at rest on its target carry the torque `tau_load` without error — the holding command
/// b·τ/(C·c) plus the k3·τ that eq. (5)'s torque feedback takes away. Eq. (5)'s quasi-static
/// error e ≈ [(a/c + k2)·θ̇ + (b/c + k3)·τ − k4·θd] / k1 then carries (b/c + k3)·(τ − tau_load)
/// in place of its load term [D/A units].
double loadFeedforward(const GainRow& k, const ActuatorParams& p, double theta, double tau_load);

/// A rate feed-forward added to eq. (5) (beyond the paper): the valve flow C·a·θ̇d/c that moves the
/// joint at the planned rate θ̇d with the torque unchanged, plus k2·θ̇d, so that eq. (5)'s damping
/// acts on the rate error θ̇ − θ̇d; the flow term of the error above then carries (θ̇ − θ̇d)
/// [D/A units].
double rateFeedforward(const GainRow& k, const ActuatorParams& p, double theta, double rate_planned);

}  // namespace hydroleg
