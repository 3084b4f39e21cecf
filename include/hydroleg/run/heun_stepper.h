// Integration of a Simbody system by Heun's method (the explicit trapezoid rule, second order,
// two derivative evaluations a step) with the system's periodic event handlers called at their
// times in the order they were added: what Simbody's RungeKutta2Integrator under a TimeStepper
// does, at a fraction of its bookkeeping (its error norms and vector temporaries were ~20 % of
// a run, docs/performance.md). Steps run from event to event (the 1 kHz controller's ticks);
// a step whose error estimate exceeds the accuracy is halved and retried, as an impact at
// touchdown needs. The only continuous-state constraint our systems have is the free pelvis's
// unit quaternion, renormalized after every step; systems with Constraints need Simbody's
// integrators (the constructor refuses them).
#pragma once

#include <Simbody.h>

#include <limits>
#include <vector>

namespace hydroleg {

/// Heun steps with an embedded Euler error estimate:
///   f0 = ẏ(t0, y0),  y1 = y0 + h·f0,  f1 = ẏ(t0 + h, y1),  y = y0 + h/2·(f0 + f1),
///   error = y − y1 = h/2·(f1 − f0),
/// measured as Simbody measures it: the larger of the weighted RMS norms of the u error
/// (weights 1/max(|u|, 1/w_u) at the step's start), of the z error (likewise) and of the q
/// error mapped to u space (N⁺·dq, weights w_u); a step is accepted when that is ≤ accuracy.
/// With ErrorStates::Multibody the z error is left out: the auxiliary states (our actuators'
/// torques, the soles' contact states) are stepped with the rest, and their error reaches the
/// step control through the u's they drive, one step later.
enum class ErrorStates { All, Multibody };

class HeunStepper {
public:
    /// `s` realized to Stage::Model at least: it tells which q's are quaternions.
    /// Throws std::invalid_argument if the system has constraints or accuracy is not > 0.
    HeunStepper(const SimTK::MultibodySystem& system, const SimTK::State& s, double accuracy,
                ErrorStates error_states = ErrorStates::All);
    /// Advances s from its time to exactly t1 > s.getTime(), halving steps that miss the
    /// accuracy; throws std::runtime_error when a step below 1e-9 s still misses it.
    /// Discrete variables stay as they are.
    void stepTo(SimTK::State& s, double t1);
    long steps() const { return steps_; }        ///< accepted steps
    long rejected() const { return rejected_; }  ///< steps halved for accuracy

private:
    /// One attempt from (t0_, y0_, f0_) to t1; leaves s there and returns the error norm.
    double attempt(SimTK::State& s, double t1);
    double errorNorm(const SimTK::State& s, double h);

    const SimTK::MultibodySystem& system_;
    double accuracy_;
    ErrorStates error_states_;
    std::vector<int> quaternion_q_;  ///< first q index of each quaternion (4 q's each)
    double t0_ = 0;
    double h_next_ = std::numeric_limits<double>::infinity();  ///< size to try next (after halvings)
    std::vector<double> y0_, f0_, f1_, u_scale_, z_scale_;
    SimTK::Vector dq_, du_;
    long steps_ = 0, rejected_ = 0;
};

/// Advances a state through time by Heun steps no longer than max_step_s that land on every
/// periodic handler's event times (count·interval, as Simbody computes them), calling each
/// handler whose event falls there, in list order, as TimeStepper does.
class HeunIntegration {
public:
    HeunIntegration(const SimTK::MultibodySystem& system, std::vector<const SimTK::PeriodicEventHandler*> handlers,
                    double max_step_s, double accuracy, const SimTK::State& s,
                    ErrorStates error_states = ErrorStates::All);
    /// Handles the events at the state's own time (TimeStepper::initialize then stepTo do).
    /// Returns false when a handler asked to terminate.
    bool initialize(SimTK::State& s);
    /// Steps to t_end, handling the events at the start (if not yet) and on the way, not those
    /// at t_end itself — the next call handles them first, as TimeStepper::stepTo does (so a
    /// run of T s at 1 kHz has T·1000 ticks). An event time within 1e-9 s of t_end is taken
    /// for it. Returns false when a handler asked to terminate, with s at that event's time.
    bool advanceTo(SimTK::State& s, double t_end);
    long steps() const { return stepper_.steps(); }
    long rejected() const { return stepper_.rejected(); }

private:
    /// Calls the handlers whose event is at t (the state's time), in order; false on a stop.
    bool handleEventsAt(SimTK::State& s, double t);

    HeunStepper stepper_;
    std::vector<const SimTK::PeriodicEventHandler*> handlers_;
    double max_step_s_;
    double last_event_time_ = -std::numeric_limits<double>::infinity();  ///< events handled up to here
};

}  // namespace hydroleg
