"""Where a batch of independent runs executes: a local process pool, or Ray.

An engine takes a picklable job (a function and its argument), gives back a handle, and
hands back finished jobs one at a time in completion order. The caller decides what to run
next from what finished (a bisection does), so jobs are submitted one by one rather than
mapped over a fixed list. Every job runs in a worker process with the same code, so both
engines return the same results for the same jobs.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from typing import Any, Protocol

from naowbc.errors import NaowbcError

ENGINES = ("local", "ray")


class EngineError(NaowbcError):
    """An engine that cannot be used here (Ray missing or unreachable): exit 2."""

    exit_code = 2


class Engine(Protocol):
    """Where the runs of a balance map execute: a pool of workers."""

    workers: int
    info: dict  # for manifests: engine, workers, address

    def submit(self, fn: Callable[[Any], Any], arg: Any) -> object:
        """Start ``fn(arg)`` on a worker; a handle to the job."""

    def next_done(self) -> tuple[object, Any]:
        """Block until a submitted job finishes; (its handle, its result)."""
        ...

    def close(self) -> None:
        """Stop the workers and cancel the jobs still pending."""


def default_workers() -> int:
    """The cores this process may run on."""
    if hasattr(os, "sched_getaffinity"):
        return len(os.sched_getaffinity(0))
    return os.cpu_count() or 1  # None: the count is unknown


class LocalEngine:
    """A pool of ``workers`` processes on this machine."""

    def __init__(self, workers: int) -> None:
        self.workers = workers
        self.info = {"engine": "local", "workers": workers}
        self._pool = ProcessPoolExecutor(max_workers=workers)
        self._pending: set[Future] = set()

    def submit(self, fn: Callable[[Any], Any], arg: Any) -> Future:
        """Start ``fn(arg)`` in the pool; its future."""
        future = self._pool.submit(fn, arg)
        self._pending.add(future)
        return future

    def next_done(self) -> tuple[Future, Any]:
        """Block until a submitted job finishes; (its future, its result)."""
        done, _ = wait(self._pending, return_when=FIRST_COMPLETED)
        future = next(iter(done))  # any one of them; the rest stay pending
        self._pending.remove(future)
        return future, future.result()

    def close(self) -> None:
        """Shut the pool down, cancelling the jobs not started."""
        self._pool.shutdown(wait=True, cancel_futures=True)


class RayEngine:
    """Ray: a local instance or a running cluster.

    Ray: ``ray.init()`` of a local instance with ``workers`` CPUs (default: this
    machine's cores) on the loopback interface, or a running cluster at ``address``
    (``ray://host:10001`` or ``host:6379``), with ``workers`` runs in flight (default: the
    cluster's CPUs).
    """

    def __init__(self, workers: int | None = None, address: str | None = None) -> None:
        try:
            import ray
        except ImportError:
            raise EngineError(
                "--engine ray needs Ray, which is not installed: pip install 'naowbc[ray]' "
                "(or use --engine local)"
            ) from None
        self._ray = ray
        try:
            if address is None:
                ray.init(num_cpus=workers or default_workers(), include_dashboard=False,
                         log_to_driver=False, _node_ip_address="127.0.0.1",
                         configure_logging=False)  # fmt: skip
            else:
                ray.init(address=address, log_to_driver=False, configure_logging=False)
        except (ConnectionError, RuntimeError, ValueError) as exc:
            raise EngineError(f"cannot start or reach Ray at {address or 'local'}: {exc}") from None
        self.workers = workers or max(1, int(ray.cluster_resources().get("CPU", 1)))
        self.info = {"engine": "ray", "workers": self.workers, "ray_address": address}
        self._remote: dict[Callable, Any] = {}
        self._pending: list = []

    def submit(self, fn: Callable[[Any], Any], arg: Any) -> object:
        """Start ``fn(arg)`` as a Ray task of one CPU; its object reference."""
        remote = self._remote.get(fn)
        if remote is None:
            remote = self._remote[fn] = self._ray.remote(num_cpus=1)(fn)
        ref = remote.remote(arg)
        self._pending.append(ref)
        return ref

    def next_done(self) -> tuple[object, Any]:
        """Block until a submitted task finishes; (its reference, its result)."""
        (ref,), rest = self._ray.wait(self._pending, num_returns=1)
        self._pending = rest
        return ref, self._ray.get(ref)

    def close(self) -> None:
        """Cancel the pending tasks and shut Ray down."""
        for ref in self._pending:
            self._ray.cancel(ref, force=True)
        self._pending = []
        self._ray.shutdown()


def make_engine(kind: str, workers: int | None, ray_address: str | None = None) -> Engine:
    """``workers`` None: as many as there are CPUs (this machine's, or the Ray cluster's)."""
    if kind == "local":
        return LocalEngine(workers or default_workers())
    if kind == "ray":
        return RayEngine(workers, ray_address)
    raise EngineError(f"engine {kind!r}: one of {', '.join(ENGINES)}")
