# A turn (issue 33): 90° to the left in place, 10 steps turning and one to close, left foot first,
# feet 0.128-0.228 m apart sideways, at 1.0 s per step (0.2 double support); otherwise the shipped
# walk (walking_ground.yaml): eq. (5), switching, the plan's feed-forward (docs/walking.md).
name: walking_turn_arc
model: ../models/hydroleg_humanoid.yaml
duration_s: 15.5
settle_s: 1.5
support: ground
motion:
  type: ground_walking
  commands:                    # 90° to the left: 5 + 8 × 10 + 5 (the first step turns and moves the midline by half)
    - {steps: 9, forward_m: 0.15, turn_deg: 10}
    - {steps: 1, forward_m: 0.075, turn_deg: 5}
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
