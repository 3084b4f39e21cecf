# scenarios/zmp_control.yaml with the realistic sensors (models/sensor_presets.yaml, docs/sensors.md):
# the controller reads its potentiometers, force sensors and sole sensors, one tick late.
# Paper IV.D / Fig. 10: ZMP control in double support. The robot stands on both feet; a ZMP
# controller (an inverted pendulum on a flexible joint, identified by `hydroleg zmp-identify`,
# with a full-state observer fed by the measured ZMP and LQR state feedback) moves the pelvis
# sideways so that the measured ZMP follows a reference stepping 4 cm left, then 4 cm right,
# then back to the centre. The ZMP gain switching runs underneath, reading the raw ZMP: on the
# rubber soles it needs no low-pass (docs/trials.md, ZMP control).
name: zmp_control_realistic
model: ../../models/hydroleg_humanoid.yaml
duration_s: 14.0
settle_s: 1.5
support: ground
motion:
  type: zmp_control
  leg_height_m: 0.70
  reference:                   # ZMP y in the ZMP frame [m], left +; motion time [s]
    - {time_s: 0.5, zmp_y_m: 0.04}
    - {time_s: 4.5, zmp_y_m: -0.04}
    - {time_s: 8.5, zmp_y_m: 0.0}
  transition_s: 0.0            # steps
  max_pelvis_offset_m: 0.08
  design:
    method: lqr                # lqr | pole_placement (then poles: four [re, im])
    q_zmp: 1000                # weight on the ZMP (through the model's output)
    q_pelvis: 1                # on the pelvis offset
    q_integral: 3.0e4          # on the ZMP error's integral (zero steady-state error)
    r_velocity: 300            # on the commanded pelvis velocity (100 with the pendulum identified on the
                               # rubber soles, c = 156 N·m·s/rad, fell 0.48 s into the motion)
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
  render:
    enabled: true
    fps: 30
    width: 640
    height: 480
    camera: {azimuth_deg: -20, elevation_deg: 14, distance_m: 2.8}
sensors:
  preset: realistic
