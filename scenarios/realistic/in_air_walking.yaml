# scenarios/in_air_walking.yaml with the realistic sensors (models/sensor_presets.yaml, docs/sensors.md):
# the controller reads its potentiometers, force sensors and sole sensors, one tick late.
# Paper IV.B / Table III: joint position control in the air. The pelvis is fixed in space and the
# legs follow a walking gait (1 s per step, 0.25 m steps) through the leg IK, low gains on every
# joint, eq. (5) at 1 kHz.
name: in_air_walking_realistic
model: ../../models/hydroleg_humanoid.yaml
duration_s: 8.0
settle_s: 1.0                  # hold the start posture first
support: fixed_pelvis
pelvis_height_m: 1.0
motion:
  type: walking_gait
  step_period_s: 1.0
  step_length_m: 0.25
  foot_lift_m: 0.04
  double_support_fraction: 0.1
  leg_height_m: 0.68
  lateral_sway_m: 0.03
  pelvis_yaw_rad: 0.04
  ramp_s: 1.0
  ankle_yaw_share: 0.5          # the feet's heading is turned half at the ankle, half at the hip
controller:
  rate_hz: 1000
  gain_switching: false
  fixed_mode: low
  knee_gains: model
integrator:
  type: heun                   # two evaluations a 1 ms step, hydroleg's stepper (docs/performance.md: within 0.6 % of RK-Merson 1e-6)
  accuracy: 1.0e-2
  error_states: multibody      # the step control measures the joints, not the actuator torques the rough commands jolt (docs/sensors.md, Speed)
output:
  log_every: 1
  render:                      # frames frame_00001.png … (off with --no-render)
    enabled: true
    fps: 30
    width: 640
    height: 480
    camera: {azimuth_deg: -60, elevation_deg: 12, distance_m: 2.8}   # a three-quarter view from the front right
compare_with: table_iii
sensors:
  preset: realistic
