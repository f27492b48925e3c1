"""Noise-aware servoing: σ per feature measured at rest, probe steps checked in noise units,
outlier frames treated as missed frames, and a persistent change (a bumped camera) accepted."""
from __future__ import annotations

import numpy as np
import pytest

from uibvs_bt.servo import (BroydenEstimator, ControllerConfig, FeatureNoise, NoiseAware, Outcome, OutlierGate,
                            Phase, ProbeError, ServoInputError, ServoLoop, point_features)


def test_noise_is_measured_per_feature_with_a_floor():
    rng = np.random.default_rng(0)
    samples = np.column_stack([rng.normal(0, 0.3, 400), rng.normal(5, 1.0, 400), np.full(400, 2.0)])
    noise = FeatureNoise(samples, floor=0.05)
    assert noise.measured[0] == pytest.approx(0.3, rel=0.15) and noise.measured[1] == pytest.approx(1.0, rel=0.15)
    assert noise.sigma[2] == 0.05 and noise.measured[2] == 0.0
    assert noise.snr([0.3 * np.sqrt(2) * 10, 0, 0])[0] == pytest.approx(10.0 * 0.3 / noise.sigma[0])
    with pytest.raises(ServoInputError):
        FeatureNoise(samples[:1])


def test_an_isolated_jump_is_an_outlier_two_in_a_row_are_a_real_change():
    gate = OutlierGate(FeatureNoise(np.array([[0.0, 0.0], [0.2, 0.2], [0.0, 0.1]]), 0.1), outlier_snr=12.0)
    for _ in range(5):
        assert not gate.is_outlier([0.1, -0.1])
    assert gate.is_outlier([50.0, 0.0])            # a 50 px jump
    assert not gate.is_outlier([0.1, 0.0])         # back to normal
    assert gate.is_outlier([30.0, 0.0])            # the camera was bumped ...
    assert not gate.is_outlier([30.0, 0.0])        # ... and stays so: accepted
    assert gate.outliers == 2


def test_noise_aware_settings_are_checked():
    with pytest.raises(ServoInputError):
        NoiseAware(rest_frames=1)
    with pytest.raises(ServoInputError):
        NoiseAware(floor=0.0)


class LinearCamera:
    """f = A r + noise, with an optional jump on chosen ticks (a test double for a detector)."""

    def __init__(self, A, sigma, seed):
        self.A, self.sigma, self.rng = np.asarray(A, float), sigma, np.random.default_rng(seed)

    def features(self, r, jump=0.0):
        f = self.A @ r + self.rng.normal(0, self.sigma, self.A.shape[0])
        f[0] += jump
        return point_features([f.reshape(-1, 2)], names=("cam",), points_per_camera=self.A.shape[0] // 2)


def drive(loop, camera, r0, jumps=(), ticks=800):
    r = np.array(r0, dtype=float)
    phases = []
    for t in range(ticks):
        tick = loop.tick(r, camera.features(r, 80.0 if t in jumps else 0.0))
        phases.append((tick.phase, tick.reason))
        if tick.outcome.finished:
            return tick, r, phases
        if tick.target is not None:
            r = tick.target                         # an ideal robot: there at once
    return tick, r, phases


def test_a_probe_step_too_small_for_the_noise_is_grown_and_the_servo_converges():
    """Axis 1 moves the features 1 px per unit; a 1-unit probe step changes them ~2 px, less than
    10 σ·√2 = 4.2 px at 0.3 px noise, so the probe grows that step before servoing."""
    A = np.array([[20.0, 0.0], [0.0, 1.0], [5.0, 0.2], [0.0, 1.2]])
    camera = LinearCamera(A, 0.3, seed=1)
    goal = A @ np.array([3.0, 40.0])
    loop = ServoLoop(goal, BroydenEstimator(), ControllerConfig(max_step=np.full(2, 5.0), tolerance=2.0),
                     probe_steps=[1.0, 1.0], probe_settle_ticks=0, noise_aware=NoiseAware())
    tick, r, phases = drive(loop, camera, [0.0, 0.0])
    assert phases[0][0] is Phase.RESTING and "measuring the feature noise" in phases[0][1]
    assert loop.noise is not None and np.all(loop.noise.measured < 0.6)
    assert tick.outcome is Outcome.CONVERGED
    assert np.allclose(r, [3.0, 40.0], atol=2.0)


def test_without_a_noise_model_the_same_probe_is_not_grown():
    A = np.array([[20.0, 0.0], [0.0, 1.0], [5.0, 0.2], [0.0, 1.2]])
    from uibvs_bt.servo import ProbeStepper
    for noise, grown in ((None, False), (FeatureNoise(np.random.default_rng(0).normal(0, 0.3, (5, 4)), 0.05), True)):
        stepper = ProbeStepper([0.0, 0.0], [1.0, 1.0], settle_ticks=0, noise=noise, min_snr=10.0)
        while (target := stepper.next_target()) is not None:
            stepper.record(target, LinearCamera(A, 0.0, 0).features(target))
        assert bool(stepper.steps[1] > 1.0) is grown


def test_an_outlier_frame_moves_nothing_and_teaches_j_nothing():
    A = np.array([[20.0, 0.0], [0.0, 15.0], [5.0, 2.0], [1.0, 12.0]])
    camera = LinearCamera(A, 0.2, seed=2)
    loop = ServoLoop(A @ np.array([10.0, 10.0]), BroydenEstimator(), ControllerConfig(max_step=np.full(2, 0.5)),
                     probe_steps=[0.5, 0.5], probe_settle_ticks=0, noise_aware=NoiseAware(), coast_when_lost=False)
    r = np.zeros(2)
    jump_at, seen = None, []
    for t in range(400):
        jump = 80.0 if loop.phase is Phase.SERVOING and jump_at is None and len(seen) > 10 else 0.0
        before = loop.J.copy() if loop.estimator.initialised else None
        tick = loop.tick(r, camera.features(r, jump))
        if jump:
            jump_at = t
            assert tick.target is None and "outlier frame" in tick.reason
            assert np.array_equal(loop.J, before)
        if loop.phase is Phase.SERVOING:
            seen.append(t)
        if tick.outcome.finished:
            break
        if tick.target is not None:
            r = tick.target
    assert jump_at is not None and tick.outcome is Outcome.CONVERGED


def test_a_probe_that_cannot_beat_the_noise_says_so():
    from uibvs_bt.servo import ProbeStepper
    noise = FeatureNoise(np.random.default_rng(0).normal(0, 3.0, (5, 2)), 0.05)
    stepper = ProbeStepper([0.0], [1.0], settle_ticks=0, noise=noise, min_snr=10.0, max_growth=2.0)
    while (target := stepper.next_target()) is not None:
        stepper.record(target, point_features([np.array([[2.0 * target[0], 0.0]])], names=("c",)))
    with pytest.raises(ProbeError, match="no feature changed by 10 noise units"):
        stepper.jacobian()
