# hydroleg humanoid: everything about the robot except its kinematic tree and inertias, which
# are in the URDF below. Units: SI, angles in rad, valve commands in D/A units.
# Sources: the paper (Kim, Atkeson, Hodgins, Bentivegna, Cho), section and equation named per key.
urdf: hydroleg_humanoid.urdf
paper_results: paper_results.yaml   # the paper's Tables III/IV, for comparison

gravity_mps2: 9.81
joint_damping_Nms_per_rad: 4.45   # c of the paper's mass-damper model, III.A eq. (2)
joint_limit_stop:                 # range limits come from the URDF <limit>; the stop is a stiff
  stiffness_Nm_per_rad: 20000.0   # spring with Hunt–Crossley damping (Simbody MobilityLinearStop)
  dissipation_s_per_rad: 1.0

valve_limit: 32000                # servo-valve command range ±32000 D/A units, III.A
moment_arm:                       # C(θ) = c0 + c1·θ in τ̇ = −C²aθ̇ − bτ + Cc·u (the paper's
  c0: 1.0                         # future-work form); c0 = 1, c1 = 0 is the paper's constant arm
  c1_per_rad: 0.0

actuator_classes:                 # τ̇ = −a·θ̇ − b·τ + c·u, III.A eq. (3)-(4)
  ankle: {a: 3078.9, b: 4.43, c: 1.44}
  other: {a: 4441.3, b: 14.14, c: 1.97}

paper_joint_models:               # x = [θ, θ̇, τ], ẋ = A x + B u, III.A eq. (1), (4)
  hip_pitch_roll:
    A: [[0, 1, 0], [-14.2, -0.98, 0.22], [0, -4441.3, -14.14]]
    B: [0, 0, 1.97]
  hip_yaw:
    A: [[0, 1, 0], [0, -31.44, 7.06], [0, -4441.3, -14.14]]
    B: [0, 0, 1.97]
  knee_pitch:
    A: [[0, 1, 0], [-45.42, -13.833, 3.11], [0, -4441.3, -14.14]]
    B: [0, 0, 1.97]
  ankle_pitch_roll:
    A: [[0, 1, 0], [-98.1, -218.65, 49.14], [0, -3078.9, -4.43]]
    B: [0, 0, 1.44]
  ankle_yaw:
    A: [[0, 1, 0], [0, -64.54, 14.5], [0, -3078.9, -4.43]]
    B: [0, 0, 1.44]

lqr:                              # III.B eq. (6): the low-gain mode's starting point
  Q_diag: [1.0e10, 1.0e6, 1.0e4]
  R: 0.1

feet:                             # Table I foot size; the ankle height is ours (see the URDF)
  sole_length_m: 0.30
  sole_width_m: 0.10
  ankle_height_m: 0.10
  sole_center_x_m: 0.05
  contact_points_x: 4             # contact points on a 4 x 2 grid over the sole, corners included
  contact_points_y: 2
  sensor_height_m: 0.03           # 6-axis sole sensor origin, above the sole centre

# Ground contact (support: ground), per contact point; see include/hydroleg/contact/ground_contact.h.
# Stiff sole: with 8 points at y = ±0.05 m one foot's roll stiffness is 8·k·0.05² = 4000 N·m/rad,
# six times m·g·h ≈ 640 N·m/rad of the 80 kg robot at 0.82 m — the design brief measured that a
# sole below m·g·h falls in the side-to-side trial whatever the gains. Static sinkage on one foot
# is m·g/(8k) ≈ 0.5 mm.
contact:
  stiffness_N_per_m: 2.0e5        # storage stiffness at reference_frequency_hz
  loss_factor: 0.3               # rubber sole pad (Zener, contact/sole_pad.h); models/README.md
  reference_frequency_hz: 2.0
  relaxation_time_s: 0.05
  dissipation_s_per_m: 2.0        # Hunt–Crossley: ~ restitution 0.9 at 0.05 m/s touch-down
  friction_coefficient: 0.8
  tangential_stiffness_N_per_m: 1.0e5   # stick spring per point (no creep under sideways load)
  tangential_damping_Ns_per_m: 300.0
  anchor_update_hz: 1000.0        # the stick anchors move at this rate, whatever controller.rate_hz (1 ms, as every trial's tick)
  min_zmp_load_N: 20.0            # below this total sole load there is no ZMP
  touchdown_N: 60.0               # a sole lands when its vertical force rises through this (7.5 % of m·g)
  liftoff_N: 20.0                 # and lifts off when it falls through this (the hysteresis between)
  debounce_s: 0.2                 # a lift shorter than this is a bounce, not a step: the four shipped walks'
                                  # lifts are 3-180 ms (landing bounces, an early last touchdown) or 604-1205 ms
                                  # (swings); docs/walking.md, "Touchdowns and bounces"

