// The rubber sole pad under one contact point, as pure functions: a standard linear solid
// (Zener) in the normal direction. A spring k_r (the relaxed stiffness) in parallel with a
// Maxwell arm — a spring k_a in series with a damper c_a = k_a·τ — whose internal deflection w
// (the damper's stroke) is a continuous state:
//
//     in contact (δ > x_free):  f = k_r·δ + k_a·(δ − w),  ẇ = (δ − w)/τ
//     lifted    (δ ≤ x_free):  f = 0,                     ẇ = (x_free − w)/τ
//
// with δ the penetration and x_free = k_a·w/(k_r + k_a) the deflection at which the unloaded
// pad's surface sits while it recovers (a massless surface: the force is continuous at lift-off
// and the pad never pulls). Under a sinusoidal deflection of angular frequency ω the pad has the
// complex stiffness k* = k_r + k_a·iωτ/(1 + iωτ): storage k' = k_r + k_a·ω²τ²/(1 + ω²τ²), loss
// k'' = k_a·ωτ/(1 + ω²τ²), loss factor η = k''/k', and it dissipates π·k''·x₀² per cycle.
// Its eigenvalue is about −1/τ (tens per second for τ of tens of milliseconds), so unlike a
// damper acting directly on the light foot it does not make the integration stiff.
#pragma once

namespace hydroleg {

/// A pad material as a datasheet gives it: the storage stiffness and loss factor at one
/// frequency, and the Maxwell arm's relaxation time.
struct PadMaterial {
    double stiffness_N_per_m = 2e5;     ///< storage stiffness k' at the reference frequency, per point
    double loss_factor = 0;             ///< η = k''/k' at the reference frequency; 0: a plain spring
    double reference_frequency_hz = 2.5;
    double relaxation_time_s = 0.03;    ///< τ = c_a/k_a
};

/// The Zener springs behind a material.
struct PadSprings {
    double relaxed_N_per_m = 0;  ///< k_r: what a held load feels
    double arm_N_per_m = 0;      ///< k_a: the Maxwell arm (0: no arm)
    double relaxation_time_s = 0.03;
};

/// Throws std::invalid_argument naming the field when the material cannot be a Zener solid
/// (k' > 0, η ≥ 0, f > 0, τ > 0, and η·ωτ < 1 so that k_r > 0).
void validate(const PadMaterial& m);

/// k_a = η·k'·(1 + r²)/r and k_r = k'·(1 − η·r), r = 2π·f_ref·τ: the springs that have storage
/// stiffness k' and loss factor η at the reference frequency.
PadSprings padSprings(const PadMaterial& m);

/// Storage stiffness k'(ω) and loss factor η(ω) of the springs [N/m, -].
double storageStiffness(const PadSprings& p, double omega_rad_s);
double lossFactor(const PadSprings& p, double omega_rad_s);

struct PadResponse {
    double force_N = 0;        ///< normal force of the pad (≥ 0), the spring parts only
    double arm_rate_mps = 0;   ///< ẇ
    bool in_contact = false;
};

/// The pad at penetration `depth_m` (positive into the ground) with arm stroke `arm_m`.
PadResponse padResponse(const PadSprings& p, double depth_m, double arm_m);

/// Elastic energy stored in the pad [J]: ½k_r·x² + ½k_a·(x − w)², x the surface's deflection.
double padEnergy(const PadSprings& p, double depth_m, double arm_m);

}  // namespace hydroleg
