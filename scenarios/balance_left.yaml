# Baseline: stand on the left foot for 10 s with no disturbance.
# Run it:   naowbc run scenarios/balance_left.yaml
# Check it: naowbc validate scenarios/balance_left.yaml
name: balance_left
description: "10 s balancing on the left foot, no push (paper Sec. VI-A baseline)"
model: nao_h25_v50
duration: 10.0
seed: 0
backend:
  type: dart
  physics_dt: 0.001
  ground_friction: 0.7
controller:
  dt: 0.001
  gravity_compensation: true
  tasks:                              # highest priority first
    - {type: com_height, kp: 100.0, kd: 20.0}
    - {type: capture_point, k: 2.0}
    - {type: cam, kd: 20.0}
    - {type: posture, kp: 50.0, kd: 10.0}
initial:
  support: left
pushes: []
