# Paper Sec. VII on an emulated NAO V5: 10 s on the left foot through the position-control
# path: orientation EKF (Sec. V) -> virtual robot model (70 substeps per 10 ms cycle) ->
# WBOSC -> joint positions for the servos. Only what a real NAO reports reaches the
# controller: 12-bit encoders, a noisy biased gyro, the accelerometer, 4 FSRs per foot.
# Ablations (naowbc compare ... --variant ekf --variant onboard_angles, or
# --variant virtual_model --variant measured_state).
# Other NAO versions (naowbc/backends/nao_profiles.py), same controller otherwise:
#   v4: NAO V4, same 10 ms DCM cycle but a 2-axis gyro (no yaw rate): the EKF falls back
#       on a kinematic yaw rate.
#   v6: NAO6, 12 ms LoLA cycle, so controller.dt is 0.012 (an emulated NAO takes exactly
#       one command per cycle: `naowbc validate` rejects a dt other than the profile's).
#
# As in the paper (Sec. VII-C) gravity and Coriolis terms are dropped from both the WBOSC
# and the virtual model, and the neck and elbows are locked (fixed masses); so are the
# coupled hip yaw-pitch joints (one motor on the real robot), held at 0.
name: emulated_balance
description: "Sec. VII: 10 s on the left foot, emulated NAO V5, EKF + virtual model"
duration: 10.0
seed: 0
backend:
  type: emulated
  profile: v5
  physics_dt: 0.001
  ground_friction: 0.7
controller:
  dt: 0.01                      # the V5 DCM cycle
  gravity_compensation: false   # paper Sec. VII-C
  estimator: ekf
  feedback: virtual_model
  stiffness: 1.0
  servo_delay_compensation: true   # beyond the paper; variant paper_commands: off
  virtual_model: {substeps: 70, frozen_dynamics: true}
  locked_joints: [LWristYaw, RWristYaw, HeadYaw, HeadPitch, LElbowYaw, LElbowRoll,
                  RElbowYaw, RElbowRoll, LHipYawPitch, RHipYawPitch]
  tasks:
    - {type: com_height, kp: 100.0, kd: 20.0}
    - {type: capture_point, k: 0.5}
    - {type: posture, kp: 50.0, kd: 10.0}
initial:
  support: left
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
  v4: {backend: {profile: v4}}
  v6: {backend: {profile: v6}, controller: {dt: 0.012}}   # the NAO6 LoLA cycle
