#include "hydroleg/run/run_observers.h"

#include "hydroleg/io/file_write.h"
#include "hydroleg/util/interrupt.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace hydroleg {

namespace {
bool inMotion(const TickSample& s, double settle_s) { return s.time >= settle_s - 1e-9; }
}  // namespace

CsvRows::CsvRows(RowSink* csv, TrajectoryTable* table, std::vector<const TrajectoryColumn*> columns, long log_every,
                 RunSummary& summary)
    : csv_(csv), table_(table), columns_(std::move(columns)), log_every_(log_every), summary_(summary) {
    row_.reserve(columns_.size());
    if (table_) {
        table_->header.clear();
        for (const TrajectoryColumn* c : columns_) table_->header.push_back(c->name);
        table_->columns.assign(columns_.size(), {});
    }
}

bool CsvRows::onTick(const TickSample& s) {
    if (ticks_++ % log_every_ != 0) return true;
    row_.clear();
    for (const TrajectoryColumn* c : columns_) row_.push_back(c->value(s, c->arg));
    if (csv_) {
        try {
            csv_->writeRow(row_);
        } catch (const WriteError& e) {
            summary_.output_error = e.what();
            return false;
        }
    }
    if (table_)
        for (std::size_t k = 0; k < row_.size(); ++k) table_->columns[k].push_back(row_[k]);
    ++summary_.rows;
    return true;
}

bool CsvRows::flush() {
    if (!csv_) return true;
    try {
        csv_->flush();
        return true;
    } catch (const WriteError& e) {
        summary_.output_error = e.what();
        return false;
    }
}

StopRules::StopRules(double wall_limit_s, RunSummary& summary) : wall_limit_s_(wall_limit_s), summary_(summary) {}

bool StopRules::stopNow() {
    if (wall_limit_s_ > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() > wall_limit_s_) {
        summary_.wall_limited = true;
        return true;
    }
    if (const int sig = interruptSignal()) {  // SIGINT / SIGTERM: stop at this tick, row written
        summary_.interrupted = true;
        summary_.interrupt_signal = sig;
        return true;
    }
    return false;
}

FallRule::FallRule(bool ground, double settle_s, RunSummary& summary)
    : ground_(ground), settle_s_(settle_s), summary_(summary) {}

bool FallRule::onTick(const TickSample& s, bool first_tick) {
    // the pelvis's height over the floor under it (the terrain's, which the controller does not know)
    const double clearance = s.pelvis[2] - summary_.terrain.height(s.pelvis[0], s.pelvis[1]);  // flat: 0
    if (first_tick) pelvis_start_z_ = clearance;
    bool standing = true;
    const auto fall = [&](const std::string& why) {
        standing = false;
        if (summary_.fell) return;
        summary_.fell = true;
        summary_.fall_time_s = s.time;
        summary_.fall_reason = inMotion(s, settle_s_) ? why : "during settle, before the motion started: " + why;
    };
    if (ground_ && clearance < pelvis_start_z_ - kPelvisDropM) fall("the pelvis dropped more than 0.15 m");
    if (ground_ && s.lowest_non_foot_z < 0.0) fall("a link other than a foot touched the ground");
    if (inMotion(s, settle_s_))
        for (int i = 0; i < kNumJoints; ++i)
            if (std::abs(s.des[i] - s.pos[i]) > kTrackingErrorRad)
                fall("tracking error of joint " + jointNames()[i] + " passed 0.3 rad");
    return standing;
}

TrackingStats::TrackingStats(double settle_s, double boundary_fraction, RunSummary& summary)
    : settle_s_(settle_s), boundary_fraction_(boundary_fraction), summary_(summary) {
    for (auto& j : summary_.joints) {
        j.des_min = std::numeric_limits<double>::infinity();
        j.des_max = -std::numeric_limits<double>::infinity();
    }
}

void TrackingStats::onTick(const TickSample& s) {
    if (!inMotion(s, settle_s_)) return;
    summary_.smoothness.add(s.time, s.des, s.u);
    if (s.zmp_valid) {
        // D of the stance the motion starts from (a fall moves the feet and D with them)
        if (!summary_.zmp_seen) summary_.zmp_boundary_m = boundary_fraction_ * s.zmp_D;
        summary_.zmp_y_min = summary_.zmp_seen ? std::min(summary_.zmp_y_min, s.zmp_y) : s.zmp_y;
        summary_.zmp_y_max = summary_.zmp_seen ? std::max(summary_.zmp_y_max, s.zmp_y) : s.zmp_y;
        summary_.zmp_seen = true;
    }
    if (motion_ticks_++ == 0) {
        summary_.pelvis_min = summary_.pelvis_max = s.pelvis;
        summary_.foot_start = s.foot_xy;
    }
    summary_.blend_crossings[0].add(s.l_blend);
    summary_.blend_crossings[1].add(s.r_blend);
    for (int f = 0; f < 2; ++f)
        summary_.foot_slip_m[f] = std::max(summary_.foot_slip_m[f], (s.foot_xy[f] - summary_.foot_start[f]).norm());
    for (int k = 0; k < 3; ++k) {
        summary_.pelvis_min[k] = std::min(summary_.pelvis_min[k], s.pelvis[k]);
        summary_.pelvis_max[k] = std::max(summary_.pelvis_max[k], s.pelvis[k]);
    }
    for (int i = 0; i < kNumJoints; ++i) {
        JointStats& j = summary_.joints[i];
        const double signed_e = s.des[i] - s.pos[i];
        const double e = std::abs(signed_e);
        // the least-squares k4 that would cancel the mean error, per mode (the tuner's fits)
        const double blend = i < kJointsPerLeg ? s.l_blend : s.r_blend;
        for (GainMode m : {GainMode::Low, GainMode::Middle, GainMode::High}) {
            if (!(s.k1[i] > 0)) break;
            const double x = modeWeight(m, blend) * s.des[i] / s.k1[i];
            j.k4_fit_ex[static_cast<int>(m)] += signed_e * x;
            j.k4_fit_xx[static_cast<int>(m)] += x * x;
        }
        j.max_abs_error = std::max(j.max_abs_error, e);
        j.sum_abs_error += e;
        ++j.samples;
        j.des_min = std::min(j.des_min, s.des[i]);
        j.des_max = std::max(j.des_max, s.des[i]);
        j.addRoughness(s.u[i], s.vel[i]);
    }
}

