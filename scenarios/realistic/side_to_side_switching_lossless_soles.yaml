# scenarios/side_to_side_switching_lossless_soles.yaml with the realistic sensors (models/sensor_presets.yaml, docs/sensors.md):
# the controller reads its potentiometers, force sensors and sole sensors, one tick late.
# side_to_side_switching.yaml on the soles hydroleg had before the rubber pads: the same 2e5 N/m per point with no
# loss (loss_factor 0: Hunt–Crossley alone). The before half of the soles' before/after figures
# (docs/trials.md, rubber soles).
name: side_to_side_switching_lossless_soles_realistic
model: ../../models/hydroleg_humanoid.yaml
duration_s: 10.0
settle_s: 1.5                  # settle the double-support stance first
support: ground
motion:
  type: side_to_side
  peak_to_peak_m: 0.12
  frequency_hz: 0.5
  leg_height_m: 0.70
  ramp_s: 2.0
ground:
  loss_factor: 0               # the soles before the rubber pads
controller:
  rate_hz: 1000
  gain_switching: true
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
compare_with: table_iv
sensors:
  preset: realistic
