# The paper's reported tracking errors [rad], left leg, for comparison tables and plots.
table_iii:   # IV.B, in the air, pelvis fixed, walking gait 1 s/step, 0.25 m, low gains
  title: "Table III (in the air)"
  joints:
    l_hip_roll:    {max: 0.0061, mean: 0.0026}
    l_hip_pitch:   {max: 0.0101, mean: 0.0025}
    l_hip_yaw:     {max: 0.0031, mean: 0.0006}
    l_knee_pitch:  {max: 0.0081, mean: 0.0014}
    l_ankle_yaw:   {max: 0.0007, mean: 0.0004}
    l_ankle_pitch: {max: 0.0056, mean: 0.0023}
    l_ankle_roll:  {max: 0.0050, mean: 0.0023}
table_iv:    # IV.C, on the ground, side to side 0.12 m p-p at 0.5 Hz, with gain switching
  title: "Table IV (on the ground, switching)"
  joints:
    l_hip_roll:    {max: 0.0039, mean: 0.0012}
    l_hip_pitch:   {max: 0.0017, mean: 0.0003}
    l_hip_yaw:     {max: 0.0029, mean: 0.0014}
    l_knee_pitch:  {max: 0.0034, mean: 0.0013}
    l_ankle_yaw:   {max: 0.0021, mean: 0.0008}
    l_ankle_pitch: {max: 0.0015, mean: 0.0005}
    l_ankle_roll:  {max: 0.0069, mean: 0.0012}
up_down:     # IV.C, on the ground, up-down 0.08 m p-p at 0.5 Hz, middle gains; the paper gives
  title: "IV.C up-down (bounds: max 0.0069, mean < 0.0036)"   # only the worst max and mean
  joints:
    l_hip_roll:    {max: 0.0069, mean: 0.0036}
    l_hip_pitch:   {max: 0.0069, mean: 0.0036}
    l_hip_yaw:     {max: 0.0069, mean: 0.0036}
    l_knee_pitch:  {max: 0.0069, mean: 0.0036}
    l_ankle_yaw:   {max: 0.0069, mean: 0.0036}
    l_ankle_pitch: {max: 0.0069, mean: 0.0036}
    l_ankle_roll:  {max: 0.0069, mean: 0.0036}
