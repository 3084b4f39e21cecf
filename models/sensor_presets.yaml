# Sensor presets for a scenario's `sensors: {preset: NAME}` (sim/scenario.cpp reads this file
# from beside the scenario's model file). A scenario may set any figure on top of a preset, or
# on top of `ideal` (every reading exact, the default) to try one imperfection alone. Where each
# realistic figure comes from, and which are assumptions: docs/sensors.md.
realistic:
  seed: 1
  potentiometer:
    resolution_rad: 9.587e-5     # a 16-bit A/D over one turn: 2π/65536
    noise_sd_rad: 1.0e-4         # about one count of electrical noise (assumed)
  joint_rate:
    filter_hz: 50                # the differentiated potentiometer, first-order filtered (assumed)
  actuator_force:
    noise_sd_Nm: 0.5             # about 0.1 % of a 500 N·m joint's range (assumed)
    bias_Nm: 1.0                 # a zero drift of 0.2 % of that range (assumed)
    bandwidth_hz: 1000           # bounded by the paper: Tables III and IV, measured on the robot with eq. (5) at 1 kHz, need >= 500 Hz with one tick of delay under our actuator model (docs/sensors.md's map); 1 kHz, the sampling rate
  sole:
    force_noise_sd_N: 0.5        # 6-axis strain-gauge sensor of the Omega85 class (docs/sensors.md)
    force_bias_N: 2.0
    torque_noise_sd_Nm: 0.02
    torque_bias_Nm: 0.1
    bandwidth_hz: 250
  imu:                           # a MEMS IMU of the 3DM-GX5 class (assumed values of that class, docs/sensors.md)
    gyro_noise_sd_radps: 2.0e-3  # 0.005 °/s/√Hz over the 500 Hz of 1 kHz sampling
    gyro_bias_radps: 0.0         # calibrated at rest before the run
    gyro_bias_walk_radps_per_rts: 1.0e-4
    accel_noise_sd_mps2: 0.02
  delay_ticks: 1                 # one 1 kHz cycle between the sub-controllers and the main computer (paper, II)
