"""Unit tests of the servo core: features, Jacobian estimators, probe, control law, bad input."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from hypothesis.extra.numpy import arrays

from uibvs_bt.servo import (AdaptiveGain, BroydenEstimator, CentralDifferenceProbe,
                            ControllerConfig, LevenbergMarquardtEstimator, Outcome, ProbeError,
                            RLSEstimator, ServoController, ServoInputError, ServoLoop,
                            concatenate, damped_pinv, distance_feature, max_step_from_speed,
                            orientation_features, point_features, make_estimator, wrap_angle)


# -- features ---------------------------------------------------------------------------------
def test_point_features_stack_cameras_in_order():
    f = point_features([(1, 2), (3, 4)], names=["overhead", "side"])
    assert np.array_equal(f.values, [1, 2, 3, 4])
    assert f.group_sizes == (2, 2) and f.complete
    assert np.allclose(f.group_errors(np.array([1, 2, 6, 8])), [0, 5])


def test_missing_point_is_reported_not_zeroed():
    f = point_features([(1, 2), None], names=["overhead", "side"])
    assert f.missing == ("side",) and not f.complete
    assert np.all(np.isnan(f.values[2:])) and np.array_equal(f.values[:2], [1, 2])
    f2 = point_features([(np.nan, 2), (3, 4)])
    assert f2.missing == ("camera0",)


def test_point_features_bad_shapes():
    with pytest.raises(ServoInputError, match=r"pixels\[1\]"):
        point_features([(1, 2), (3, 4, 5)])
    with pytest.raises(ServoInputError, match="pixels"):
        point_features([])
    with pytest.raises(ServoInputError, match="infinite"):
        point_features([(np.inf, 2)])
    with pytest.raises(ServoInputError, match="names"):
        point_features([(1, 2)], names=["a", "b"])


def test_orientation_forms_zero_at_goal_and_signed_sign():
    goal = [[0.3], [1.2]]
    for form in ("signed", "energy"):
        f = orientation_features([[0.3], [1.2]], goal, form=form)
        assert np.allclose(f.values, 0)
    s = orientation_features([[0.4], [1.1]], goal, form="signed").values
    assert np.allclose(s, [0.1, -0.1])
    e = orientation_features([[0.4], [1.1]], goal, form="energy").values
    assert np.allclose(e, np.cos(0.1) - 1)          # even: same for ±0.1
    # wrap-around: 179° vs −179° is a 2° error, not 358°
    w = orientation_features([[np.radians(179)]], [[np.radians(-179)]], form="signed").values
    assert np.allclose(np.degrees(w), 358 - 360)
    # undirected lines: period π
    w = orientation_features([[np.pi - 0.01]], [[0.0]], form="signed", period=np.pi).values
    assert np.allclose(w, -0.01)


def test_orientation_bad_input():
    with pytest.raises(ServoInputError, match="form"):
        orientation_features([[0.1]], [[0.0]], form="cosine")
    with pytest.raises(ServoInputError, match="goal_angles"):
        orientation_features([[0.1]], [[np.nan]])
    with pytest.raises(ServoInputError, match="angles"):
        orientation_features([[0.1], [0.2]], [[0.0]])
    assert orientation_features([None], [[0.0]]).missing == ("camera0",)


def test_distance_feature():
    f = distance_feature((0, 0), (3, 4), name="side")
    assert f.values[0] == 5 and f.group_names == ("side",)
    assert distance_feature(None, (3, 4)).missing == ("camera0",)
    both = concatenate(point_features([(1, 1)]), distance_feature((0, 0), (0, 2)))
    assert both.size == 3 and both.group_sizes == (2, 1)


def test_wrap_angle_range():
    x = np.linspace(-20, 20, 101)
    w = wrap_angle(x)
    assert np.all(w >= -np.pi) and np.all(w < np.pi) and np.allclose(np.sin(w), np.sin(x))


# -- Jacobian estimators -------------------------------------------------------------------------
finite = st.floats(-10, 10, allow_nan=False, width=64)


@st.composite
def update_case(draw):
    k = draw(st.integers(1, 8))
    m = draw(st.integers(1, min(k, 6)))
    J = draw(arrays(float, (k, m), elements=finite))
    dr = draw(arrays(float, (m,), elements=finite))
    df = draw(arrays(float, (k,), elements=finite))
    return J, dr, df


@settings(max_examples=200, deadline=None)
@given(update_case())
def test_lm_update_equals_broyden(case):
    """Paper's LM formulation ≡ the closed-form Broyden update (1e-8 relative)."""
    J, dr, df = case
    if not np.any(J) or np.linalg.norm(dr) < 1e-3:
        return
    b, lm = BroydenEstimator(), LevenbergMarquardtEstimator()
    b.reset(J)
    lm.reset(J)
    assert b.update(dr, df) and lm.update(dr, df)
    # relative to the matrices involved (with a floor: subnormal entries have no relative precision)
    scale = max(np.abs(b.J).max(), np.abs(J).max(), 1e-12)
    assert np.abs(b.J - lm.J).max() / scale <= 1e-8


