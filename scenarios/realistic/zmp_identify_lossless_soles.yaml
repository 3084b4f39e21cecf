# scenarios/zmp_identify_lossless_soles.yaml with the realistic sensors (models/sensor_presets.yaml, docs/sensors.md):
# the controller reads its potentiometers, force sensors and sole sensors, one tick late.
# zmp_identify.yaml on the soles hydroleg had before the rubber pads: the same 2e5 N/m per point with no
# loss (loss_factor 0: Hunt–Crossley alone). The before half of the soles' before/after figures
# (docs/trials.md, rubber soles).
name: zmp_identify_lossless_soles_realistic
model: ../../models/hydroleg_humanoid.yaml
duration_s: 4.0
settle_s: 1.5
support: ground
motion:
  type: pelvis_step
  step_y_m: 0.01
  start_s: 0.5                 # motion time of the step
  transition_s: 0.4
  leg_height_m: 0.70
ground:
  loss_factor: 0               # the soles before the rubber pads
controller:
  rate_hz: 1000
  gain_switching: true         # as in the ZMP control trial
  fixed_mode: middle
integrator:
  type: heun                   # two evaluations a 1 ms step, hydroleg's stepper (docs/performance.md: within 0.6 % of RK-Merson 1e-6)
  accuracy: 1.0e-2
  error_states: multibody      # the step control measures the joints, not the actuator torques the rough commands jolt (docs/sensors.md, Speed)
output:
  log_every: 1
  render:
    enabled: false
sensors:
  preset: realistic
