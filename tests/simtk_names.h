// The Simbody names the single-body tests use. Using-declarations, not `using namespace SimTK`:
// SimTK's generic operator templates would otherwise capture Eigen's expressions.
#pragma once

#include <Simbody.h>

using SimTK::Body;
using SimTK::Force;
using SimTK::GeneralForceSubsystem;
using SimTK::Inertia;
using SimTK::MassProperties;
using SimTK::MobilizedBody;
using SimTK::MobilizerUIndex;
using SimTK::MultibodySystem;
using SimTK::Rotation;
using SimTK::RungeKutta3Integrator;
using SimTK::RungeKuttaMersonIntegrator;
using SimTK::SimbodyMatterSubsystem;
using SimTK::State;
using SimTK::TimeStepper;
using SimTK::Transform;
using SimTK::UnitVec3;
using SimTK::Vec3;
using SimTK::ZAxis;