def test_broyden_explains_last_move_and_is_minimal_change():
    rng = np.random.default_rng(1)
    J = rng.normal(size=(4, 3))
    dr, df = rng.normal(size=3), rng.normal(size=4)
    est = BroydenEstimator()
    est.reset(J)
    est.update(dr, df)
    assert np.allclose(est.J @ dr, df)
    # change is rank one along dr: any direction orthogonal to dr is unaffected
    ortho = np.cross(dr, rng.normal(size=3))
    assert np.allclose(est.J @ ortho, J @ ortho)


def test_rls_recovers_constant_jacobian_from_random_moves():
    rng = np.random.default_rng(2)
    J_true = rng.normal(size=(4, 3)) * 50
    est = RLSEstimator(forgetting=0.98)
    est.reset(J_true + rng.normal(size=(4, 3)) * 20, step_scale=np.ones(3))
    for _ in range(40):
        dr = rng.normal(size=3)
        est.update(dr, J_true @ dr)
    # the prior (weight λ^n/P0) fades; 40 exact observations leave < 0.1 % error
    assert np.abs(est.J - J_true).max() < 1e-3 * np.abs(J_true).max()


def test_updates_skip_tiny_moves_and_outliers():
    J = np.eye(2) * 10
    est = BroydenEstimator(min_step=0.5, max_residual=5.0)
    est.reset(J)
    assert not est.update([0.1, 0.0], [3.0, 0.0])          # too small
    assert not est.update([1.0, 0.0], [100.0, 0.0])        # residual 90 > 5
    assert est.update([1.0, 0.0], [12.0, 0.0])
    assert est.updates_applied == 1 and est.updates_skipped == 2
    assert not est.update([0.0, 0.0], [1.0, 1.0])          # zero move never divides by zero


@pytest.mark.parametrize("name", ["broyden", "lm", "rls"])
def test_estimator_bad_input(name):
    est = make_estimator(name)
    with pytest.raises(ServoInputError, match="no Jacobian"):
        est.update([1, 0], [1, 0])
    with pytest.raises(ServoInputError, match="J0"):
        est.reset(np.zeros((2, 2)))
    with pytest.raises(ServoInputError, match="J0"):
        est.reset(np.ones((2, 3)))       # fewer features than axes
    with pytest.raises(ServoInputError, match="J0"):
        est.reset([[1.0, np.nan], [0, 1]])
    est.reset(np.eye(2))
    with pytest.raises(ServoInputError, match="dr"):
        est.update([1, 0, 0], [1, 0])
    with pytest.raises(ServoInputError, match="df"):
        est.update([1, 0], [np.nan, 0])
    with pytest.raises(ServoInputError, match="estimator"):
        make_estimator("kalman")


def test_estimator_parameter_validation():
    with pytest.raises(ServoInputError, match="alpha"):
        BroydenEstimator(alpha=1.5)
    with pytest.raises(ServoInputError, match="forgetting"):
        RLSEstimator(forgetting=0.0)
    with pytest.raises(ServoInputError, match="min_step"):
        BroydenEstimator(min_step=-1)


# -- central-difference probe ------------------------------------------------------------------
def run_probe(probe, f_of_r):
    while (t := probe.next_target()) is not None:
        probe.record(t, f_of_r(t))
    return probe.jacobian()


