#include "hydroleg/run/heun_stepper.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace hydroleg {

using namespace SimTK;

namespace {
constexpr double kMinStep = 1e-9;  // [s] below this a step that misses the accuracy is a failure

// sqrt(Σ (eᵢ·wᵢ)² / n), 0 for n = 0: Simbody's weighted RMS norm
template <class E, class W>
double weightedRms(const E& e, const W& w, int n) {
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += (e(i) * w(i)) * (e(i) * w(i));
    return n ? std::sqrt(sum / n) : 0;
}
}  // namespace

HeunStepper::HeunStepper(const MultibodySystem& system, const State& s, double accuracy, ErrorStates error_states)
    : system_(system), accuracy_(accuracy), error_states_(error_states) {
    if (!(accuracy > 0)) throw std::invalid_argument("HeunStepper: accuracy must be > 0");
    const SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
    if (matter.getNumConstraints() > 0)
        throw std::invalid_argument("HeunStepper: the system has constraints; use a Simbody integrator");
    for (MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b)
        if (matter.isUsingQuaternion(s, b))  // Simbody puts a mobilizer's quaternion first
            quaternion_q_.push_back(matter.getMobilizedBody(b).getFirstQIndex(s));
}

void HeunStepper::stepTo(State& s, double t1) {
    if (!(t1 > s.getTime())) throw std::invalid_argument("HeunStepper: step to a time not after the state's");
    while (s.getTime() < t1) {
        // the step's start: its state, derivative and the error scaling frozen for its attempts
        system_.realize(s, Stage::Acceleration);
        const int n = s.getNY(), nu = s.getNU(), nz = s.getNZ();
        y0_.resize(n), f0_.resize(n), f1_.resize(n), u_scale_.resize(nu), z_scale_.resize(nz);
        t0_ = s.getTime();
        const Vector& y = s.getY();
        const Vector& f = s.getYDot();
        for (int i = 0; i < n; ++i) y0_[i] = y[i], f0_[i] = f[i];
        const Vector &u = s.getU(), &wu = s.getUWeights(), &z = s.getZ(), &wz = s.getZWeights();
        for (int i = 0; i < nu; ++i) u_scale_[i] = std::abs(u[i]) * wu[i] > 1 ? 1 / std::abs(u[i]) : wu[i];
        for (int i = 0; i < nz; ++i) z_scale_[i] = std::abs(z[i]) * wz[i] > 1 ? 1 / std::abs(z[i]) : wz[i];

        // aim for the end, or twice the last accepted step if that is shorter; halve until the
        // step is accurate
        const double remaining = t1 - t0_;
        double h = std::min(remaining, h_next_);
        bool halved = false;
        while (attempt(s, h == remaining ? t1 : t0_ + h) > accuracy_) {
            ++rejected_;
            halved = true;
            h /= 2;
            if (h < kMinStep)
                throw std::runtime_error("Heun integration: a step of " + std::to_string(h) + " s at t = " +
                                         std::to_string(t0_) + " s still misses the accuracy");
            s.updTime() = t0_;  // back to the step's start (discrete variables never moved)
            Vector& yw = s.updY();
            for (int i = 0; i < n; ++i) yw[i] = y0_[i];
        }
        // an accepted step shorter than the interval it was cut from sets the next one's size
        if (h < remaining) h_next_ = halved ? h : 2 * h;
        else if (!halved) h_next_ = std::numeric_limits<double>::infinity();
        ++steps_;
    }
}

