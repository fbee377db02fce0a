"""Robots served on loopback: real low-level protocols in front of the emulated NAO.

Robots served on loopback: real low-level protocols in front of the emulated NAO, for
testing hardware backends without hardware (docs/design.md §6): ``naowbc serve lola``,
``naowbc serve naoqi``.
"""
