"""Largest kick (same timing) each variant of a kick scenario stands.

Scales the kick's wind-up and swing distances by a factor and bisects on it, per variant:
``python tools/kick_margin.py scenarios/emulated_kick.yaml ekf v6``. Prints the largest
swing that stood and the smallest that fell (bracket width 1 cm of swing unless ``--tol``
says otherwise). A fall is only a fall once the kick is over, so each run lasts the
scenario's kick plus ``--after`` seconds. Runs without recordings, in parallel.

The bisection assumes one threshold: that a kick which stands also stands when smaller.
The balance near the edge need not be monotonic, so check the bracket with ``naowbc run``.
"""

from __future__ import annotations

import argparse
from concurrent.futures import ProcessPoolExecutor

from naowbc.experiment.behaviour import KickTiming
from naowbc.experiment.runner import simulate
from naowbc.scenario import load_scenario_file


def stands(path: str, variant: str | None, scale: float, after_s: float) -> bool:
    sc = load_scenario_file(path).resolve(variant)
    kick = sc.kick.model_copy(
        update={
            "windup_back": sc.kick.windup_back * scale,
            "swing_distance": sc.kick.swing_distance * scale,
        }
    )
    sc = sc.model_copy(
        update={"kick": kick, "duration": KickTiming.from_spec(sc.kick).hold + after_s}
    )
    return simulate(sc).status == "ok"


def margin(
    path: str, variant: str | None, tol_m: float, after_s: float
) -> tuple[float, float, float]:
    swing = load_scenario_file(path).resolve(variant).kick.swing_distance
    lo, hi = 0.0, 1.0
    if stands(path, variant, hi, after_s):
        while stands(path, variant, hi * 1.25, after_s):  # grow until it falls
            hi *= 1.25
        lo, hi = hi, hi * 1.25
    while (hi - lo) * swing > tol_m:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if stands(path, variant, mid, after_s) else (lo, mid)
    return lo, hi, swing


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario")
    parser.add_argument("variants", nargs="*", default=[None])
    parser.add_argument("--tol", type=float, default=0.01, help="bracket width in m of swing")
    parser.add_argument("--after", type=float, default=2.0, help="s simulated after the kick")
    args = parser.parse_args()
    with ProcessPoolExecutor(2) as pool:
        futures = {
            v: pool.submit(margin, args.scenario, v, args.tol, args.after) for v in args.variants
        }
        for variant, fut in futures.items():
            lo, hi, swing = fut.result()
            print(
                f"{variant or 'base'}: stands with a {swing * lo * 100:.1f} cm swing, falls with "
                f"{swing * hi * 100:.1f} cm (scale {lo:.3f} .. {hi:.3f} of the scenario's "
                "wind-up and swing)"
            )


if __name__ == "__main__":
    main()