def test_probe_recovers_linear_jacobian_and_asks_2m_moves():
    A = np.array([[2.0, 0.5, 0], [0, 1, 3], [1, 1, 1], [0.2, 0, -4]])
    probe = CentralDifferenceProbe([10, 20, 30], steps=[1, 2, 0.5])
    assert probe.moves_total == 6
    J = run_probe(probe, lambda r: A @ r + 7)
    assert np.allclose(J, A)


def test_probe_central_difference_cancels_curvature():
    f = lambda r: np.array([r[0] ** 2, r[0] * r[1], np.sin(r[1])])     # noqa: E731
    probe = CentralDifferenceProbe([1.0, 0.5], steps=1e-3, min_feature_change=0.0)
    J = run_probe(probe, f)
    assert np.allclose(J, [[2, 0], [0.5, 1], [0, np.cos(0.5)]], atol=1e-6)


def test_probe_too_small_motion_raises_naming_axis():
    A = np.array([[1.0, 0.0], [0.0, 1e-4]])
    probe = CentralDifferenceProbe([0, 0], steps=1.0, min_feature_change=0.5)
    with pytest.raises(ProbeError, match="axis 1") as ei:
        run_probe(probe, lambda r: A @ r)
    assert ei.value.axis == 1


def test_probe_uses_measured_displacement_and_detects_blocked_axis():
    probe = CentralDifferenceProbe([0, 0], steps=1.0)
    A = np.diag([5.0, 5.0])
    # the robot only reaches half of each probe step: slope must still be right
    while (t := probe.next_target()) is not None:
        probe.record(t * 0.5, A @ (t * 0.5))
    assert np.allclose(probe.jacobian(), A)
    blocked = CentralDifferenceProbe([0, 0], steps=1.0)
    while (t := blocked.next_target()) is not None:
        r = np.array([t[0], 0.0])                   # axis 1 does not move at all
        blocked.record(r, A @ r)
    with pytest.raises(ProbeError, match="axis 1.*moved only"):
        blocked.jacobian()


def test_probe_bad_input():
    with pytest.raises(ServoInputError, match="steps"):
        CentralDifferenceProbe([0, 0], steps=[1, 0])
    with pytest.raises(ServoInputError, match="steps"):
        CentralDifferenceProbe([0, 0], steps=-1)
    with pytest.raises(ServoInputError, match="r0"):
        CentralDifferenceProbe([0, np.nan], steps=1)
    p = CentralDifferenceProbe([0, 0], steps=1)
    with pytest.raises(ServoInputError, match="jacobian"):
        p.jacobian()
    p.record([1, 0], [1, 2, 3])
    with pytest.raises(ServoInputError, match="features"):
        p.record([-1, 0], [1, 2])


# -- control law -----------------------------------------------------------------------------
def test_damped_pinv_matches_pinv_and_bounds_singular():
    rng = np.random.default_rng(3)
    J = rng.normal(size=(6, 3))
    assert np.allclose(damped_pinv(J), np.linalg.pinv(J))
    S = np.array([[1.0, 1.0], [1.0, 1.0 + 1e-12], [0, 0]])
    assert np.all(np.isfinite(damped_pinv(S, 1e-3)))
    assert np.abs(damped_pinv(S, 1e-3)).max() < 1e4
    with pytest.raises(ServoInputError, match="zero"):
        damped_pinv(np.zeros((2, 2)))
    with pytest.raises(ServoInputError, match="damping"):
        damped_pinv(J, -1)


def config(**kw):
    base = dict(max_step=max_step_from_speed([100, 100], 0.1), tolerance=0.5)
    base.update(kw)
    return ControllerConfig(**base)


def test_control_step_direction_gain_and_clamp():
    J = np.diag([2.0, 4.0])
    ctl = ServoController(config(gain=0.5))
    step = ctl.step(point_features([(0, 0)]), [4, 8], J)
    assert step.outcome is Outcome.RUNNING and np.allclose(step.step, [1, 1])
    ctl = ServoController(config(gain=1.0, max_step=[1.0, 10.0]))
    step = ctl.step(point_features([(0, 0)]), [40, 8], J)      # wants [20, 2]
    assert step.clamped and np.allclose(step.step, [1.0, 0.1])   # direction kept


