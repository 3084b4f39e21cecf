#include "hydroleg/analysis/servo_analysis.h"

#include "hydroleg/control/zoh.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace hydroleg {

ServoBudget servoBudget(const GainRow& k, const ActuatorParams& act) {
    if (!(k.k1 > 0)) throw std::invalid_argument("servoBudget: k1 must be positive");
    const double beta = act.b + act.c * k.k3;
    if (!(beta > 0)) throw std::invalid_argument("servoBudget: b + c·k3 must be positive");
    ServoBudget s;
    s.stiffness_Nm_per_rad = act.c * k.k1 / beta;
    s.lag_s = (act.a / act.c + k.k2) / k.k1;
    s.bias = -k.k4 / k.k1;
    s.damping_Nms_per_rad = (act.a + act.c * k.k2) / beta - act.c * k.k1 / (beta * beta);
    return s;
}

JointModel stanceJointModel(const PendulumParams& body, double joint_damping, const ActuatorParams& act) {
    const double J = body.mass_kg * body.com_height_m * body.com_height_m;
    const double gravity = body.mass_kg * body.gravity_mps2 * body.com_height_m;
    JointModel m;
    m.A << 0, 1, 0, gravity / J, -joint_damping / J, 1 / J, 0, -act.a, -act.b;
    m.B << 0, 0, act.c;
    return m;
}

Eigen::VectorXcd sampledClosedLoopPoles(const JointModel& m, const GainRow& k, double period_s) {
    if (!(period_s > 0)) throw std::invalid_argument("sampledClosedLoopPoles: period must be positive");
    Eigen::Matrix3d Phi;
    Eigen::Matrix<double, 3, 1> Gamma;
    discretizeZoh<3, 1>(m.A, m.B, period_s, Phi, Gamma);
    const Eigen::RowVector3d K(k.k1, k.k2, k.k3);
    const Eigen::VectorXcd z = Eigen::ComplexEigenSolver<Eigen::Matrix3d>(Phi - Gamma * K).eigenvalues();
    Eigen::VectorXcd s(z.size());
    for (Eigen::Index i = 0; i < z.size(); ++i) s(i) = std::log(z(i)) / period_s;
    return s;
}

std::optional<double> leastK2ForDamping(const JointModel& m, GainRow k, double period_s, double zeta,
                                        double k2_max) {
    auto meets = [&](double k2) {
        k.k2 = k2;
        const Eigen::VectorXcd p = sampledClosedLoopPoles(m, k, period_s);
        for (Eigen::Index i = 0; i < p.size(); ++i)
            if (-p(i).real() < zeta * std::abs(p(i))) return false;
        return true;
    };
    double lo = std::max(k.k2, 1.0);
    if (meets(lo)) return lo;
    if (!meets(k2_max)) return std::nullopt;
    double hi = k2_max;
    while (hi / lo > 1.01) {  // to 1 %
        const double mid = std::sqrt(lo * hi);
        (meets(mid) ? hi : lo) = mid;
    }
    return hi;
}

}  // namespace hydroleg
