# scenarios/side_to_side_double_support.yaml with the realistic sensors (models/sensor_presets.yaml, docs/sensors.md):
# the controller reads its potentiometers, force sensors and sole sensors, one tick late.
# The middle rows' lateral tuning trial (III.B: "while simulating up-down and side to side motions"):
# the pelvis sways 0.04 m peak to peak at 0.5 Hz, so the ZMP stays inside the middle band (±0.8 D)
# and both legs share the load: double support, middle gains fixed.
name: side_to_side_double_support_realistic
model: ../../models/hydroleg_humanoid.yaml
duration_s: 10.0
settle_s: 1.5                  # settle the double-support stance first
support: ground
motion:
  type: side_to_side
  peak_to_peak_m: 0.04
  frequency_hz: 0.5
  leg_height_m: 0.70
  ramp_s: 2.0
controller:
  rate_hz: 1000
  gain_switching: false
  fixed_mode: middle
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
    camera: {azimuth_deg: -20, elevation_deg: 14, distance_m: 2.8}   # from the front, where the lateral sway shows
compare_with: up_down
sensors:
  preset: realistic
