# scenarios/walking_ground.yaml with the realistic sensors (models/sensor_presets.yaml, docs/sensors.md):
# the controller reads its potentiometers, force sensors and sole sensors, one tick late.
# Walking on the ground (beyond the paper): 10 steps of 0.25 m at 1.0 s per step (0.2 double
# support), the first and last shortened, the mass centre planned by ZMP preview control on the
# cart-table model, eq. (5) with the plan's feed-forward and the ZMP gain switching underneath
# (stance leg high, swing leg low).
name: walking_ground_realistic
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
  predict_delay_ticks: 1       # the readings carried over the preset's tick of delay (control/delay_predictor.h): 200 plausible plants fall 1.5 %, not 33 % (docs/robustness.md)
integrator:
  type: heun                   # two evaluations a 1 ms step, hydroleg's stepper (docs/performance.md: within 0.6 % of RK-Merson 1e-6)
  accuracy: 1.0e-2
  error_states: multibody      # the step control measures the joints, not the actuator torques the rough commands jolt (docs/sensors.md, Speed)
output:
  log_every: 1
  render:
    enabled: true
    fps: 30
    width: 640
    height: 480
    camera: {azimuth_deg: -60, elevation_deg: 12, distance_m: 3.2}
sensors:
  preset: realistic
