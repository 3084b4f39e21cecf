// Simbody adapter for the ground contact of the soles: contact points fixed on bodies (the
// corners and edges of each sole) pressed against the ground plane z = 0 by
// hydroleg::pointContactForce with the model's contact law (contact_law.h), with their stick
// anchors as a discrete variable moved at every tick by updateAnchors() and each point's law
// state (the rubber pad's arm stroke, sole_pad.h) as a continuous state (a Z variable, like the
// actuator torques). It also plays the soles' 6-axis force/torque sensors: sensorWrench()
// sums the contact forces of one body into a force and a moment about the sensor's origin.
#pragma once

#include "hydroleg/contact/ground_contact.h"
#include "hydroleg/contact/zmp.h"

#include <Simbody.h>

#include <memory>
#include <vector>

namespace hydroleg {

class GroundContactForce : public SimTK::Force::Custom::Implementation {
public:
    /// One body (a sole) and its contact points in that body's frame.
    struct Patch {
        SimTK::MobilizedBody body;
        std::vector<SimTK::Vec3> points;
    };

    /// `terrain`: the floor the points press on (terrain.h; default the plane z = 0).
    GroundContactForce(std::vector<Patch> patches, const ContactParams& params, const Terrain& terrain = Terrain());

    /// Moves every point's anchor as the friction law says (call once per control tick).
    void updateAnchors(SimTK::State& s) const;
    /// Seats every anchor under its point (at the start of a run).
    void resetAnchors(SimTK::State& s) const;
    /// Puts every pad at rest at its point's present depth (the arm relaxed, w = max(δ, 0)):
    /// the start of a run standing, or a box placed on the ground.
    void relaxPads(SimTK::State& s) const;
    /// Stroke of point k's pad arm [m] (points numbered patch by patch).
    double padArm(const SimTK::State& s, int point) const;

    /// Net ground wrench on patch i, about `sensor_station` of its body, world frame.
    FootWrench sensorWrench(const SimTK::State& s, int patch,
                            const SimTK::Vec3& sensor_station) const;
    /// Total normal force on patch i [N].
    double normalForce(const SimTK::State& s, int patch) const;

    const std::vector<Patch>& patches() const { return patches_; }
    const ContactParams& params() const { return params_; }
    /// The normal law (contact.law) the points push with.
    const ContactLaw& law() const { return *law_; }
    const Terrain& terrain() const { return terrain_; }
    const SimTK::SimbodyMatterSubsystem& matterOf() const { return *matter_; }

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    void realizeTopology(SimTK::State& s) const override;
    void realizeAcceleration(const SimTK::State& s) const override;

private:
    /// World position and velocity of every point, patch by patch.
    void pointKinematics(const SimTK::State& s, int patch, std::vector<Eigen::Vector3d>& p,
                         std::vector<Eigen::Vector3d>& v) const;
    /// The floor's plane under a point and the law it presses with there (a soft patch's own).
    const ContactLaw& lawAt(const Eigen::Vector3d& p, GroundPlane& g) const;
    /// Point j's force (at p moving with v), its law state `state`, on a terrain that is not flat.
    Eigen::Vector3d pointForce(const Eigen::Vector3d& p, const Eigen::Vector3d& v, const double* anchors,
                               int j, double state) const;
    const SimTK::Vector& anchors(const SimTK::State& s) const;
    SimTK::Vector& updAnchors(SimTK::State& s) const;

    std::vector<Patch> patches_;
    std::vector<int> first_point_;  ///< index of each patch's first point in the anchor vector
    int num_points_ = 0;
    ContactParams params_;
    std::unique_ptr<ContactLaw> law_;
    Terrain terrain_;
    std::vector<std::unique_ptr<ContactLaw>> patch_laws_;  ///< one per terrain soft patch
    const SimTK::SimbodyMatterSubsystem* matter_ = nullptr;
    mutable SimTK::DiscreteVariableIndex anchors_ix_;  ///< 2 numbers (x, y) per point
    mutable SimTK::ZIndex arms_ix_;                    ///< first of num_points_ pad arm strokes
    // Reused point kinematics of the hot paths (every evaluation, every tick): no allocation
    // after the first. One system is realized by one thread at a time, so sharing is safe.
    mutable std::vector<Eigen::Vector3d> scratch_p_, scratch_v_;
};

/// Moves the contact anchors at a fixed rate (the model's contact.anchor_update_hz) between
/// integration steps.
class ContactAnchorHandler : public SimTK::PeriodicEventHandler {
public:
    ContactAnchorHandler(const GroundContactForce& contact, double interval_s)
        : SimTK::PeriodicEventHandler(interval_s), contact_(contact) {}
    void handleEvent(SimTK::State& s, SimTK::Real, bool&) const override;

private:
    const GroundContactForce& contact_;
};

}  // namespace hydroleg
