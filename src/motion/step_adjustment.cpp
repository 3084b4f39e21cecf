#include "hydroleg/motion/step_adjustment.h"

#include <cmath>
#include <stdexcept>

namespace hydroleg {

StepAdjustment adjustStep(const StepAdjustmentInput& in) {
    const StepAdjustmentWeights& w = in.weights;
    if (!(in.omega > 0)) throw std::invalid_argument("adjustStep: omega must be > 0");
    if (!(w.step > 0 && w.timing > 0 && w.offset > 0)) throw std::invalid_argument("adjustStep: weights must be > 0");
    if (!(in.step_lo.array() <= in.step_hi.array()).all()) throw std::invalid_argument("adjustStep: the step box is empty");
    if (!(0 <= in.remaining_min_s && in.remaining_min_s <= in.remaining_max_s))
        throw std::invalid_argument("adjustStep: the timing bounds are empty");
    // v = (u_x, u_y, τ, b_x, b_y)
    const double tau_nom = std::exp(in.omega * in.remaining_nominal_s);
    QpProblem p;
    p.H = Eigen::MatrixXd::Zero(5, 5);
    p.H.diagonal() << 2 * w.step, 2 * w.step, 2 * w.timing, 2 * w.offset, 2 * w.offset;
    p.g.resize(5);
    p.g << -2 * w.step * in.step_nominal, -2 * w.timing * tau_nom, -2 * w.offset * in.offset_nominal;
    const Eigen::Vector2d d = in.dcm - in.stance;
    p.A_eq = Eigen::MatrixXd::Zero(2, 5);
    p.A_eq(0, 0) = p.A_eq(1, 1) = 1;
    p.A_eq(0, 3) = p.A_eq(1, 4) = 1;
    p.A_eq(0, 2) = -d.x();
    p.A_eq(1, 2) = -d.y();
    p.b_eq = in.stance;
    p.A_in = Eigen::MatrixXd::Zero(6, 5);
    p.b_in.resize(6);
    for (int k = 0; k < 3; ++k) {  // lo ≤ v_k ≤ hi for u_x, u_y, τ
        p.A_in(2 * k, k) = 1;
        p.A_in(2 * k + 1, k) = -1;
    }
    p.b_in << in.step_lo.x(), -in.step_hi.x(), in.step_lo.y(), -in.step_hi.y(), std::exp(in.omega * in.remaining_min_s),
        -std::exp(in.omega * in.remaining_max_s);
    const QpResult r = solveQp(p);
    StepAdjustment out;
    out.status = r.status;
    out.step = r.x.head<2>();
    out.remaining_s = std::log(r.x[2]) / in.omega;
    out.offset = r.x.tail<2>();
    out.cost = r.cost + w.step * in.step_nominal.squaredNorm() + w.timing * tau_nom * tau_nom +
               w.offset * in.offset_nominal.squaredNorm();  // the QP's constant, so cost is the objective above
    return out;
}

Eigen::Vector2d nominalDcmOffset(double step_length_m, double step_width_m, double step_s, double omega, bool next_left) {
    const double e = std::exp(omega * step_s);
    return {step_length_m / (e - 1), (next_left ? -1 : 1) * step_width_m / (1 + e)};
}

}  // namespace hydroleg
