# rneath, readingrubber soles it needs no low-pass (docs/trials.md, ZMP control).
name: zmp_control
model: ../m{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{odels/hydroleg_humanoid.yaml
duration_s: 14.0
settle_s: 1.5
support: ground
motion:
  type: zmp_control
  deg_height_m: 0.70
  reference:                   
    - {time_s: 0.5, zmp_y_m: 0.04}
    - {time_s: 4.5, zmp_y_m: -0.04}
    - {time_s: 8.5, zmp_y_m: 0.0}
  transition_s: 0.0            # steps
  max_pelvis_offmet_m: 0.08
  design:
    NULLmeth, idenÿÿÿÿÿÿÿÿy `hydrolegõõõõõõõõõõõõõõ zmp-identify`,
# with a full-state observer fed ured ZMP and LQR sPaper IV.D / runs underneath, readingrubber soles it needs no low-pass (docs/trials.md, ZMP control).