# The paper's Table II: gains of the right knee pitch joint (mirrored to the left), its result for
# its robot. Kept verbatim as the reference; scenarios/in_air_walking_paper_gains.yaml runs them.
paper_table_ii_knee_gains:
  low:    [540840.897, 1882.937, 443.566, -5408.409]
  middle: [811261.346, 1882.937, 221.783, -8112.614]
  high:   [1622522.69, 1882.937, 177.4264, -16225.227]

# Gain table of our robot, per joint group (both legs), rows [k1, k2, k3, k4] of eq. (5):
# u = k1 (θd − θ) − k2 θ̇ − k3 τ + k4 θd. Each row says where it came from. The low rows are
# written by `hydroleg tune scenarios/in_air_walking.yaml --write` (III.B automated: LQR start,
# simulation-refined scales, k4 fit, a gain-margin and a damping floor; see include/hydroleg/analysis/tune.h).
joint_groups:
  hip_yaw:
    actuator: other
    paper_model: hip_yaw
    gains:
      low:    [1.73925e+06, 195.602, 344.131, -8527.49]
      middle: [1.73925e+06, 195.602, 344.131, -8527.49]
      high:   [1.73925e+06, 195.602, 344.131, -8527.49]
      source:
        low: "hydroleg tune scenarios/in_air_walking.yaml --write: LQR (eq. 6) on the paper model, k1/k2/k3 scaled by simulation, k4 fitted (see tune.h); LQR [316228, 3260.04, 344.131] x [5.5, 0.06, 1]"
        middle: "the low row: up-down does not move this joint, so it cannot tune it"
        high: "hand-set: the middle row; not yet refined (tune --around-current on side_to_side_switching found no point with a 30% k1 margin)"
  hip_roll:
    actuator: other
    paper_model: hip_pitch_roll
    gains:
      low:    [1.62734e+06, 1573.38, 318.258, 5771.34]
      middle: [1.62734e+06, 1573.38, 318.258, 5771.34]
      high:   [1.18352e+07, 41044.8, 318.258, -241211]
      source:
        low: "hydroleg tune scenarios/in_air_walking.yaml --write: LQR (eq. 6) on the paper model, k1/k2/k3 scaled by simulation, k4 fitted (see tune.h); LQR [295881, 26223, 318.258] x [5.5, 0.06, 1]"
        middle: "the low row: up-down does not move this joint, so it cannot tune it"
        high: "hydroleg tune scenarios/side_to_side_switching.yaml scenarios/side_to_side_switching_fast.yaml --mode high --min-stance-damping 0.030 --groups hip_roll --k1-scales 20 30 40 --k3-scales 1 --vibration motion --write: LQR (eq. 6) k1 295881 x 40, k3 318.258 x 1 by simulation; k2 1 x the least giving the robot's sway on the joint zeta 0.03; k4 fitted (tune.h)"
  hip_pitch:
    actuator: other
    paper_model: hip_pitch_roll
    gains:
      low:    [1.62734e+06, 1573.38, 318.258, 10545.5]
      middle: [591761, 786.69, 127.303, -88.661]
      high:   [2.21911e+06, 3146.76, 318.258, -126.198]
      source:
        low: "hydroleg tune scenarios/in_air_walking.yaml --write: LQR (eq. 6) on the paper model, k1/k2/k3 scaled by simulation, k4 fitted (see tune.h); LQR [295881, 26223, 318.258] x [5.5, 0.06, 1]"
        middle: "hydroleg tune scenarios/up_down.yaml --target-max 0.0069 --target-mean 0.0036 --write: LQR (eq. 6) [295881, 26223, 318.258] x [2, 0.03, 0.4] by simulation, k4 fitted (tune.h)"
        high: "hydroleg tune scenarios/side_to_side_switching.yaml scenarios/side_to_side_switching_fast.yaml scenarios/side_to_side_switching_slow.yaml --mode high --around-current --groups hip_pitch ankle_pitch --k1-scales 1 1.5 2 --k2-scales 1 --k3-scales 1 --vibration motion --max-zmp-growth 0.1 --write: previous row [2.21911e+06, 3146.76, 318.258] x [1, 1, 1] by simulation, k4 fitted (tune.h)"
  knee_pitch:
    actuator: other
    paper_model: knee_pitch
    gains:
      low:    [2.5e+06, 900, 335.787, -3000]
      middle: [3.5e+06, 15000, 200, -10230]
      high:   [3.5e+06, 15000, 200, -10230]
      source:
        low: "hand-set from the in-air tune's row [1.71189e+06, 166.974, 335.787, 2078.93] (hydroleg tune scenarios/in_air_walking.yaml --write) by the double-support leg-length rule (README, On the ground): k4 = (b/c + k3)·τ/θd at a grounded unloaded leg's load (τ ≈ -7 N·m, θd ≈ 0.8 rad), so a leg that unloads into this row does not shorten; k1 raised 46% so the in-air gait still meets Table III, k2 to 900 so the joint's own model keeps zeta 0.028 (hydroleg gains)"
        middle: "hand-set by the same rule: stiff against load (c·k1/(b + c·k3) = 16900 N·m/rad, 1.9x the tuned row [3.11253e+06, 2782.89, 335.787, -17291.5]) so a loaded leg sags little more than an unloaded one; k2 raised until the robot swaying on the knee is damped (hydroleg gains: stance zeta 0.026); k4 zero at the double-support load (τ ≈ -40 N·m)"
        high: "the middle row (the rule: a leg taking the load must not lengthen against its middle row)"
  ankle_yaw:
    actuator: ankle
    paper_model: ankle_yaw
    gains:
      low:    [1.73925e+06, 63.0178, 374.168, 0]
      middle: [1.73925e+06, 63.0178, 374.168, 0]
      high:   [1.73925e+06, 63.0178, 374.168, 0]
      source:
        low: "hydroleg tune scenarios/in_air_walking.yaml --write: LQR (eq. 6) on the paper model, k1/k2/k3 scaled by simulation, k4 fitted (see tune.h); LQR [316228, 2100.59, 374.168] x [5.5, 0.03, 1]"
        middle: "the low row: up-down does not move this joint, so it cannot tune it"
        high: "hand-set: the middle row; not yet refined (tune --around-current on side_to_side_switching found no point with a 30% k1 margin)"
  ankle_pitch:
    actuator: ankle
    paper_model: ankle_pitch_roll
    gains:
      low:    [1.73481e+06, 28.0534, 401.684, 0]
      middle: [946261, 112.214, 160.674, -5829.17]
      high:   [3.1542e+06, 467.557, 401.684, -14131.7]
      source:
        low: "hydroleg tune scenarios/in_air_walking.yaml --write: LQR (eq. 6) on the paper model, k1/k2/k3 scaled by simulation, k4 fitted (see tune.h); LQR [315420, 935.114, 401.684] x [5.5, 0.03, 1]"
        middle: "hydroleg tune scenarios/up_down.yaml --target-max 0.0069 --target-mean 0.0036 --write: LQR (eq. 6) [315420, 935.114, 401.684] x [3, 0.12, 0.4] by simulation, k4 fitted (tune.h)"
        high: "hydroleg tune scenarios/side_to_side_switching.yaml scenarios/side_to_side_switching_fast.yaml scenarios/side_to_side_switching_slow.yaml --mode high --around-current --groups hip_pitch ankle_pitch --k1-scales 1 1.5 2 --k2-scales 1 --k3-scales 1 --vibration motion --max-zmp-growth 0.1 --write: previous row [3.1542e+06, 467.557, 401.684] x [1, 1, 1] by simulation, k4 fitted (tune.h)"
  ankle_roll:
    actuator: ankle
    paper_model: ankle_pitch_roll
    gains:
      low:    [1.73481e+06, 28.0534, 401.684, 857.521]
      middle: [1.73481e+06, 28.0534, 401.684, 857.521]
      high:   [2.60222e+06, 28.0534, 401.684, 1286.28]
      source:
        low: "hydroleg tune scenarios/in_air_walking.yaml --write: LQR (eq. 6) on the paper model, k1/k2/k3 scaled by simulation, k4 fitted (see tune.h); LQR [315420, 935.114, 401.684] x [5.5, 0.03, 1]"
        middle: "the low row: up-down does not move this joint, so it cannot tune it"
        high: "hydroleg tune scenarios/side_to_side_switching.yaml scenarios/side_to_side_switching_fast.yaml scenarios/side_to_side_switching_slow.yaml --mode high --around-current --groups ankle_roll --k1-scales 0.5 0.75 1 --k2-scales 1 --k3-scales 1 --vibration motion --max-zmp-growth 0.1 --write: previous row [3.46962e+06, 28.0534, 401.684] x [0.75, 1, 1] by simulation, k4 fitted (tune.h)"

