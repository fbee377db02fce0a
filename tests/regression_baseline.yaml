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
- scenario: ../scenarios/emulated_balance.yaml
  variant: ekf
  duration: 3.0
- scenario: ../scenarios/emulated_balance.yaml
  variant: onboard_angles
  duration: 3.0
- scenario: ../scenarios/emulated_kick.yaml
  variant: ekf
  duration: 3.5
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
    max_cp_error_m: 7.505160783365875e-06
    rms_cp_error_m: 1.470364864375028e-06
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
    max_cp_error_m: 0.06396744982024119
    rms_cp_error_m: 0.017442407637373963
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
    max_cp_error_m: 0.2718301809720092
    rms_cp_error_m: 0.08418634810895134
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
    max_cp_error_m: 0.21673150899124793
    rms_cp_error_m: 0.07950788992314044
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
    max_cp_error_m: 0.022182694788447872
    rms_cp_error_m: 0.009702745078472774
    max_com_height_error_m: 0.0028376096351297453
    max_torso_tilt_deg: 22.6980698342508
    rms_cam: 0.008632677680811246
    peak_cam: 0.08399980673515714
    swing_foot_rms_m: 0.016745033419295112
    ball_distance_m: 3.016185447787962
    ball_speed_mps: 3.890861897098931
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: 0.05889896677054707
  kick:spl_ball:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.022182694788447872
    rms_cp_error_m: 0.00984879652580039
    max_com_height_error_m: 0.0028376096351297453
    max_torso_tilt_deg: 22.38510328420431
    rms_cam: 0.009132967627689406
    peak_cam: 0.09295358929798578
    swing_foot_rms_m: 0.015805906690929614
    ball_distance_m: 3.203388948735894
    ball_speed_mps: 4.1112517333357514
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: 0.05889896677054707
  emulated_balance:ekf:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.00573946793153246
    rms_cp_error_m: 0.0017626564472532945
    max_com_height_error_m: 0.0003392529389862897
    max_torso_tilt_deg: 0.7518809438510373
    rms_cam: 0.004837092732267661
    peak_cam: 0.016718259299101385
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: 0.0279144579962195
    joint_tracking_rms_rad: 0.004435884117068995
    switch_torque_jump_nm: null
  emulated_balance:onboard_angles:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.0057571501180081345
    rms_cp_error_m: 0.0016289535392127444
    max_com_height_error_m: 0.00038385904950516414
    max_torso_tilt_deg: 0.7468311613415489
    rms_cam: 0.0043546469609344884
    peak_cam: 0.01670757835161806
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: 0.09315657244033386
    joint_tracking_rms_rad: 0.0044048193039184155
    switch_torque_jump_nm: null
  emulated_kick:ekf:
    status: fell
    fell: true
    fall_time_s: 3.15
    max_cp_error_m: 0.20639051497769184
    rms_cp_error_m: 0.04562306200694499
    max_com_height_error_m: 0.030034354128590207
    max_torso_tilt_deg: 45.76939976412025
    rms_cam: 0.07991051486580811
    peak_cam: 0.375792736156322
    swing_foot_rms_m: 0.06216870310093927
    ball_distance_m: 1.7396383818657452e-13
    ball_speed_mps: 1.8578102845383232e-13
    orientation_rms_deg: 0.47036775352401944
    joint_tracking_rms_rad: 0.10950148235581296
    switch_torque_jump_nm: 0.4094543020437977
