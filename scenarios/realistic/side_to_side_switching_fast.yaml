# scenarios/side_to_side_switching_fast.yaml with the realistic sensors (models/sensor_presets.yaml, docs/sensors.md):
# the controller reads its potentiometers, force sensors and sole sensors, one tick late.
# A faster, smaller side-to-side trial: 0.08 m peak to peak at 0.7 Hz, gain switching on — the
# quickest variant the feet can carry (its pendulum ZMP, about 0.09 m, stays inside the soles).
# The high rows are tuned on it together with the nominal trial, so they are not fitted to one
# motion (README, Gains).
name: side_to_side_switching_fast_realistic
model: ../../models/hydroleg_humanoid.yaml
duration_s: 10.0
settle_s: 1.5                  # settle the double-support stance first
support: ground
motion:
  type: side_to_side
  peak_to_peak_m: 0.08
  frequency_hz: 0.7
  leg_height_m: 0.70
  ramp_s: 2.0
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