# The lateral inverted pendulum of the ZMP controller (IV.D): mass, mass-centre height,
# the flexible joint's spring and damper, and the share of the mass moving with the pelvis.
zmp_pendulum:
  mass_kg: 80
  com_height_m: 0.790803
  stiffness_Nm_per_rad: 19833.6
  damping_Nms_per_rad: 156.221
  pelvis_share: 0.928248
  source: "hydroleg zmp-identify scenarios/zmp_identify.yaml --write: fit rms 0.00556 m, lean mode 3.119 Hz, damping ratio 0.080"

# Each controller's own settings, read by the controller of that name when it is built
# (control/controller_registry.h).
controllers:
  # controller.type pid, the classic hydraulic servo baseline (control/pid_controller.h):
  # u = kp·e + ki·∫e − kd·θ̇ on each joint's angle, no torque feedback, one row per joint group.
  pid:
    source: "designPid(A, B, zeta_min 0.1, max_bandwidth 100 rad/s) on each group's paper_joint_models entry (control/pid_controller.h): the largest loop bandwidth w_c (kp = w_c·a/c, ki = kp·w_c/5, kd in {0, 0.5, 1, 2, 4}·a/c) keeping every closed-loop pole at least 0.1 damped; tests/control/test_pid_controller.cpp checks these rows against it"
    groups:
      hip_yaw:     {kp: 22869.9, ki: 46399.6, kd: 0}         # w_c 10.1 rad/s
      hip_roll:    {kp: 28435.8, ki: 71732.8, kd: 4508.93}   # w_c 12.6 rad/s
      hip_pitch:   {kp: 28435.8, ki: 71732.8, kd: 4508.93}   # w_c 12.6 rad/s
      knee_pitch:  {kp: 9760.15, ki: 8450.83, kd: 0}         # w_c 4.3 rad/s
      ankle_yaw:   {kp: 56112.7, ki: 294523, kd: 0}          # w_c 26.2 rad/s
      ankle_pitch: {kp: 211482, ki: 4.18353e+06, kd: 0}      # w_c 98.9 rad/s (the 100 rad/s cap)
      ankle_roll:  {kp: 211482, ki: 4.18353e+06, kd: 0}      # w_c 98.9 rad/s (the 100 rad/s cap)
