# The shipped walk (scenarios/walking_ground.yaml) over a run of uneven slabs within ±1.5 cm of
# the floor it plans on (issue 33's goal): from x = 0.45 m, 0.5 m slabs at +1.0, −0.5, +1.5 and
# −1.0 cm. The soles are 0.30 m long and the footholds 0.25 m apart, so some land across an edge.
# The planner walks the flat floor it knows (docs/robustness.md).
name: walk_uneven
model: ../../models/hydroleg_humanoid.yaml
duration_s: 15.5
settle_s: 1.5
support: ground
motion:
  type: ground_walking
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
terrain:                       # slabs 0.5 m long at +1.0, -0.5, +1.5, -1.0 cm from x = 0.45 m
  - {type: step, x_m: 0.45, height_m: 0.010}
  - {type: step, x_m: 0.95, height_m: -0.015}
  - {type: step, x_m: 1.45, height_m: 0.020}
  - {type: step, x_m: 1.95, height_m: -0.025}
