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
    rms_cp_error_m: 1.4703636900872841e-06
    max_com_height_error_m: 9.80336334199805e-06
    max_torso_tilt_deg: 0.009091605465985485
    rms_cam: 4.999854915536098e-06
    peak_cam: 4.2928835125398454e-05
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
  push_cp_20n:base:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.06396739634727473
    rms_cp_error_m: 0.01744240134131554
    max_com_height_error_m: 0.00581490674721713
    max_torso_tilt_deg: 11.526503720082601
    rms_cam: 0.048464814604621216
    peak_cam: 0.18527982215349553
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
  push_15n_20n:cp:
    status: fell
    fell: true
    fall_time_s: 1.698
    max_cp_error_m: 0.2799236802805244
    rms_cp_error_m: 0.08709493411330595
    max_com_height_error_m: 0.06185120695940097
    max_torso_tilt_deg: 45.16011440534436
    rms_cam: 0.14106609870457387
    peak_cam: 0.41833807247780064
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
  push_15n_20n:cp+cam:
    status: fell
    fell: true
    fall_time_s: 2.467
    max_cp_error_m: 0.2026952586036536
    rms_cp_error_m: 0.0776229410513699
    max_com_height_error_m: 0.09617944960770056
    max_torso_tilt_deg: 36.54733996700358
    rms_cam: 0.07734501709182366
    peak_cam: 0.3951274561360386
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
