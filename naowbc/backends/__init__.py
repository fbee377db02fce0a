"""Backends: one interface (:mod:`naowbc.backends.base`), one adapter per file.

SDKs are imported lazily inside their adapter only, so importing this package does not
import dartpy; use ``from naowbc.backends.dart import DartBackend``.
"""

from naowbc.backends.base import FOOT_SIDES, Backend, Observation

__all__ = ["FOOT_SIDES", "Backend", "Observation"]
