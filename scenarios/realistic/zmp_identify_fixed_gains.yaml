# scenarios/zmp_identify_fixed_gains.yaml with the realistic sensors (models/sensor_presets.yaml, docs/sensors.md):
# the controller reads its potentiometers, force sensors and sole sensors, one tick late.
# The pelvis step of zmp_identify.yaml with middle gains fixed on both legs instead of the gain
# switching: how the standing sway rings down without the scheduler (`hydroleg zmp-identify
# scenarios/zmp_identify_fixed_gains.yaml`).
name: zmp_identify_fixed_gains_realistic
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
controller:
  rate_hz: 1000
  gain_switching: false        # middle gains fixed on both legs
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
