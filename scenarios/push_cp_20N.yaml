# Paper Fig. 3: the CP-only balance controller on the left foot, pushed on the torso with a
# constant 20 N sagittal (forward, +x) force for 0.1 s. Gains as in balance_left.yaml.
# Run it: naowbc run scenarios/push_cp_20N.yaml
name: push_cp_20n
description: "Fig. 3: CP-only controller, 20 N sagittal push on the torso for 0.1 s"
duration: 4.0
backend: {type: dart, physics_dt: 0.001, ground_friction: 0.7, actuators: motor}
controller:
  dt: 0.001
  tasks:
    - {type: com_height, kp: 100.0, kd: 20.0}
    - {type: capture_point, k: 0.5}
    - {type: posture, kp: 50.0, kd: 10.0}
initial:
  support: left
pushes:
  - {body: torso, force: [20.0, 0.0, 0.0], start: 1.0, duration: 0.1}
variants:
  motor: {}
  ideal: {backend: {actuators: ideal}}   # the paper's Sec. VI robot: stall torque only
  rotors: {backend: {rotor_time_constant_s: 0.008}}  # arm and head rotors, t_m = 8 ms assumed
