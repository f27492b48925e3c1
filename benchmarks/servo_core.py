"""Time the servo math: one Jacobian update (Broyden, LM, RLS) and one controller step.

Targets on the 2-core CI machine: Broyden update <= 20 µs and controller step <= 50 µs, so the
servo math never limits a loop paced by a 33 ms camera frame.

    python benchmarks/servo_core.py [--repeat N]
"""
from __future__ import annotations

import argparse
import timeit

import numpy as np

from uibvs_bt.servo import (BroydenEstimator, ControllerConfig, LevenbergMarquardtEstimator,
                            RLSEstimator, ServoController, point_features)


def per_call_us(fn, number: int, repeat: int) -> float:
    """Best-of-`repeat` mean time per call, in microseconds (best-of rejects scheduler noise)."""
    return min(timeit.repeat(fn, number=number, repeat=repeat)) / number * 1e6


def bench_update(est, J, pairs, number, repeat) -> float:
    est.reset(J)
    i = 0

    def once():
        nonlocal i
        dr, df = pairs[i % len(pairs)]
        i += 1
        est.update(dr, df)
    return per_call_us(once, number, repeat)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    ratios = []
    print(f"{'k':>3} {'m':>3} {'broyden_us':>11} {'lm_us':>9} {'rls_us':>8} {'controller_us':>14}")
    for k, m in [(4, 3), (8, 5)]:
        J = rng.normal(size=(k, m)) * 20
        pairs = [(rng.normal(size=m), rng.normal(size=k)) for _ in range(64)]
        t_b = bench_update(BroydenEstimator(), J, pairs, 20000, args.repeat)
        t_lm = bench_update(LevenbergMarquardtEstimator(), J, pairs, 300, args.repeat)
        t_rls = bench_update(RLSEstimator(), J, pairs, 20000, args.repeat)
        ctl = ServoController(ControllerConfig(max_step=np.ones(m), tolerance=1e-9,
                                               stall_window=10**6, max_ticks=10**9,
                                               divergence_ratio=1e9))
        f = point_features([rng.normal(size=2) for _ in range(k // 2)])
        goal = rng.normal(size=k) * 50
        t_c = per_call_us(lambda: ctl.step(f, goal, J), 20000, args.repeat)
        ratios.append(t_lm / t_b)
        print(f"{k:>3} {m:>3} {t_b:>11.2f} {t_lm:>9.1f} {t_rls:>8.2f} {t_c:>14.2f}")
        print(f"    targets: broyden <= 20 us {'met' if t_b <= 20 else 'MISSED'}, "
              f"controller <= 50 us {'met' if t_c <= 50 else 'MISSED'}")
    print(f"LM/Broyden ratio: {ratios[0]:.1f} (k=4,m=3; {ratios[1]:.1f} at k=8,m=5)")


if __name__ == "__main__":
    main()
