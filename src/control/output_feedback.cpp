#include "hydroleg/control/output_feedback.h"

#include "hydroleg/control/lqr.h"

#include <stdexcept>

namespace hydroleg {

namespace {

double spectralRadius(const Eigen::MatrixXd& M) {
    return Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace

OutputFeedbackResult solveOutputFeedbackLqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                            const Eigen::MatrixXd& C, const Eigen::MatrixXd& Q,
                                            const Eigen::MatrixXd& R, const Eigen::MatrixXd& X0,
                                            const std::vector<GainBlock>& blocks, const Eigen::MatrixXd& F0,
                                            int max_iterations, double rel_tol) {
    const Eigen::Index n = A.rows(), m = B.cols(), p = C.rows();
    if (A.cols() != n || B.rows() != n || C.cols() != n || Q.rows() != n || Q.cols() != n || R.rows() != m ||
        R.cols() != m || X0.rows() != n || X0.cols() != n || F0.rows() != m || F0.cols() != p)
        throw std::invalid_argument("solveOutputFeedbackLqr: mismatched sizes");
    for (const GainBlock& b : blocks)
        if (b.row < 0 || b.rows <= 0 || b.row + b.rows > m || b.col < 0 || b.cols <= 0 || b.col + b.cols > p)
            throw std::invalid_argument("solveOutputFeedbackLqr: a block outside F");
    // F0 outside its blocks is zeroed: the structure is the blocks
    Eigen::MatrixXd F = Eigen::MatrixXd::Zero(m, p);
    for (const GainBlock& b : blocks) F.block(b.row, b.col, b.rows, b.cols) = F0.block(b.row, b.col, b.rows, b.cols);
    auto closed = [&](const Eigen::MatrixXd& G) -> Eigen::MatrixXd { return A - B * G * C; };
    if (!(spectralRadius(closed(F)) < 1))
        throw std::invalid_argument("solveOutputFeedbackLqr: the starting gain does not stabilise the plant");
    auto cost = [&](const Eigen::MatrixXd& G, Eigen::MatrixXd& P) {
        P = solveDiscreteLyapunov(closed(G), Q + C.transpose() * G.transpose() * R * G * C);
        return (P * X0).trace();
    };
    OutputFeedbackResult out;
    Eigen::MatrixXd P;
    double J = cost(F, P);
    out.cost_start = J;
    // the free blocks' entries, column-major within each block, one after another
    std::vector<int> offset;
    int unknowns = 0;
    for (const GainBlock& b : blocks) offset.push_back(b.free ? unknowns : -1), unknowns += b.free ? b.rows * b.cols : 0;
    // the free entries as one vector x; J's gradient over them is 2·(H·F·S − G) kept to the
    // blocks, H = R + BᵀPB, S = C·L·Cᵀ, G = BᵀPA·L·Cᵀ
    auto pack = [&](const Eigen::MatrixXd& Fm) {
        Eigen::VectorXd x(unknowns);
        for (std::size_t l = 0; l < blocks.size(); ++l)
            if (blocks[l].free) {
                const Eigen::MatrixXd blk = Fm.block(blocks[l].row, blocks[l].col, blocks[l].rows, blocks[l].cols);
                x.segment(offset[l], blk.size()) = Eigen::Map<const Eigen::VectorXd>(blk.data(), blk.size());
            }
        return x;
    };
    auto unpack = [&](const Eigen::VectorXd& x) {
        Eigen::MatrixXd Fm = F;
        for (std::size_t l = 0; l < blocks.size(); ++l)
            if (blocks[l].free)
                Fm.block(blocks[l].row, blocks[l].col, blocks[l].rows, blocks[l].cols) =
                    Eigen::Map<const Eigen::MatrixXd>(x.data() + offset[l], blocks[l].rows, blocks[l].cols);
        return Fm;
    };
    // H, S, G at F (P given), and from them the gradient and the Anderson–Moore system M
    // (the stationarity condition's linear map, J's curvature with P and L held: 2·M)
    auto derivatives = [&](const Eigen::MatrixXd& Fm, const Eigen::MatrixXd& Pm, Eigen::VectorXd& grad,
                           Eigen::MatrixXd* Mm) {
        const Eigen::MatrixXd L = solveDiscreteLyapunov(closed(Fm).transpose(), X0);  // L = Acl·L·Aclᵀ + X0
        const Eigen::MatrixXd H = R + B.transpose() * Pm * B, S = C * L * C.transpose();
        const Eigen::MatrixXd G = B.transpose() * Pm * A * L * C.transpose();
        grad = pack(2 * (H * Fm * S - G));
        if (!Mm) return;
        *Mm = Eigen::MatrixXd::Zero(unknowns, unknowns);
        for (std::size_t l = 0; l < blocks.size(); ++l) {
            const GainBlock& bl = blocks[l];
            if (!bl.free) continue;
            for (std::size_t k = 0; k < blocks.size(); ++k) {
                const GainBlock& bk = blocks[k];
                if (!bk.free) continue;
                const Eigen::MatrixXd Hlk = H.block(bl.row, bk.row, bl.rows, bk.rows);
                const Eigen::MatrixXd Skl = S.block(bk.col, bl.col, bk.cols, bl.cols);
                // vec(Hlk·X·Skl) = (Sklᵀ ⊗ Hlk)·vec(X)
                for (int a = 0; a < bl.cols; ++a)
                    for (int c = 0; c < bk.cols; ++c)
                        Mm->block(offset[l] + a * bl.rows, offset[k] + c * bk.rows, bl.rows, bk.rows) = Skl(c, a) * Hlk;
            }
        }
    };
    // quasi-Newton (BFGS) from the Anderson–Moore curvature: the first step is Anderson–Moore's,
    // the updates learn what holding P and L leaves out; each step halved until J falls (Armijo)
    // with the loop stable
    int it = 0;
    if (unknowns > 0) {
        Eigen::VectorXd x = pack(F), g;
        Eigen::MatrixXd M;
        derivatives(F, P, g, &M);
        Eigen::MatrixXd Hinv = (2 * M).inverse();
        for (; it < max_iterations; ++it) {
            Eigen::VectorXd d = -Hinv * g;
            if (g.dot(d) >= 0) {  // not a descent direction: restart from the curvature here
                derivatives(F, P, g, &M);
                Hinv = (2 * M).inverse();
                d = -Hinv * g;
            }
            bool moved = false;
            double step = 1, J_new = J;
            Eigen::MatrixXd P_new, F_new;
            for (int halving = 0; halving < 40 && !moved; ++halving, step *= 0.5) {
                F_new = unpack(x + step * d);
                if (!(spectralRadius(closed(F_new)) < 1)) continue;
                J_new = cost(F_new, P_new);
                if (J_new <= J + 1e-4 * step * g.dot(d)) moved = true;
            }
            if (!moved) break;
            const Eigen::VectorXd x_new = pack(F_new);
            Eigen::VectorXd g_new;
            derivatives(F_new, P_new, g_new, nullptr);
            const Eigen::VectorXd sx = x_new - x, y = g_new - g;
            const double sy = sx.dot(y);
            if (sy > 1e-300) {
                const Eigen::VectorXd Hy = Hinv * y;
                Hinv += ((sy + y.dot(Hy)) / (sy * sy)) * sx * sx.transpose() - (Hy * sx.transpose() + sx * Hy.transpose()) / sy;
            }
            const double gain = (J - J_new) / J;
            x = x_new, g = g_new, F = F_new, P = P_new, J = J_new;
            if (gain < rel_tol) {
                ++it;
                break;
            }
        }
    }
    out.F = F;
    out.cost = J;
    out.radius = spectralRadius(closed(F));
    out.iterations = it;
    return out;
}

}  // namespace hydroleg
