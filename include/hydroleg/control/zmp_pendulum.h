// ZMP control in double support (paper IV.D), as pure functions on Eigen types.
//
// The robot, seen in the lateral plane, is a single inverted pendulum on a flexible joint: a
// mass m at height h over the ankle line, leaning by φ, held by a torsional spring K and damper
// c towards the lean the legs command, φ_c = α·y_p / h, where y_p is the pelvis's lateral
// offset (the control input's integral: the controller commands the pelvis velocity v = ẏ_p)
// and α the share of the robot's mass that moves with the pelvis. With small angles,
//     m h² φ̈ = m g h φ − K (φ − φ_c) − c (φ̇ − φ̇_c),
// and the ground reaction's centre of pressure — the ZMP — sits at
//     p = [K (φ − φ_c) + c (φ̇ − φ̇_c)] / (m g)        (= y − (h/g)·ÿ of the point mass),
// which moves *against* a pelvis shift first: the model is non-minimum-phase (Fig. 10's initial
// opposite swing). At rest p = α·y_p·K / (K − m g h).
//
// State x = [φ, φ̇, y_p], input v, output p = C x + D v. The ZMP controller adds the integral of
// the ZMP error (zero steady-state error to a step), is designed by LQR or by pole placement,
// and reads the lean from a full-state observer fed by the measured ZMP.
#pragma once

#include "hydroleg/model/pendulum_params.h"

#include <Eigen/Dense>

#include <complex>
#include <vector>

namespace hydroleg {

struct PendulumModel {
    Eigen::Matrix3d A;
    Eigen::Vector3d B;
    Eigen::RowVector3d C;
    double D = 0;
};

/// The linear model above; throws if K ≤ m g h (the pendulum would fall with the legs locked).
PendulumModel pendulumModel(const PendulumParams& p);

/// Closed form of the model at rest with the pelvis at y_p: the ZMP α·y_p·K/(K − m g h).
double staticZmp(const PendulumParams& p, double pelvis_y);

/// ZMP response of the model, from rest, to a sampled pelvis trajectory y_p(t_k) (linear
/// between samples, so v is piecewise constant); exact discretization per interval.
std::vector<double> simulateZmp(const PendulumParams& p, const std::vector<double>& t,
                                const std::vector<double>& pelvis_y);

struct PendulumFit {
    PendulumParams params;
    double rms_error_m = 0;  ///< of the fitted model against the data
};

/// Fits K, c and α to a measured ZMP response p(t) to a pelvis trajectory y_p(t) (e.g. a small
/// step from rest), m and h given: α by linear least squares at each (K, c), K and c by a
/// refined grid search in log space.
PendulumFit fitPendulum(const PendulumParams& known, const std::vector<double>& t,
                        const std::vector<double>& pelvis_y, const std::vector<double>& zmp);

/// Single-input state feedback u = −K x placing the eigenvalues of A − B K at `poles`
/// (Ackermann's formula; complex poles in conjugate pairs). Throws if (A, B) is uncontrollable.
Eigen::RowVectorXd placePoles(const Eigen::MatrixXd& A, const Eigen::VectorXd& B,
                              const std::vector<std::complex<double>>& poles);

/// Observer gain L placing the eigenvalues of A − L C (the dual of placePoles).
Eigen::VectorXd observerGain(const Eigen::MatrixXd& A, const Eigen::RowVectorXd& C,
                             const std::vector<std::complex<double>>& poles);

struct ZmpControllerDesign {
    enum class Method { Lqr, PolePlacement } method = Method::Lqr;
    // LQR on the augmented state [φ, φ̇, y_p, ∫(p − p_ref)]: weights on the ZMP (through C),
    // the pelvis offset, the integral, and the pelvis velocity (R).
    double q_zmp = 1e3, q_pelvis = 1.0, q_integral = 3e4, r_velocity = 100.0;
    double q_lean_rate = 0;  ///< on the lean rate φ̇: damps the lean mode
    std::vector<std::complex<double>> poles;          ///< PolePlacement: 4 poles
    std::vector<std::complex<double>> observer_poles; ///< empty: real, 3× the fastest controller pole (≤ 0.3/dt)
};

/// The discrete ZMP controller run at each control tick: observer of [φ, φ̇] from the measured
/// ZMP, the integral of the ZMP error, and v = −K [φ̂, φ̂̇, y_p, z]; y_p integrates v exactly.
class ZmpController {
public:
    ZmpController(const PendulumParams& plant, const ZmpControllerDesign& design, double dt_s);

    /// One tick: the ZMP measured now (in the ZMP frame) and the reference; returns the pelvis
    /// offset to command until the next tick.
    double update(double zmp_measured, double zmp_reference);

    double pelvisOffset() const { return y_p_; }
    double pelvisVelocity() const { return v_; }
    Eigen::Vector2d estimate() const { return xhat_; }  ///< [φ̂, φ̂̇]
    double integral() const { return z_; }

    const Eigen::RowVector4d& gain() const { return K_; }
    Eigen::VectorXcd closedLoopPoles() const;  ///< of the continuous augmented design
    Eigen::VectorXcd observerPoles() const;     ///< of the continuous observer

private:
    PendulumModel m_;
    Eigen::Matrix4d Aa_;
    Eigen::Vector4d Ba_;
    Eigen::RowVector4d K_;
    Eigen::Vector2d L_;
    Eigen::Matrix2d A2_, Ad2_;         ///< lean dynamics; the observer's per-tick transition
    Eigen::Matrix<double, 2, 4> Gd_;   ///< the observer's per-tick inputs [y_p, v, v_prev, p]
    double dt_;
    Eigen::Vector2d xhat_ = Eigen::Vector2d::Zero();
    double y_p_ = 0, v_ = 0, z_ = 0;
};

}  // namespace hydroleg
