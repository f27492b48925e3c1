"""The servo core's frame-by-frame probe (shared by ServoLoop and init_jacobian), the line fit of
the shadow servo's final move, and the orientation-form conversions."""
import numpy as np
import pytest

from uibvs_bt.servo import (Features, ProbeError, ProbeStep, ProbeStepper, ProbeWait, fit_line,
                            form_angle, form_magnitude)


def seen(values):
    values = np.asarray(values, dtype=float)
    return Features(values, (values.size,), ("cam",))


def unseen(size):
    return Features(np.full(size, np.nan), (size,), ("cam",), ("cam",))


def test_stepper_waits_for_the_robot_then_settle_frames():
    stepper = ProbeStepper([0.0, 0.0], steps=1.0, settle_ticks=2)
    assert stepper.wait(settled=False) is ProbeWait.MOVING
    assert stepper.wait(settled=True) is ProbeWait.SETTLING
    assert stepper.wait(settled=True) is ProbeWait.SETTLING
    assert stepper.wait(settled=False) is ProbeWait.MOVING      # moved again: start over
    assert stepper.wait(settled=True) is ProbeWait.SETTLING
    assert stepper.wait(settled=True) is ProbeWait.SETTLING
    assert stepper.wait(settled=True) is None


def test_stepper_records_every_pose_and_gives_the_central_difference():
    A = np.array([[2.0, 0.5], [-1.0, 3.0]])
    stepper = ProbeStepper([1.0, 2.0], steps=[0.5, 0.25], settle_ticks=0)
    steps = []
    while (target := stepper.next_target()) is not None:
        assert stepper.wait(settled=True) is None
        steps.append(stepper.record(target, seen(A @ target)))
    assert steps == [ProbeStep.NEXT] * 3 + [ProbeStep.DONE]
    assert np.allclose(stepper.jacobian(), A)


def test_stepper_without_f0_cannot_do_without_an_unseen_pose():
    stepper = ProbeStepper([0.0], steps=1.0, settle_ticks=0, lost_ticks=1)
    assert stepper.record(stepper.next_target(), unseen(2)) is ProbeStep.WAITING
    assert stepper.record(stepper.next_target(), unseen(2)) is ProbeStep.LOST


def test_stepper_with_f0_falls_back_to_a_one_sided_difference():
    stepper = ProbeStepper([0.0], steps=1.0, settle_ticks=0, lost_ticks=0, f0=[0.0, 0.0])
    assert stepper.record(stepper.next_target(), seen([4.0, 2.0])) is ProbeStep.NEXT
    assert stepper.record(stepper.next_target(), unseen(2)) is ProbeStep.DONE
    assert np.allclose(stepper.jacobian(), [[4.0], [2.0]])


def test_stepper_reports_an_axis_that_barely_changed_the_features():
    stepper = ProbeStepper([0.0], steps=1.0, min_feature_change=1.0, settle_ticks=0)
    while (target := stepper.next_target()) is not None:
        stepper.record(target, seen([0.01 * target[0]]))
    with pytest.raises(ProbeError, match=r"axis 0 .*\(with the step grown 8x to 8\)"):
        stepper.jacobian()


def test_a_probe_step_too_small_for_the_view_is_doubled_until_the_features_change_enough():
    """Axis 1 moves the features 0.3 per unit: a 1-unit step changes them by 0.6 < 2, so that
    axis alone is probed again at 2 and 4 units; J is exact and axis 0 keeps its step."""
    A = np.array([[3.0, 0.0], [0.0, 0.3]])
    stepper = ProbeStepper([10.0, 10.0], steps=1.0, min_feature_change=2.0, settle_ticks=0)
    poses = []
    while (target := stepper.next_target()) is not None:
        poses.append(target - 10.0)
        stepper.record(target, seen(A @ target))
    assert [p.tolist() for p in poses] == [[1, 0], [-1, 0], [0, 1], [0, -1], [0, 2], [0, -2], [0, 4], [0, -4]]
    assert stepper.steps.tolist() == [1.0, 4.0] and stepper.probe.regrown == [1, 1]
    assert np.allclose(stepper.jacobian(), A)


def test_a_probe_does_not_grow_past_its_limit_or_when_the_robot_did_not_move():
    stepper = ProbeStepper([0.0], steps=1.0, min_feature_change=1.0, settle_ticks=0, max_growth=1)
    while (target := stepper.next_target()) is not None:
        stepper.record(target, seen([0.01 * target[0]]))
    assert stepper.steps.tolist() == [1.0]
    stuck = ProbeStepper([0.0], steps=1.0, min_feature_change=1.0, settle_ticks=0)
    while stuck.next_target() is not None:
        stuck.record([0.0], seen([0.0]))              # at a limit: the robot never moved
    with pytest.raises(ProbeError, match="robot moved only 0"):
        stuck.jacobian()


def test_fit_line_finds_the_zero_crossing_and_its_residual():
    x = np.array([10.0, 8.0, 6.0, 4.0, 2.0])
    line = fit_line(x, 3.0 * x - 3.0)
    assert line.slope == pytest.approx(3.0) and line.offset == pytest.approx(-3.0)
    assert line.zero == pytest.approx(1.0) and line.rms == pytest.approx(0.0, abs=1e-9)
    noisy = fit_line(x, 3.0 * x - 3.0 + np.array([0.5, -0.5, 0.5, -0.5, 0.5]))
    assert noisy.rms > 0.4


@pytest.mark.parametrize("form", ["signed", "energy"])
def test_form_angle_inverts_form_magnitude(form):
    angle = np.radians(0.7)
    assert form_angle(form_magnitude(angle, form), form) == pytest.approx(angle)
    assert form_magnitude(angle, "signed") == angle
    assert form_magnitude(angle, "energy") == pytest.approx(1 - np.cos(angle))


def test_a_probe_move_that_never_settles_times_out_instead_of_waiting_forever():
    from uibvs_bt.servo import ProbeTimeout
    stepper = ProbeStepper([0.0], steps=1.0, settle_ticks=0, max_wait=5)
    for _ in range(5):
        assert stepper.wait(settled=False) is ProbeWait.MOVING
    with pytest.raises(ProbeTimeout, match="did not settle at probe pose within 5 frames"):
        stepper.wait(settled=False)