def test_controller_converges_only_after_settle_ticks():
    ctl = ServoController(config(settle_ticks=3))
    J = np.eye(2)
    outs = [ctl.step(point_features([(0.1, 0)]), [0, 0], J).outcome for _ in range(3)]
    assert outs == [Outcome.RUNNING, Outcome.RUNNING, Outcome.CONVERGED]


def test_controller_stall_divergence_lost_budget():
    J = np.eye(2)
    ctl = ServoController(config(stall_window=5))
    outs = [ctl.step(point_features([(10, 0)]), [0, 0], J).outcome for _ in range(7)]
    assert outs[-1] is Outcome.STALLED
    ctl = ServoController(config(divergence_ratio=2.0))
    ctl.step(point_features([(10, 0)]), [0, 0], J)
    assert ctl.step(point_features([(25, 0)]), [0, 0], J).outcome is Outcome.DIVERGED
    ctl = ServoController(config(lost_ticks=2))
    outs = [ctl.step(point_features([None]), [0, 0], J).outcome for _ in range(3)]
    assert outs == [Outcome.RUNNING, Outcome.RUNNING, Outcome.LOST]
    ctl = ServoController(config(max_ticks=3, stall_window=100))
    outs = [ctl.step(point_features([(10 - i, 0)]), [0, 0], J).outcome for i in range(4)]
    assert outs[-1] is Outcome.BUDGET_EXCEEDED


def test_lost_step_never_moves():
    ctl = ServoController(config(lost_ticks=5))
    step = ctl.step(point_features([None]), [0, 0], np.eye(2))
    assert np.array_equal(step.step, [0, 0])


def _servoing_loop(coast: bool) -> ServoLoop:
    loop = ServoLoop([0.0, 0.0], BroydenEstimator(), config(lost_ticks=2, gain=1.0, max_step=[1.0, 1.0]),
                     probe_steps=[1.0, 1.0], J0=np.eye(2), coast_when_lost=coast)
    first = loop.tick(np.zeros(2), point_features([(5.0, 0.0)]))
    assert first.outcome is Outcome.RUNNING and np.allclose(first.target, [-1.0, 0.0])
    return loop


def test_loop_coasts_through_lost_ticks_then_reports_lost():
    """With coast_when_lost, a missing feature repeats the last step (≤ lost_ticks), then LOST."""
    loop = _servoing_loop(coast=True)
    r = np.array([-1.0, 0.0])
    for _ in range(2):
        t = loop.tick(r, point_features([None]))
        assert t.outcome is Outcome.RUNNING and np.allclose(t.target, r + [-1.0, 0.0])
        assert "coasting" in t.reason
        r = t.target
    assert loop.tick(r, point_features([None])).outcome is Outcome.LOST


def test_loop_past_the_coasting_ticks_holds_still_waits_and_resumes_or_reports_lost():
    """hold_ticks: after lost_ticks of coasting the loop asks for the robot to be stopped and
    waits (no target) for the feature to come back; back in time it servos on, else LOST."""
    def lose(ticks: int):
        loop = ServoLoop([0.0, 0.0], BroydenEstimator(),
                         config(lost_ticks=2, hold_ticks=3, gain=1.0, max_step=[1.0, 1.0]),
                         probe_steps=[1.0, 1.0], J0=np.eye(2), coast_when_lost=True)
        loop.tick(np.zeros(2), point_features([(5.0, 0.0)]))
        return loop, [loop.tick(np.array([-1.0, 0.0]), point_features([None])) for _ in range(ticks)]

    loop, ticks = lose(5)
    assert [t.target is not None for t in ticks] == [True, True, False, False, False]   # coast, then hold
    assert [t.hold for t in ticks] == [False, False, True, True, True]
    assert all(t.outcome is Outcome.RUNNING for t in ticks) and "holding still" in ticks[-1].reason
    back = loop.tick(np.array([-3.0, 0.0]), point_features([(2.0, 0.0)]))
    assert back.outcome is Outcome.RUNNING and not back.hold and back.target[0] < -3.0     # on, towards 0
    _, ticks = lose(6)
    assert ticks[-1].outcome is Outcome.LOST and not ticks[-1].hold


