# Paper Sec. VII-D / Fig. 7 on an emulated NAO V5: the dynamic kick of the real 45 g SPL
# ball through the position-control path (EKF -> virtual model -> WBOSC -> servos).
# Priorities as on the paper's hardware: CoM height > CP > swing-foot pose (> posture);
# gravity and Coriolis dropped from WBOSC and virtual model; neck, elbows and the coupled
# hip yaw-pitch joints locked (see emulated_balance.yaml).
#
# Timing: the paper gives no hardware timing ("sinusoidal" CP and foot trajectories). Its
# simulated swing (27 cm in 0.1 s, scenarios/kick.yaml) needs the hip pitch to turn at
# ~16 rad/s; NAO's servos top out at 4-8 rad/s (B-Human's fits), and the robot falls
# (variant paper_swing). This kick swings 16 cm in 0.3 s after a 5 cm wind-up and shifts
# the CP over 1.5 s (a 1 s shift falls on the emulated robot), with the CP gain K = 1.0
# (at K = 0.5 an 18 cm swing falls). It leaves a margin: every variant but the ablations
# measured_state and paper_swing stands up to an 18 cm swing and falls at 19 cm
# (python tools/kick_margin.py scenarios/emulated_kick.yaml ekf v6).
# Ablations: --variant ekf / onboard_angles, --variant virtual_model / measured_state,
# --variant paper_commands (no servo-delay compensation); robot versions: v4, v6.
name: emulated_kick
description: "Sec. VII-D: dynamic kick of a 45 g SPL ball, emulated NAO V5"
duration: 15.0          # s: the ball rolls to rest (< 2 cm/s) before the end
seed: 0
backend: {type: emulated, profile: v5, physics_dt: 0.001, ground_friction: 0.7}
controller:
  dt: 0.01
  gravity_compensation: false
  estimator: ekf
  feedback: virtual_model
  stiffness: 1.0
  servo_delay_compensation: true   # beyond the paper; variant paper_commands: off
  virtual_model: {substeps: 70, frozen_dynamics: true}
  locked_joints: [LWristYaw, RWristYaw, HeadYaw, HeadPitch, LElbowYaw, LElbowRoll,
                  RElbowYaw, RElbowRoll, LHipYawPitch, RHipYawPitch]
  tasks:
    - {type: com_height, kp: 100.0, kd: 20.0}
    - {type: capture_point, k: 1.0}   # 0.5 (the DART scenarios') falls with this swing
    - {type: foot_pose, foot: right, kp: 400.0, kd: 40.0, yaw: false}  # 5-joint legs
    - {type: posture, kp: 50.0, kd: 10.0}
initial:
  support: double
ball:  # the 2016 SPL ball, rolling resistance as in scenarios/kick.yaml (Webots SPLBall)
  mass: 0.045
  radius: 0.05
  position: [0.17, -0.056]
  linear_damping: 0.17
  angular_damping: 0.7
kick:
  stance: left
  shift_start: 0.5
  shift_duration: 1.5
  settle_duration: 0.5
  switch_duration: 0.05
  lift_duration: 0.4
  lift_height: 0.04
  windup_duration: 0.4
  windup_back: 0.05
  swing_distance: 0.16
  swing_duration: 0.3
  recover_duration: 0.6
variants:
  ekf: {}
  onboard_angles: {controller: {estimator: onboard_angles}}
  virtual_model: {}
  measured_state: {controller: {feedback: measured_state}}
  paper_commands: {controller: {servo_delay_compensation: false}}
  plant_error:  # the plant's links ±5 % in mass and ±5 mm in CoM from the seed (issue 10)
    backend: {plant_error: {mass_fraction: 0.05, com_offset_m: 0.005}}
  plant_error_onboard_angles:  # the plant error with the ablations (issue 10)
    backend: {plant_error: {mass_fraction: 0.05, com_offset_m: 0.005}}
    controller: {estimator: onboard_angles}
  plant_error_measured_state:
    backend: {plant_error: {mass_fraction: 0.05, com_offset_m: 0.005}}
    controller: {feedback: measured_state}
  rigid_servos:  # the servos as rigid constraints (servo_law: constraint, the former default)
    backend: {profile_overrides: {servo_law: constraint}}
  v4: {backend: {profile: v4}}                           # no yaw gyro
  v6: {backend: {profile: v6}, controller: {dt: 0.012}}  # NAO6: 12 ms cycle
  paper_swing:  # the simulated kick's swing of scenarios/kick.yaml
    kick: {windup_back: 0.10, swing_distance: 0.27, swing_duration: 0.1}
