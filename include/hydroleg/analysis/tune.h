// Reproducible gain refinement by simulation — the paper's section III.B recipe, automated.
//
// Start: LQR on the paper's joint model with eq. (6)'s weights gives (k1, k2, k3), k4 = 0.
// Refine: every joint group is tried over a grid of scales of those gains — k1 raised (tighter
// tracking), k2 lowered from LQR's large value (the flow term (a/c + k2)θ̇/k1 dominates the
// error), k3 scaled (torque feedback against fast torque changes; it costs stiffness under
// load) — by simulating the scenario. All groups move together in one run per grid point,
// and each group keeps the point where its own joints' worst max error is smallest (runs that
// fall or diverge are discarded). Last, k4 is fitted to the remaining steady-state error
// (e ≈ −w·Δk4·θd/k1, least squares over the ticks, w the mode's share of the leg's blend) and
// kept if a check run confirms it. Several scenarios can be tuned for at once (the middle rows
// on up-down and side-to-side), and the row can be any mode (the high rows come from switching
// trials, where the scheduler uses them). Admissible: stands, damped on the joint's own model
// (and, optionally, with the robot swaying on the joint — k2 then derived), no more vibration
// than the starting rows, a 30 % k1 margin, and optionally no wider ZMP swing.
#pragma once

#include "hydroleg/model/control_config.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/sim/scenario.h"
#include "hydroleg/run/simulation.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hydroleg {

struct TuneOptions {
    std::vector<double> k1_scales{2, 3, 4, 5.5, 7.5, 10};
    std::vector<double> k2_scales{0.5, 0.25, 0.12, 0.06, 0.03};
    std::vector<double> k3_scales{1, 0.75, 0.55, 0.4};
    /// What counts as the paper's "vibration" a candidate may not add: the valve command
    /// chattering (the default), or the joint's own velocity (JointStats::motionChatters) — a
    /// row with large k2 has a command that follows the velocity's tick-to-tick noise while the
    /// joint moves smoothly.
    enum class Vibration { Valve, Motion } vibration = Vibration::Valve;
    /// Tune only these joint groups (empty: all); the others keep their rows in every run.
    std::vector<std::string> only_groups;
    /// Optional bound on how much a candidate may widen the measured ZMP swing over the rows the
    /// tuner starts from, per scenario (0.1: 10 %). On stiff soles a row whose set point moves
    /// with the load feeds the load shift back through the scheduler (docs/gains.md,
    /// rule 1); its tracking may still look fine while the ZMP swings twice as far.
    std::optional<double> max_zmp_swing_growth;
    /// Fit k4 on these scenarios only (by name; empty: all). The others still judge every
    /// candidate — e.g. a low row fitted where a grounded leg unloads, checked in the air too.
    std::vector<std::string> k4_from;
    double duration_s = 0;  ///< simulated time per trial run, 0: each scenario's own [s]
    std::optional<GainMode> mode;  ///< row to refine; default the first scenario's fixed_mode
    /// Scale the row's current gains instead of the LQR design (k4 scales with k1): a second,
    /// local refinement of a row that already stands, as the paper refined by hand.
    bool around_current = false;
    /// Optional tracking target (worst max and mean over the tuned groups' joints) [rad]: when
    /// set, the least k1 that meets it is chosen rather than the least error — more margin, and
    /// the paper's own stopping rule.
    std::optional<double> target_max_rad, target_mean_rad;
    /// Least damping ratio a row may give its joint's own linear model (ownJointModel): the
    /// paper's "k2 against vibration", made a number. Low k2 tracks tighter but leaves the
    /// oil-column resonance (√(a/I), ≈ 5 Hz at the hip) ringing.
    double min_damping_ratio = 0.025;
    /// Optional floor on the damping ratio of the robot swaying on the joint (stanceJointModel,
    /// sampled at the first scenario's controller rate; `hydroleg gains`): for the rows a stance
    /// leg uses, whose joints carry the body rather than their own link.
    std::optional<double> min_stance_damping;
    int threads = 2;
    bool progress = true;
};

struct GroupTuneResult {
    GainRow lqr;      ///< the LQR design (k4 = 0)
    GainRow base;     ///< what the grid scales: the LQR design, or the current row
    GainRow chosen;   ///< after refinement
    double k1_scale = 1, k2_scale = 1, k3_scale = 1;
    double worst_max_error = 0, worst_mean_error = 0;  ///< of the check run [rad]
    double damping_ratio = 0;  ///< least damping ratio of the chosen row on the joint's own model
    bool exercised = false;    ///< false: the scenarios never move this group; its row is kept
};

struct TuneResult {
    GainMode mode = GainMode::Low;
    std::map<std::string, GroupTuneResult> groups;
    int runs = 0;              ///< runs started (an interrupted tuning counts its last batch)
    bool interrupted = false;  ///< a signal stopped it: the rows are the last pass's, not a result
    int interrupt_signal = 0;
};

/// Refines one row (opts.mode) of every joint group that the scenarios exercise; a group's score
/// is its worst error over all the scenarios, and a point must stand in every one of them.
TuneResult tuneGains(const std::vector<Scenario>& scenarios, const ModelFile& model,
                     const TuneOptions& opts);

/// Least-squares change of `mode`'s k4 for `group` (both legs) that cancels the runs' remaining
/// steady-state error, each tick weighted by that mode's share of the leg's blend — so a switching
/// trial corrects the high row only where the high row acted (JointStats::k4_fit_ex).
double k4Correction(const std::vector<RunSummary>& runs, const std::string& group, GainMode mode);

/// Rewrites, in the model YAML text, each group's row for `mode` and its `source:` line,
/// leaving every other line (comments included) as it was.
void writeGainRows(const std::string& model_file, GainMode mode,
                   const std::map<std::string, GainRow>& rows, const std::string& source);

}  // namespace hydroleg
