# scenarios/side_to_side_fixed_soft_ground.yaml with the realistic sensors (models/sensor_presets.yaml, docs/sensors.md):
# the controller reads its potentiometers, force sensors and sole sensors, one tick late.
# The side-to-side trial on softer ground (sole pads at 7.5e4 N/m per contact point instead of
# the model's 2e5; one foot's roll stiffness 2.4·m·g·h): inside the band, 6e4-7.5e4 N/m,
# where fixed middle gains fall and switching holds (README, On the ground).
# Paper IV.C / Fig. 9 / Table IV: on the ground, the pelvis moves side to side 0.12 m peak to
# peak at 0.5 Hz over feet that stay put. Without switching: middle gains fixed on both legs
# (the paper's robot fell).
name: side_to_side_fixed_soft_ground_realistic
model: ../../models/hydroleg_humanoid.yaml
duration_s: 10.0
settle_s: 1.5                  # settle the double-support stance first
support: ground
ground:                        # softer sole pads than the model's: 7.5e4 N/m per point, so one
  stiffness_N_per_m: 7.5e4     # foot's roll stiffness is 8·k·0.05² = 1500 N·m/rad = 2.4·m·g·h
motion:
  type: side_to_side
  peak_to_peak_m: 0.12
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
compare_with: table_iv
sensors:
  preset: realistic
