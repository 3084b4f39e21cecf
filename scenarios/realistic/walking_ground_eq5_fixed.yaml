# scenarios/walking_ground_eq5_fixed.yaml with the realistic sensors (models/sensor_presets.yaml, docs/sensors.md):
# the controller reads its potentiometers, force sensors and sole sensors, one tick late.
# walking_ground_eq5.yaml with middle gains fixed on both legs: what the gain switching buys
# when eq. (5) alone runs the walk (docs/walking.md).
name: walking_ground_eq5_fixed_realistic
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
  stabilizer_time_s: 0.2
controller:
  rate_hz: 1000
  gain_switching: false         # middle gains fixed on both legs
  fixed_mode: middle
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