def test_loop_without_coasting_holds_while_lost():
    loop = _servoing_loop(coast=False)
    t = loop.tick(np.array([-1.0, 0.0]), point_features([None]))
    assert t.outcome is Outcome.RUNNING and t.target is None and "coasting" not in t.reason


def test_adaptive_gain_shape():
    g = AdaptiveGain(at_zero=1.0, at_infinity=0.2, slope=0.1)
    assert np.isclose(g(0), 1.0) and g(1e6) == pytest.approx(0.2) and g(5) < g(1)
    with pytest.raises(ServoInputError, match="at_infinity"):
        AdaptiveGain(at_zero=0.1, at_infinity=0.5)


@pytest.mark.parametrize("kw,name", [
    (dict(gain=-0.5), "gain"), (dict(tolerance=-1), "tolerance"), (dict(tolerance=0), "tolerance"),
    (dict(max_step=[0, 1]), "max_step"), (dict(max_step=[np.nan, 1]), "max_step"),
    (dict(settle_ticks=0), "settle_ticks"), (dict(damping=-1), "damping"),
    (dict(stall_ratio=1.5), "stall_ratio"), (dict(divergence_ratio=0.5), "divergence_ratio"),
    (dict(lost_ticks=-1), "lost_ticks"),
])
def test_controller_config_bad_values(kw, name):
    with pytest.raises(ServoInputError, match=name):
        config(**kw)


def test_controller_step_bad_input():
    ctl = ServoController(config())
    f = point_features([(0, 0)])
    with pytest.raises(ServoInputError, match="J"):
        ctl.step(f, [1, 1], np.eye(3))
    with pytest.raises(ServoInputError, match="goal"):
        ctl.step(f, [np.nan, 1], np.eye(2))
    with pytest.raises(ServoInputError, match="J"):
        ctl.step(f, [1, 1], [[np.inf, 0], [0, 1]])
    with pytest.raises(ServoInputError, match="speed_limits"):
        max_step_from_speed([1, 0], 0.1)
    with pytest.raises(ServoInputError, match="tick_period_s"):
        max_step_from_speed([1, 1], 0)


@settings(max_examples=100, deadline=None)
@given(arrays(float, (4, 2), elements=st.floats(-1e6, 1e6, allow_nan=False)),
       arrays(float, (4,), elements=st.floats(-1e6, 1e6, allow_nan=False)))
def test_control_step_is_always_finite_and_within_limits(J, f):
    """No Jacobian or feature value (finite) can make the controller emit NaN/inf or exceed limits."""
    ctl = ServoController(config(max_step=[2.0, 3.0], damping=1e-3))
    try:
        step = ctl.step(point_features([f[:2], f[2:]]), np.zeros(4), J)
    except ServoInputError:
        return                                   # an all-zero J is refused, not stepped
    assert np.all(np.isfinite(step.step))
    assert np.all(np.abs(step.step) <= np.array([2.0, 3.0]) * (1 + 1e-12))


# -- servo loop on a linear plant -----------------------------------------------------------------
def test_loop_probes_then_converges_on_linear_plant():
    A = np.array([[3.0, 0.2], [-0.5, 2.0], [1.0, 1.0], [0.0, -2.5]])
    goal_r = np.array([5.0, -3.0])
    goal = A @ goal_r
    loop = ServoLoop(goal, BroydenEstimator(), config(tolerance=0.01, gain=0.8),
                     probe_steps=0.5, probe_settle_ticks=0)
    r = np.zeros(2)
    for _ in range(200):
        f = A @ r
        t = loop.tick(r, point_features([f[:2], f[2:]]))
        if t.outcome.finished:
            break
        if t.target is not None:
            r = t.target                      # ideal robot: arrives within the tick
    assert t.outcome is Outcome.CONVERGED
    assert np.allclose(r, goal_r, atol=0.01)


def test_loop_reinitialises_on_stall_then_gives_up():
    # J0 given wrong sign: the servo runs away, diverges, re-probes and then converges.
    A = np.eye(2) * 4
    goal = np.array([8.0, 8.0])
    loop = ServoLoop(goal, BroydenEstimator(min_step=10.0), config(tolerance=0.05, gain=0.5),
                     probe_steps=0.5, J0=-A, max_reinits=1, probe_settle_ticks=0)
    r = np.zeros(2)
    reasons = []
    for _ in range(500):
        t = loop.tick(r, point_features([A @ r]))
        reasons.append(t.reason)
        if t.outcome.finished:
            break
        if t.target is not None:
            r = t.target
    assert any("re-initialising" in x for x in reasons)
    assert t.outcome is Outcome.CONVERGED and loop.reinits == 1


