// Compliant point contact between a sole and the flat ground z = 0, as pure functions.
//
// Normal: the rubber pad of sole_pad.h (a Zener solid: relaxed spring k_r and a Maxwell arm whose
// stroke w is a state) plus Hunt–Crossley dissipation on the relaxed spring,
// f_n = max(0, f_pad(δ, w) + k_r·c·δ·δ̇), δ the penetration. With loss_factor 0 the pad is the
// linear spring k and the law is Hunt–Crossley's k·δ·(1 + c·δ̇). It has no force jump at
// touch-down; the pad dissipates at the sway's and the steps' frequencies, Hunt–Crossley at the
// light foot's own contact vibration.
// Tangential: an elastic "stick" anchor per point. While a point is loaded, its tangential force
// is the spring-damper −(k_t·s + d_t·v_t) towards its anchor (s = point − anchor in plan),
// limited to the friction cone μ·f_n. At anchor_update_hz (a contact constant) the anchor is moved so the spring
// never exceeds the cone (Coulomb slip) and re-seated under an unloaded point. Unlike a
// velocity-regularised (tanh) friction, a sole held by this model does not creep under a
// sustained sideways load, and it needs no tiny transition velocity (the stiff, 27× slower
// setting the design brief measured). The force is continuous in the state between ticks.
#pragma once

#include "hydroleg/contact/contact_law.h"
#include "hydroleg/contact/contact_laws.h"
#include "hydroleg/contact/sole_pad.h"
#include "hydroleg/contact/terrain.h"

#include <Eigen/Dense>

#include <algorithm>
#include <string>

namespace hydroleg {

struct ContactParams {
    /// The normal law (contact_laws.h): zener_pad, the rubber pad below with Hunt–Crossley
    /// dissipation (the default); kelvin_voigt (kelvin_voigt.h); hunt_crossley (hunt_crossley.h).
    std::string law = "zener_pad";
    double stiffness_N_per_m = 1e5;             ///< k per point: the pad's storage stiffness at
                                                ///< reference_frequency_hz (with loss, else k)
    double loss_factor = 0;                     ///< the pad's η at reference_frequency_hz
    double reference_frequency_hz = 2.5;
    double relaxation_time_s = 0.03;            ///< the pad's Maxwell arm τ
    double dissipation_s_per_m = 1.0;           ///< Hunt–Crossley c (zener_pad, hunt_crossley)
    double friction_coefficient = 0.8;          ///< μ
    double tangential_stiffness_N_per_m = 5e4;  ///< k_t per point
    double tangential_damping_Ns_per_m = 200;   ///< d_t per point
    double anchor_update_hz = 1000;             ///< rate the stick anchors are moved at (a model
                                                ///< constant: not the controller's tick)
    double damping_Ns_per_m = 0;                ///< kelvin_voigt only: the dashpot d per point
};

/// The default law: the rubber pad's Zener springs (its arm stroke the point's state) with
/// Hunt–Crossley dissipation on the relaxed spring, normalContactForce below.
class ZenerPadContact final : public ContactLaw {
public:
    explicit ZenerPadContact(const ContactParams& c);
    double normalForce(double z, double zdot, double state, double* state_rate = nullptr) const override;
    bool hasState() const override { return springs_.arm_N_per_m > 0; }
    double restingState(double depth) const override { return hasState() ? std::max(depth, 0.0) : 0.0; }
    double heldStiffness() const override { return springs_.relaxed_N_per_m; }
    const PadSprings& springs() const { return springs_; }

private:
    ContactParams params_;
    PadSprings springs_;
};

/// contact.law: zener_pad, the default (contact_laws.h).
ContactLawEntry zenerPadLaw();

/// Throws std::invalid_argument naming the field when a parameter is out of range.
void validate(const ContactParams& p);

/// The pad material of the parameters, and its Zener springs.
PadMaterial padMaterial(const ContactParams& c);
PadSprings padSprings(const ContactParams& c);

/// Normal force on a point at height z sinking at −ż, its pad's arm at stroke `arm`; `arm_rate`
/// (if given) receives ẇ. `springs` = padSprings(c), computed once by the caller.
double normalContactForce(const ContactParams& c, const PadSprings& springs, double z, double zdot,
                          double arm, double* arm_rate = nullptr);

/// Force of the ground on a point at p moving with v (world, ground plane z = 0), given its
/// anchor and its law's state: the law's normal force and the stick-and-slip friction.
Eigen::Vector3d pointContactForce(const ContactParams& c, const ContactLaw& law, const Eigen::Vector3d& p,
                                  const Eigen::Vector3d& v, const Eigen::Vector2d& anchor, double state);
/// The same for the parameters' law at rest (state 0), the law built here.
Eigen::Vector3d pointContactForce(const ContactParams& c, const Eigen::Vector3d& p,
                                  const Eigen::Vector3d& v, const Eigen::Vector2d& anchor);

/// The same against the floor's plane `g` under p (terrain.h): the law's normal force along g's
/// normal from p's depth and rate along it; the stick spring from the anchor, lifted onto the
/// plane, projected into it. For the plane z = 0 it is the flat form above.
Eigen::Vector3d pointContactForce(const ContactParams& c, const ContactLaw& law, const GroundPlane& g,
                                  const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                                  const Eigen::Vector2d& anchor, double state);

/// The anchor after a tick: unloaded points re-seat under themselves; a loaded point whose
/// spring would leave the friction cone slips until it sits on the cone's edge.
Eigen::Vector2d updatedAnchor(const ContactParams& c, const ContactLaw& law, const Eigen::Vector3d& p,
                              const Eigen::Vector3d& v, const Eigen::Vector2d& anchor, double state);
Eigen::Vector2d updatedAnchor(const ContactParams& c, const Eigen::Vector3d& p,
                              const Eigen::Vector3d& v, const Eigen::Vector2d& anchor);
/// The same against the floor's plane g under p.
Eigen::Vector2d updatedAnchor(const ContactParams& c, const ContactLaw& law, const GroundPlane& g,
                              const Eigen::Vector3d& p, const Eigen::Vector3d& v, const Eigen::Vector2d& anchor,
                              double state);

}  // namespace hydroleg
