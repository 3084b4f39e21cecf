// A linear spring and dashpot in parallel at each point (Kelvin–Voigt), the simplest compliant
// contact: f_n = max(0, k·δ + d·δ̇) while the point is below the ground (δ = −z > 0), and 0
// above it. Unlike the rubber pad of sole_pad.h it has no state and no frequency-dependent loss;
// the dashpot makes the force jump by d·δ̇ at touch-down, and max(0, ·) keeps the ground from
// pulling on a point leaving it. `contact.law: kelvin_voigt` with `damping_Ns_per_m`.
#pragma once

#include "hydroleg/contact/contact_law.h"
#include "hydroleg/contact/contact_laws.h"

namespace hydroleg {

class KelvinVoigtContact final : public ContactLaw {
public:
    KelvinVoigtContact(double stiffness_N_per_m, double damping_Ns_per_m);
    double normalForce(double z, double zdot, double state, double* state_rate = nullptr) const override;
    bool hasState() const override { return false; }
    double restingState(double) const override { return 0; }
    double heldStiffness() const override { return k_; }

private:
    double k_, d_;
};

/// contact.law: kelvin_voigt (contact_laws.h).
ContactLawEntry kelvinVoigtLaw();

}  // namespace hydroleg
