# The adaptive twin of scenarios/robustness/walk_push_backward.yaml: the same walk and disturbance with
# motion.footsteps: adaptive (docs/walking.md, docs/robustness.md). Its header follows.
# The shipped walk pushed backward at mid single support: 36 N·s (−x) on the pelvis origin over
# 0.1 s at 5.94 s, the middle of the right leg's stance: past the fixed walk's 28.4 N·s (docs/robustness.md).
name: walk_push_backward_adaptive
model: ../../../models/hydroleg_humanoid.yaml
duration_s: 15.5
settle_s: 1.5
support: ground
motion:
  type: ground_walking
  footsteps: adaptive          # step position and timing from the believed DCM, sensed touchdowns (docs/walking.md)
  steps: 10
  step_length_m: 0.25
  step_period_s: 1.0
  double_support_fraction: 0.2
  foot_lift_m: 0.04
  leg_height_m: 0.70
  stabilizer_gain: -0.4        # pelvis shift per metre of ZMP error, low-passed (docs/walking.md)
  stabilizer_time_s: 0.5       # with the feed-forward; 0.2 s (walking_ground_eq5.yaml) leaves 0.0067 / 0.0029 rad in stance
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
disturbances:
  - {type: push, body: pelvis, force_N: [-360, 0, 0], start_s: 5.94, duration_s: 0.1}   # 36 N·s
