# Paper Sec. VII-D / Fig. 7 on an emulated NAO V5: the dynamic kick of the real 45 g SPL
# ball through the position-control path (EKF -> virtual model -> WBOSC -> servos).
# Priorities as on the paper's hardware: CoM height > CP > swing-foot pose (> posture);
# gravity and Coriolis dropped from WBOSC and virtual model; neck, elbows and the coupled
# hip yaw-pitch joints locked (see emulated_balance.yaml).
# Ablations: --variant ekf / onboard_angles, --variant virtual_model / measured_state.
name: emulated_kick
description: "Sec. VII-D: dynamic kick of a 45 g SPL ball, emulated NAO V5"
duration: 8.0
seed: 0
backend: {type: emulated, profile: v5, physics_dt: 0.001, ground_friction: 0.7}
controller:
  dt: 0.01
  gravity_compensation: false
  estimator: ekf
  feedback: virtual_model
  stiffness: 1.0
  virtual_model: {substeps: 70, frozen_dynamics: true}
  locked_joints: [LWristYaw, RWristYaw, HeadYaw, HeadPitch, LElbowYaw, LElbowRoll,
                  RElbowYaw, RElbowRoll, LHipYawPitch, RHipYawPitch]
  tasks:
    - {type: com_height, kp: 100.0, kd: 20.0}
    - {type: capture_point, k: 0.5}
    - {type: foot_pose, foot: right, kp: 400.0, kd: 40.0, yaw: false}  # 5-joint legs
    - {type: posture, kp: 50.0, kd: 10.0}
initial:
  support: double
ball: {mass: 0.045, radius: 0.05, position: [0.17, -0.056]}
kick:
  stance: left
  shift_start: 0.5
  shift_duration: 1.0
  settle_duration: 0.5
  switch_duration: 0.05
  lift_duration: 0.4
  lift_height: 0.04
  windup_duration: 0.4
  windup_back: 0.10
  swing_distance: 0.27
  swing_duration: 0.1
  recover_duration: 0.6
variants:
  ekf: {}
  onboard_angles: {controller: {estimator: onboard_angles}}
  virtual_model: {}
  measured_state: {controller: {feedback: measured_state}}
