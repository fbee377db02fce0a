"""naowbc: closed-form Whole-Body Operational Space Control for the NAO humanoid.

Layers (each imports only those before it): conventions and errors -> model (Pinocchio)
-> control core (tasks, WBOSC, EKF, virtual model) -> backends (DART, sockets)
-> experiment (runner, metrics, recording, results) -> CLI.
"""

__version__ = "0.1.0"