void EstimatorErrors::onTick(const TickSample& s) {
    if (!inMotion(s, settle_s_) || !s.estimate_valid) return;
    if (!summary_.estimator) summary_.estimator.emplace();
    EstimatorStats& es = *summary_.estimator;
    const Eigen::Vector3d p(s.pelvis[0], s.pelvis[1], s.pelvis[2]);
    es.sum_position2 += (s.estimate.position - p).squaredNorm();
    es.sum_velocity2 += (s.estimate.velocity - s.pelvis_vel).squaredNorm();
    es.sum_tilt2 += std::pow(tiltError(s.estimate.orientation, s.pelvisOrientation()), 2);
    ++es.samples;
}

WalkingObserver::WalkingObserver(const RobotModel& model, double settle_s, RunSummary& summary)
    : metrics_(model.feet.sole_length_m, model.feet.sole_width_m, model.contact_debounce_s),
      settle_s_(settle_s),
      summary_(summary) {
    summary_.walking = metrics_.stats();
}

void WalkingObserver::onTick(const TickSample& s) {
    if (!inMotion(s, settle_s_)) return;
    WalkingTick t;
    t.time = s.time;
    t.pelvis_x = s.pelvis[0];
    t.contact = s.contact;
    t.sole_centre = s.sole_centre;
    t.sole_yaw = s.foot_yaw;
    t.fz = {s.l_foot_fz, s.r_foot_fz};
    t.zmp_valid = s.zmp_valid;
    t.zmp = s.zmp_world;
    for (int i = 0; i < kNumJoints; ++i) t.abs_error[i] = std::abs(s.des[i] - s.pos[i]);
    metrics_.add(t);
}

void WalkingObserver::finish() { summary_.walking = metrics_.stats(); }

void ZmpTrace::onTick(const TickSample& s) {
    if (!inMotion(s, settle_s_)) return;
    t.push_back(s.time - settle_s_);
    zmp_y.push_back(s.zmp_valid ? s.zmp_y : std::numeric_limits<double>::quiet_NaN());
}

RunRecorder::RunRecorder(const Scenario& sc, const RobotModel& plant, const RecorderSetup& setup, RunSummary& summary)
    : summary_(summary),
      stop_(setup.wall_limit_s, summary),
      fall_(setup.shape.ground, sc.settle_s, summary),
      tracking_(sc.settle_s, setup.boundary_fraction, summary),
      estimator_(sc.settle_s, summary) {
    if (setup.csv || setup.table)
        csv_.emplace(setup.csv, setup.table, activeColumns(setup.shape), sc.output.log_every, summary);
    if (sc.motion.kind == MotionKind::GroundWalking) walking_.emplace(plant, sc.settle_s, summary);
    if (setup.shape.annotated) zmp_.emplace(sc.settle_s);
}

bool RunRecorder::onTick(const TickSample& s) {
    bool finite = std::isfinite(s.time);
    for (int i = 0; i < kNumJoints; ++i)
        finite = finite && std::isfinite(s.pos[i]) && std::isfinite(s.vel[i]) && std::isfinite(s.tau[i]);
    if (!finite) {
        if (csv_ && !csv_->flush()) {
            ++summary_.ticks;
            return false;
        }
        char msg[160];
        std::snprintf(msg, sizeof msg, "simulation diverged at t = %.6f s (non-finite joint state)", s.time);
        throw SimulationDiverged(msg);
    }
    // a tick that ends the run still counts, its row written
    if ((csv_ && !csv_->onTick(s)) || stop_.stopNow()) {
        ++summary_.ticks;
        return false;
    }
    if (zmp_) zmp_->onTick(s);
    const bool first = summary_.ticks++ == 0;
    const bool standing = fall_.onTick(s, first);
    if (walking_) walking_->onTick(s);
    estimator_.onTick(s);
    tracking_.onTick(s);
    return standing;
}

void RunRecorder::finish() {
    if (walking_) walking_->finish();
}

}  // namespace hydroleg