def _run_on_plant(loop, A, r, hidden, max_ticks=300):
    """Ideal robot on f = A r; the features are unseen wherever hidden(r, tick) says so."""
    reasons = []
    for k in range(max_ticks):
        f = A @ r
        groups = [f[i:i + 2] for i in range(0, f.size, 2)]
        if hidden(r, k):
            groups[-1] = None                  # the last camera does not see the tool
        t = loop.tick(r, point_features(groups))
        reasons.append(t.reason)
        if t.outcome.finished:
            return t, r, reasons
        if t.target is not None:
            r = t.target
    raise AssertionError("the loop did not finish")


def test_a_probe_pose_that_hides_the_tool_falls_back_to_a_one_sided_difference():
    """Re-probing with the tool on the goal can push it into the goal object (EXP-2: the tip 5 mm
    inside the screw head at the -z pose): that axis uses the seen pose and the centre, and the
    robot goes back to the centre before servoing on."""
    A = np.array([[3.0, 0.0, 2.0], [0.0, 2.0, 3.0], [1.0, -1.0, 0.5], [0.5, 1.0, -2.0]])
    goal_r = np.array([1.0, 2.0, 0.0])
    loop = ServoLoop(A @ goal_r, BroydenEstimator(), config(tolerance=0.01, gain=0.8, max_step=[1.0] * 3,
                                                            lost_ticks=3),
                     probe_steps=0.5, probe_settle_ticks=0)
    start = np.array([1.2, 1.9, 0.0])
    t, r, reasons = _run_on_plant(loop, A, start.copy(), lambda r, k: r[2] < start[2] - 0.25)
    assert t.outcome is Outcome.CONVERGED and np.allclose(A @ r, A @ goal_r, atol=0.02)
    assert sum("probe move 6" in x and "waiting" in x for x in reasons) == 3      # lost_ticks frames
    assert any("back to where the features were seen" in x for x in reasons)
    np.testing.assert_allclose(loop.J[:, 2], A[:, 2], rtol=0.05)   # slope from the one-sided pair


def test_a_probe_dropout_is_waited_out_and_both_unseen_poses_of_an_axis_are_lost():
    A = np.array([[3.0, 0.0], [0.0, 2.0]])
    loop = ServoLoop(A @ [1.0, 1.0], BroydenEstimator(), config(tolerance=0.01, lost_ticks=2),
                     probe_steps=0.5, probe_settle_ticks=0)
    t, _, reasons = _run_on_plant(loop, A, np.zeros(2), lambda r, k: k in (2, 3))   # two frames drop out
    assert t.outcome is Outcome.CONVERGED and sum("waiting" in x for x in reasons) == 2
    np.testing.assert_allclose(loop.J, A, atol=1e-9)          # a linear plant: the probe and secants are exact
    lost = ServoLoop(A @ [1.0, 1.0], BroydenEstimator(), config(lost_ticks=1), probe_steps=0.5,
                     probe_settle_ticks=0)
    t, _, _ = _run_on_plant(lost, A, np.zeros(2), lambda r, k: abs(r[1]) > 0.25)      # ±y both hidden
    assert t.outcome is Outcome.LOST and "probe move 4" in t.reason


def test_loop_bad_input():
    with pytest.raises(ServoInputError, match="probe_steps"):
        ServoLoop([0, 0], BroydenEstimator(), config(), probe_steps=0)
    with pytest.raises(ServoInputError, match="max_reinits"):
        ServoLoop([0, 0], BroydenEstimator(), config(), probe_steps=1, max_reinits=-1)
    loop = ServoLoop([0, 0], BroydenEstimator(), config(), probe_steps=1)
    with pytest.raises(ServoInputError, match="features"):
        loop.tick([0, 0], point_features([(0, 0), (1, 1)]))
    with pytest.raises(ServoInputError, match="r"):
        loop.tick([0, np.nan], point_features([(0, 0)]))
