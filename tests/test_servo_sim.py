"""The servo core steering the projective simulation, measured against ground truth.

These are the foundation's acceptance figures: point servo on the 3-DoF stage with and without
pixel noise, the 5-DoF UR10 orientation + position servo with both orientation energy forms, and
convergence through a camera bump in the middle of a servo.
"""
import numpy as np
import pytest

from uibvs_bt.servo import Outcome, Phase
from uibvs_experiments.recipes import (angle_deg, detect_goal, orientation_servo, position_servo,
                               stage_point_servo)
from uibvs_sim.worlds.projective import stage_setup, ur10_setup

def test_stage_cameras_are_at_least_45_degrees_apart():
    from uibvs_sim.models.camera import angle_between_optical_axes_deg
    for seed in range(5):
        s = stage_setup(seed=seed)
        assert angle_between_optical_axes_deg(*s.cameras) >= 45


def test_point_servo_stage_noise_free_200_runs():
    results = [stage_point_servo(seed, 0.0) for seed in range(200)]
    good = [r for r in results if r[0].converged and r[1] < 0.5 and r[2] < r[3]]
    errors_mm = np.array([r[2] for r in results])
    print(f"\nstage, no noise: {len(good)}/200 converged < 0.5 px; 3D error mean "
          f"{errors_mm.mean() * 1000:.2f} µm, max {errors_mm.max() * 1000:.2f} µm; "
          f"0.5 px spans {min(r[3] for r in results) * 1000:.1f} µm")
    assert len(good) >= 199


def test_point_servo_stage_with_0_3px_noise_200_runs():
    results = [stage_point_servo(seed, 0.3) for seed in range(200)]
    converged = [r for r in results if r[0].converged]
    errors_mm = np.array([r[2] for r in converged])
    print(f"\nstage, 0.3 px noise: {len(converged)}/200 converged; 3D error mean "
          f"{errors_mm.mean() * 1000:.2f} µm, 95th pct {np.percentile(errors_mm, 95) * 1000:.2f} µm, "
          f"max {errors_mm.max() * 1000:.2f} µm")
    assert len(converged) >= 195
    # noise costs accuracy, but it stays within a few pixels' worth of length
    assert np.percentile(errors_mm, 95) < 4 * min(r[3] for r in results)


@pytest.mark.parametrize("estimator", ["broyden", "lm", "rls"])
def test_every_estimator_servoes_the_stage(estimator):
    results = [stage_point_servo(seed, 0.3, estimator) for seed in range(20)]
    ticks = [r[0].ticks for r in results if r[0].converged]
    errors_um = [r[2] * 1000 for r in results if r[0].converged]
    print(f"\n{estimator}: {len(ticks)}/20 converged, {np.mean(ticks):.0f} ticks mean, "
          f"3D error {np.mean(errors_um):.1f} µm mean")
    assert len(ticks) >= 19


@pytest.mark.parametrize("form", ["signed", "energy"])
def test_ur10_orientation_then_position_servo(form):
    """Orientation servo, point servo, then a second orientation pass with the tip on the goal:
    image angles of two lines through the same 3D point agree in both views only if the lines
    coincide, so the second pass removes the perspective error of the first."""
    first, final_axis, final_tip, ticks = [], [], [], []
    for seed in range(10):
        s = ur10_setup(seed=seed)
        o1 = orientation_servo(s, form)
        first.append(angle_deg(s.arm.tool_axis_world(), s.goal_axis_w))
        p = position_servo(s)
        o2 = orientation_servo(s, form)
        assert o1.converged and p.converged and o2.converged, (seed, o1, p, o2)
        final_axis.append(angle_deg(s.arm.tool_axis_world(), s.goal_axis_w))
        final_tip.append(float(np.linalg.norm(s.arm.tip_world() - s.goal_tip_w)))
        ticks.append(o1.ticks + o2.ticks)
    print(f"\nUR10 {form}: first orientation pass {np.mean(first):.3f}° mean / {np.max(first):.3f}° max, "
          f"final axis {np.mean(final_axis):.4f}° mean / {np.max(final_axis):.4f}° max, "
          f"tip {np.mean(final_tip):.3f} mm mean / {np.max(final_tip):.3f} mm max, "
          f"orientation ticks {np.mean(ticks):.0f} mean")
    assert max(final_axis) < 0.5
    assert max(final_tip) < 0.5


def test_position_servo_survives_camera_bump():
    """Camera 'side' is rotated 5° and shifted 2 cm mid-servo; the goal is re-detected every
    frame (the static goal did not move, only the camera did) and the servo still converges."""
    for seed in range(5):
        s = ur10_setup(seed=seed)
        side = s.camera("side")
        bumped = {}

        def on_tick(n, loop):
            # 5 control ticks after the probe: the tool is on its way, J is being updated
            if not bumped and loop.phase is Phase.SERVOING and loop.controller.ticks == 5:
                before = side.project_ideal(s.goal_tip_w[None])[0][0]
                side.perturb(5.0, axis_cam=(0.0, 1.0, 0.0), translation_w=(20.0, 0.0, 0.0))
                after = side.project_ideal(s.goal_tip_w[None])[0][0]
                bumped.update(tick=n, shift_px=float(np.linalg.norm(after - before)),
                              error_px=float(loop.last.group_errors.max()))
            loop.set_goal(detect_goal(s.cameras, s.goal_tip_w, frames=1))
        run = position_servo(s, on_tick=on_tick)
        err = float(np.linalg.norm(s.arm.tip_world() - s.goal_tip_w))
        print(f"\nbump seed {seed}: image shift {bumped['shift_px']:.0f} px while {bumped['error_px']:.0f} px "
              f"from goal; {run.outcome.value} after {run.ticks} ticks, {run.reinits} re-inits, "
              f"tip error {err:.3f} mm")
        assert bumped["shift_px"] > 50 and bumped["error_px"] > 5      # a real mid-servo bump
        assert run.outcome is Outcome.CONVERGED, (seed, run)
        assert err < 0.5, (seed, err)
