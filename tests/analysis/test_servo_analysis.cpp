// The servo's quasi-static budget and the sampled stance loop, against closed forms.
#include "hydroleg/analysis/joint_report.h"
#include "hydroleg/analysis/servo_analysis.h"
#include "hydroleg/io/yaml_check.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <cmath>
#include <string>

using namespace hydroleg;

namespace {
const ActuatorParams kOther{4441.3, 14.14, 1.97};          // the non-ankle actuator (models/hydroleg_humanoid.yaml)
const GainRow kKneeMiddle{811261.346, 1882.937, 221.783, -8112.614};  // Table II, middle
const PendulumParams kBody{80, 0.79, 0, 0, 1, 9.81};

/// The slow (sway) mode: the pole pair with the smallest magnitude.
std::complex<double> slowPole(const Eigen::VectorXcd& p) {
    Eigen::Index best = 0;
    for (Eigen::Index i = 1; i < p.size(); ++i)
        if (std::abs(p(i)) < std::abs(p(best))) best = i;
    return p(best);
}
double zetaOf(std::complex<double> p) { return -p.real() / std::abs(p); }
}  // namespace

TEST_CASE("servo budget of Table II's middle knee row, hand-worked") {
    const ServoBudget s = servoBudget(kKneeMiddle, kOther);
    const double beta = 14.14 + 1.97 * 221.783;  // 451.05251
    CHECK(s.stiffness_Nm_per_rad == doctest::Approx(1.97 * 811261.346 / beta));  // 3543.3
    CHECK_REL(s.stiffness_Nm_per_rad, 3543.3, 1e-4);
    CHECK(s.lag_s == doctest::Approx((4441.3 / 1.97 + 1882.937) / 811261.346).scale(0));
    CHECK(s.bias == doctest::Approx(0.01).scale(0));  // the paper's k4 = −k1/100
    CHECK(s.damping_Nms_per_rad ==
          doctest::Approx((4441.3 + 1.97 * 1882.937) / beta - 1.97 * 811261.346 / (beta * beta)).scale(0));
    CHECK_THROWS_AS(servoBudget({0, 1, 1, 0}, kOther), std::invalid_argument);
}

TEST_CASE("the budget's static error is the hold's: e = τ/K + bias·θd") {
    // At rest (θ̇ = τ̇ = 0) the actuator needs u = b·τ/c; eq. (5) then fixes e for a given load.
    const ServoBudget s = servoBudget(kKneeMiddle, kOther);
    const double thd = 0.8, e = 0.004;
    const double u = kKneeMiddle.k1 * e + kKneeMiddle.k4 * thd;  // k3·τ moved to the left side:
    const double tau = u / (kOther.b / kOther.c + kKneeMiddle.k3);  // u_total = b·τ/c
    CHECK_REL(e, tau / s.stiffness_Nm_per_rad + s.bias * thd, 1e-12);
}

TEST_CASE("a heavy load sways with the servo's low-frequency damping") {
    // J = m·h² ≫ the link: the sway is slow against β = b + c·k3, so Z(jω) ≈ K + jω·D and the
    // mode's damping ratio is (D + c_j) / (2·√((K − m·g·h)·J)).
    const double cj = 4.45;
    const JointModel m = stanceJointModel(kBody, cj, kOther);
    for (const GainRow& k : {kKneeMiddle, GainRow{3.11e6, 2783, 335.8, 0}, GainRow{1.6e6, 15000, 150, 0}}) {
        const ServoBudget s = servoBudget(k, kOther);
        const double J = 80 * 0.79 * 0.79, mgh = 80 * 9.81 * 0.79;
        const double predicted = (s.damping_Nms_per_rad + cj) / (2 * std::sqrt((s.stiffness_Nm_per_rad - mgh) * J));
        CAPTURE(k.k1);
        CHECK_REL(zetaOf(slowPole(closedLoopPoles(m, k))), predicted, 5e-3);  // observed 0.06 %
    }
}

TEST_CASE("sampled poles: no gains give the plant's own eigenvalues, a fast clock the continuous loop") {
    const JointModel m = stanceJointModel(kBody, 4.45, kOther);
    const Eigen::VectorXcd open = closedLoopPoles(m, {0, 0, 0, 0});
    const Eigen::VectorXcd sampled_open = sampledClosedLoopPoles(m, {0, 0, 0, 0}, 1e-3);
    for (Eigen::Index i = 0; i < open.size(); ++i) {
        double nearest = 1e300;
        for (Eigen::Index j = 0; j < sampled_open.size(); ++j)
            nearest = std::min(nearest, std::abs(open(i) - sampled_open(j)));
        CHECK(nearest < 1e-9 * std::max(1.0, std::abs(open(i))));
    }
    const std::complex<double> cont = slowPole(closedLoopPoles(m, kKneeMiddle));
    const std::complex<double> fast = slowPole(sampledClosedLoopPoles(m, kKneeMiddle, 1e-6));
    CHECK(std::abs(fast - cont) < 1e-3 * std::abs(cont));
    CHECK_THROWS_AS(sampledClosedLoopPoles(m, kKneeMiddle, 0), std::invalid_argument);
}

TEST_CASE("hydroleg gains: every row of the model, the sway where the closed form puts it") {
    const ModelFile model = loadModelFile(std::string(HYDROLEG_SOURCE_DIR) + "/models/hydroleg_humanoid.yaml");
    const nlohmann::json j = gainsJson(model, 1000);
    REQUIRE(j.contains("paper_table_ii_knee"));
    const PendulumParams& body = *model.robot.zmp_pendulum;
    const double J = body.mass_kg * body.com_height_m * body.com_height_m;
    const double mgh = body.mass_kg * body.gravity_mps2 * body.com_height_m;
    for (const auto& [group, cfg] : model.control.groups)
        for (const char* mode : {"low", "middle", "high"}) {
            CAPTURE(group);
            CAPTURE(mode);
            const auto& r = j.at(group).at(mode);
            CHECK(r["k"][0].get<double>() == cfg.table.row(parseGainMode(mode)).k1);
            // A heavy, slow load: ω² = (K − m·g·h)/J, to the percent (the ζ's are small).
            const double K = r["stiffness_Nm_per_rad"].get<double>();
            CHECK_REL(r["stance_sway_hz"].get<double>(), std::sqrt((K - mgh) / J) / (2 * M_PI), 5e-3);  // observed 0.10 %
        }
    ModelFile bare = model;
    bare.robot.zmp_pendulum.reset();
    CHECK_THROWS_AS(gainsJson(bare, 1000), InputError);
}

TEST_CASE("the least damping k2 meets the floor, and 2 % less does not") {
    const JointModel m = stanceJointModel(kBody, 4.45, ActuatorParams{3078.9, 4.43, 1.44});  // ankle
    const GainRow row{3.47e6, 28, 401.7, 0};  // a stiff ankle row: its stance sway is undamped
    auto zeta = [&](double k2) {
        GainRow r = row;
        r.k2 = k2;
        return minDampingRatio(sampledClosedLoopPoles(m, r, 1e-3));
    };
    REQUIRE(zeta(row.k2) < 0.02);
    const auto k2 = leastK2ForDamping(m, row, 1e-3, 0.02);
    REQUIRE(k2);
    CHECK(zeta(*k2) >= 0.02);
    CHECK(zeta(0.98 * *k2) < 0.02);
    CHECK(*leastK2ForDamping(m, row, 1e-3, -1.0) == row.k2);  // already met: k2 unchanged
    CHECK_FALSE(leastK2ForDamping(m, row, 1e-3, 0.99, 1e4));  // out of reach
}
