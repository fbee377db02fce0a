# naowbc regression baseline: the suite, per-metric tolerances and stored results.
# Rewrite the results with: naowbc regress --baseline <this file> --update
suite:
- scenario: ../scenarios/balance_left.yaml
  duration: 3.0
- scenario: ../scenarios/push_cp_20N.yaml
  duration: 3.0
- scenario: ../scenarios/push_15N_20N.yaml
  variant: cp
  duration: 3.0
- scenario: ../scenarios/push_15N_20N.yaml
  variant: cp+cam
  duration: 3.0
- scenario: ../scenarios/kick.yaml
  duration: 4.0
- scenario: ../scenarios/kick.yaml
  variant: spl_ball
  duration: 4.0
tolerances:
  default:
    abs: 0.0001
    rel: 0.02
  fall_time_s:
    abs: 0.02
    rel: 0.0
  max_torso_tilt_deg:
    abs: 0.2
    rel: 0.02
results:
  balance_left:base:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 7.50515021082283e-06
    rms_cp_error_m: 1.47036369008551e-06
    max_com_height_error_m: 9.80336334199805e-06
    max_torso_tilt_deg: 0.009091605465985485
    rms_cam: 4.999854915529327e-06
    peak_cam: 4.292883512540231e-05
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
  push_cp_20n:base:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.06396739634739532
    rms_cp_error_m: 0.01744240134135372
    max_com_height_error_m: 0.005814906746850812
    max_torso_tilt_deg: 11.526503719055446
    rms_cam: 0.04846481460333067
    peak_cam: 0.18527982215032415
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
  push_15n_20n:cp:
    status: fell
    fell: true
    fall_time_s: 1.686
    max_cp_error_m: 0.27183001669428747
    rms_cp_error_m: 0.08418630167844482
    max_com_height_error_m: 0.057633120296375545
    max_torso_tilt_deg: 45.01148758952949
    rms_cam: 0.14154455471924604
    peak_cam: 0.45188553475121374
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
  push_15n_20n:cp+cam:
    status: fell
    fell: true
    fall_time_s: 2.497
    max_cp_error_m: 0.21673141827494116
    rms_cp_error_m: 0.07950785366680584
    max_com_height_error_m: 0.09063429603245943
    max_torso_tilt_deg: 37.85139027363939
    rms_cam: 0.055435429673639666
    peak_cam: 0.23403718487280026
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
  kick:base:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.02218269748102877
    rms_cp_error_m: 0.010734908566949867
    max_com_height_error_m: 0.004545394917313317
    max_torso_tilt_deg: 21.915694287738212
    rms_cam: 0.01297568968723163
    peak_cam: 0.09102722449987331
    swing_foot_rms_m: 0.02140457951851829
    ball_distance_m: 2.1396001611828117
    ball_speed_mps: 3.3646931344253135
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: 0.08198832076117535
  kick:spl_ball:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.02218269748102877
    rms_cp_error_m: 0.010850268390707051
    max_com_height_error_m: 0.004178609691037949
    max_torso_tilt_deg: 21.751512286748113
    rms_cam: 0.012806390305598306
    peak_cam: 0.09102722449987331
    swing_foot_rms_m: 0.02063028474955288
    ball_distance_m: 2.246664138505917
    ball_speed_mps: 3.487363200665195
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: 0.08198832076117535
