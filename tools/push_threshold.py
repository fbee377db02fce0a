"""Smallest push (same direction) at which each variant of a scenario falls.

Scales every push force of the scenario by a factor and bisects on it, per variant:
``python tools/push_threshold.py scenarios/push_15N_20N.yaml cp cp+cam``. Prints the
smallest falling force per push and the largest survived one (bracket width 0.25 N on the
first push unless ``--tol`` says otherwise). Runs without recordings, in parallel.
"""

from __future__ import annotations

import argparse
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from naowbc.experiment.runner import simulate
from naowbc.scenario import load_scenario_file


def falls(path: str, variant: str | None, scale: float) -> bool:
    sc = load_scenario_file(path).resolve(variant)
    pushes = tuple(
        p.model_copy(update={"force": tuple(float(f) * scale for f in p.force)}) for p in sc.pushes
    )
    sc = sc.model_copy(update={"pushes": pushes})
    return simulate(sc).status != "ok"


def threshold(path: str, variant: str | None, tol_n: float) -> tuple[float, float, list]:
    sc = load_scenario_file(path).resolve(variant)
    first = float(np.linalg.norm(sc.pushes[0].force))
    lo, hi = 0.0, 1.0
    while not falls(path, variant, hi):  # grow until it falls
        lo, hi = hi, hi * 1.5
    while (hi - lo) * first > tol_n:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if falls(path, variant, mid) else (mid, hi)
    return lo, hi, [list(np.asarray(p.force)) for p in sc.pushes]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario")
    parser.add_argument("variants", nargs="*", default=[None])
    parser.add_argument("--tol", type=float, default=0.25, help="bracket width in N")
    args = parser.parse_args()
    with ProcessPoolExecutor(2) as pool:
        futures = {v: pool.submit(threshold, args.scenario, v, args.tol) for v in args.variants}
        for variant, fut in futures.items():
            lo, hi, forces = fut.result()
            survived = [np.round(np.asarray(f) * lo, 2).tolist() for f in forces]
            fell = [np.round(np.asarray(f) * hi, 2).tolist() for f in forces]
            print(
                f"{variant or 'base'}: survives {survived} N, falls at {fell} N "
                f"(scale {lo:.3f} .. {hi:.3f} of the scenario's pushes)"
            )


if __name__ == "__main__":
    main()
