"""Paper's orientation energy E = cos(θ*−θ) − 1 vs the signed wrapped-angle error, on the
projective UR10: orientation servo, point servo, orientation servo again (tip on the goal).

    python benchmarks/orientation_forms.py [--runs N]
"""
from __future__ import annotations

import argparse

import numpy as np

from uibvs_experiments.recipes import angle_deg, orientation_servo, position_servo
from uibvs_sim.worlds.projective import ur10_setup


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=30)
    args = ap.parse_args()
    print(f"{'form':>7} {'converged':>9} {'ticks_1st':>9} {'err_1st_deg':>11} "
          f"{'ticks_2nd':>9} {'err_final_deg':>13} {'err_final_max':>13}")
    for form in ("signed", "energy"):
        ok, t1, e1, t2, e2 = 0, [], [], [], []
        for seed in range(args.runs):
            s = ur10_setup(seed=seed)
            o1 = orientation_servo(s, form)
            e1.append(angle_deg(s.arm.tool_axis_world(), s.goal_axis_w))
            p = position_servo(s)
            o2 = orientation_servo(s, form)
            e2.append(angle_deg(s.arm.tool_axis_world(), s.goal_axis_w))
            t1.append(o1.ticks)
            t2.append(o2.ticks)
            ok += o1.converged and p.converged and o2.converged
        print(f"{form:>7} {ok:>4}/{args.runs:<4} {np.mean(t1):>9.1f} {np.mean(e1):>11.3f} "
              f"{np.mean(t2):>9.1f} {np.mean(e2):>13.4f} {np.max(e2):>13.4f}")


if __name__ == "__main__":
    main()