double HeunStepper::attempt(State& s, double t1) {
    const int n = static_cast<int>(y0_.size());
    const double h = t1 - t0_;
    s.updTime() = t1;
    {
        Vector& y = s.updY();
        for (int i = 0; i < n; ++i) y[i] = y0_[i] + h * f0_[i];
    }
    system_.realize(s, Stage::Acceleration);
    {
        const Vector& f = s.getYDot();
        for (int i = 0; i < n; ++i) f1_[i] = f[i];
    }
    const double err = errorNorm(s, h);  // s still at the Euler predictor, realized
    Vector& y = s.updY();
    for (int i = 0; i < n; ++i) y[i] = y0_[i] + 0.5 * h * (f0_[i] + f1_[i]);
    for (int q : quaternion_q_) {
        const double norm = std::sqrt(y[q] * y[q] + y[q + 1] * y[q + 1] + y[q + 2] * y[q + 2] + y[q + 3] * y[q + 3]);
        for (int k = 0; k < 4; ++k) y[q + k] /= norm;
    }
    return err;
}

double HeunStepper::errorNorm(const State& s, double h) {
    const int nq = s.getNQ(), nu = s.getNU(), nz = s.getNZ();
    // error = h/2·(f1 − f0), slot by slot: q's (mapped to u space by N⁺), then u's, then z's
    const auto err = [&](int i) { return 0.5 * h * (f1_[i] - f0_[i]); };
    dq_.resize(nq);
    for (int i = 0; i < nq; ++i) dq_[i] = err(i);
    du_.resize(nu);
    system_.multiplyByNPInv(s, dq_, du_);
    const Vector& wu = s.getUWeights();
    const double q_norm = weightedRms([&](int i) { return du_[i]; }, [&](int i) { return wu[i]; }, nu);
    const double u_norm = weightedRms([&](int i) { return err(nq + i); }, [&](int i) { return u_scale_[i]; }, nu);
    if (error_states_ == ErrorStates::Multibody) return std::max(q_norm, u_norm);
    const double z_norm = weightedRms([&](int i) { return err(nq + nu + i); }, [&](int i) { return z_scale_[i]; }, nz);
    return std::max({q_norm, u_norm, z_norm});
}

HeunIntegration::HeunIntegration(const MultibodySystem& system, std::vector<const PeriodicEventHandler*> handlers,
                                 double max_step_s, double accuracy, const State& s, ErrorStates error_states)
    : stepper_(system, s, accuracy, error_states), handlers_(std::move(handlers)), max_step_s_(max_step_s) {
    if (!(max_step_s > 0)) throw std::invalid_argument("HeunIntegration: max_step_s must be > 0");
}

bool HeunIntegration::handleEventsAt(State& s, double t) {
    bool terminate = false;
    for (const PeriodicEventHandler* h : handlers_) {
        if (h->getNextEventTime(s, true) != t) continue;  // its event is not now
        bool stop = false;
        h->handleEvent(s, 1e-6, stop);  // (the accuracy is for projections; ours do none)
        terminate = terminate || stop;
    }
    return !terminate;
}

bool HeunIntegration::initialize(State& s) { return advanceTo(s, s.getTime()); }

bool HeunIntegration::advanceTo(State& s, double t_end) {
    // A t_end within kSame of an event time is that event time: a caller's k·0.05 s and the
    // handlers' count·0.001 s differ in the last bits, and a 1e-17 s step is no step.
    constexpr double kSame = 1e-9;
    auto handleDueEvents = [&] {  // the events at the state's time, once
        if (s.getTime() == last_event_time_) return true;
        last_event_time_ = s.getTime();
        return handleEventsAt(s, s.getTime());
    };
    if (!handleDueEvents()) return false;
    while (s.getTime() < t_end - kSame) {
        double t_event = std::numeric_limits<double>::infinity();
        for (const PeriodicEventHandler* h : handlers_) t_event = std::min(t_event, h->getNextEventTime(s, false));
        const double target = t_event <= t_end + kSame ? t_event : t_end;
        const double t0 = s.getTime();
        const int n = std::max(1, static_cast<int>(std::ceil((target - t0) / max_step_s_ - 1e-9)));
        for (int k = 1; k < n; ++k) stepper_.stepTo(s, t0 + (target - t0) * k / n);
        stepper_.stepTo(s, target);  // lands exactly on the event time
        if (s.getTime() < t_end - kSame && !handleDueEvents()) return false;
    }
    return true;
}

}  // namespace hydroleg
