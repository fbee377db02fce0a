"""The control core: pure functions of model and state (no I/O).

- :mod:`~naowbc.control.robot_state` — one tick's rigid-body quantities (Pinocchio).
- :mod:`~naowbc.control.contact` — contact-constrained dynamics (paper eq. 2-6).
- :mod:`~naowbc.control.tasks` — operational tasks (CoM height, CP, CAM, foot pose, posture).
- :mod:`~naowbc.control.wbosc` — the prioritized closed-form torque recursion.
"""
