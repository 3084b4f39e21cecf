// The largest push a walker that balances on its ankles and steps can survive, by the linear
// inverted pendulum: toward the stance side without crossing steps (issue 33's stance-side goal),
// and toward a step (docs/robustness.md).
//
// Along the push, u from the stance sole's centre (u > 0 toward the push), the DCM ξ = c + ċ/ω
// obeys ξ̇ = ω(ξ − p) + a, with p the centre of pressure and a = F / (M·ω) while a force F pushes.
// The best the stance ankle can do is to hold p at the sole's outer edge u = h. A push J = F·d of
// duration d started at ξ0 then leaves
//   ξ1 = h + (ξ0 − h)·e + (a/ω)·(e − 1),   e = e^(ωd).
// - The ankle alone: ξ1 ≤ h, and the DCM comes back over the sole. The largest such push is
//     J_ankle = M·ω²·d·(h − ξ0)·e / (e − 1).
// - A cross step: the swing foot may not cross, so it lands at least w_min from the stance foot
//   (on its far side); the stance foot lifts L after the push ends and steps out in S, at most
//   w_max from the foot that landed, with p held at that foot's inner edge meanwhile. The DCM is
//   caught if it is inside the new sole's outer edge at the landing, which holds for
//     J ≤ J_ankle + M·ω²·d / (e − 1) · (w_max·e^(−ωS) − w_min)·e^(−ωL).
//   The step adds to the ankle's push only if S < ln(w_max / w_min) / ω: a slower swing loses
//   more to the divergence from the inner edge than the wider step gains.
// - A step toward the push (the swing foot lands L after the push ends, at most w from the stance
//   sole's centre along it, with p at the stance sole's edge toward the push meanwhile) catches
//   the DCM if it is inside the landed sole's far edge, w + h:
//     J ≤ M·ω²·d / (e − 1) · ((h − ξ0)·e + w·e^(−ωL)).
//   The same along any axis: sideways toward the swing foot, or forward and back with h the
//   sole's half length.
// No rolling of the sole, no angular momentum about the mass centre: an upper bound for a walker
// that steps and balances on its ankles.
#pragma once

namespace hydroleg {

struct LateralPushCase {
    double omega = 0;          ///< √(g / z_c) [1/s]
    double mass_kg = 0;        ///< M [kg]
    double push_s = 0.1;       ///< d, the push's duration [s]
    double half_width_m = 0;   ///< h: the stance sole's centre to its outer edge [m]
    double dcm_at_push_m = 0;  ///< ξ0 along the push from the stance sole's centre (< 0: toward the other foot) [m]
};

struct CrossStep {
    double lift_after_push_s = 0;  ///< L: from the push's end to the stance foot's lift-off [s]
    double swing_s = 0;            ///< S: the stance foot's step out [s]
    double min_width_m = 0;        ///< w_min: the landed swing foot's least distance from the stance foot [m]
    double max_width_m = 0;        ///< w_max: the step out's largest distance from the landed foot [m]
};

/// J_ankle [N·s]; throws std::invalid_argument for ω, M, d or h ≤ 0, or ξ0 ≥ h.
double ankleImpulseBound(const LateralPushCase& c);

/// The largest push a cross step catches (may be below J_ankle, or negative) [N·s]; throws for
/// the case's errors, S or L < 0, or w_min, w_max ≤ 0.
double crossStepImpulseBound(const LateralPushCase& c, const CrossStep& s);

/// The largest push survived either way: max(J_ankle, the cross step's) [N·s].
double stanceSidePushBound(const LateralPushCase& c, const CrossStep& s);

/// The largest push a step toward it catches, the swing foot landing `landing_after_push_s` after
/// the push ends at most `reach_m` from the stance sole's centre [N·s]; throws for the case's
/// errors, a landing time < 0 or a reach ≤ 0.
double steppingImpulseBound(const LateralPushCase& c, double landing_after_push_s, double reach_m);

/// The longest swing for which the cross step adds to the ankle: ln(w_max / w_min) / ω [s].
double crossStepSwingLimit(double omega, double min_width_m, double max_width_m);

}  // namespace hydroleg
