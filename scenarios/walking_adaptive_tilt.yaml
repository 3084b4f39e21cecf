# walking_adaptive.yaml with its swinging legs undoing the estimator's pelvis roll and pitch
# (swing_tilt_share: 1), the step timing freer to move (timing_weight 0.3 against 10) and the
# stabilizer's mass-centre term on (0.15 per metre, 2 s): pushed at mid single support it survives
# 55.6 / 48.1 / 51.2 / 17.2 N·s forward / toward the swing side / back / toward the stance side
# against walking_adaptive's 55.0 / 38.1 / 44.4 / 20.6 (each probe run to the walk's end), and its
# 20 N·s stance-side twin falls (docs/robustness.md, tests/published.yaml's studies).
name: walking_adaptive_tilt
model: ../models/hydroleg_humanoid.yaml
duration_s: 15.5
settle_s: 1.5
support: ground
motion:
  type: ground_walking
  footsteps: adaptive          # step position and timing from the believed DCM, sensed touchdowns (docs/walking.md)
  adaptive:
    swing_tilt_share: 1        # the swing leg undoes the believed pelvis tilt (docs/walking.md)
    timing_weight: 0.3         # with the mass-centre term below; 0.1 without it (docs/robustness.md)
  steps: 10
  step_length_m: 0.25
  step_period_s: 1.0
  double_support_fraction: 0.2
  foot_lift_m: 0.04
  leg_height_m: 0.70
  stabilizer_gain: -0.4        # pelvis shift per metre of ZMP error, low-passed (docs/walking.md)
  stabilizer_time_s: 0.5       # with the feed-forward; 0.2 s (walking_ground_eq5.yaml) leaves 0.0067 / 0.0029 rad in stance
  stabilizer_com_gain: 0.15    # the believed mass centre pulled onto the preview plan: the swing side's
  stabilizer_com_time_s: 2.0   #   caught push no longer sways back past the stance sole (docs/robustness.md)
controller:
  rate_hz: 1000
  gain_switching: true
  fixed_mode: middle
  feedforward: true            # eq. (5) plus the plan's inverse dynamics and rates, in place of k4 (docs/walking.md)
  scheduler_filter_s: 0.02     # without it the final double support rings at ~25 Hz, ±18 mm (docs/walking.md)
integrator:
  type: heun                   # two evaluations a 1 ms step, hydroleg's stepper (docs/performance.md: within 0.6 % of RK-Merson 1e-6)
  accuracy: 1.0e-2
output:
  log_every: 1
  render:
    enabled: true
    fps: 30
    width: 640
    height: 480
    camera: {azimuth_deg: -60, elevation_deg: 12, distance_m: 3.2}
