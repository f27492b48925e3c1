"""Feature noise, measured at rest, and the tests the servo makes in units of it.

A detector's noise differs per feature (a point seen sharply in one camera, blurred in the
other), so every threshold here is per feature and in noise units ("this change is 10 σ"), not a
norm over the whole feature vector whose meaning changes with the number of features. A change
between two frames carries the noise of both, so it is compared with σ·√2.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import ServoInputError, positive


@dataclass
class NoiseAware:
    """Settings of noise-aware servoing (paper's method unchanged; only its thresholds move).

    rest_frames: frames of the tool at rest, before the probe, to measure σ per feature.
    probe_snr:   a probe axis must change some feature by at least this many σ·√2 (else its step
                 is grown, see `CentralDifferenceProbe`).
    update_snr:  a move predicted to change every feature by less than this many σ·√2 does not
                 update J (it would mostly fit noise).
    outlier_snr: a frame whose prediction error exceeds this many σ·√2 — and 4× the recent typical
                 error — is an outlier: no J update, no control step from it (a missed frame). Two
                 in a row are a real change (a bumped camera) and are accepted.
    floor:       σ never below this (feature units), so a noise-free simulation keeps sane tests;
                 the servo leaves use a tenth of their stop tolerance.
    """

    rest_frames: int = 5
    probe_snr: float = 10.0
    update_snr: float = 3.0
    outlier_snr: float = 12.0
    floor: float = 0.05

    def __post_init__(self) -> None:
        if not isinstance(self.rest_frames, int) or self.rest_frames < 2:
            raise ServoInputError(f"rest_frames: expected an integer >= 2, got {self.rest_frames!r}")
        for name in ("probe_snr", "update_snr", "outlier_snr", "floor"):
            positive(name, getattr(self, name), allow_zero=name != "floor")


class FeatureNoise:
    """σ per feature from frames at rest (samples: n × k), never below `floor`."""

    def __init__(self, samples, floor: float = 0.05):
        x = np.asarray(samples, dtype=float)
        if x.ndim != 2 or x.shape[0] < 2 or not np.all(np.isfinite(x)):
            raise ServoInputError(f"samples: expected >= 2 finite feature vectors, got shape {x.shape}")
        self.mean = x.mean(axis=0)
        self.measured = x.std(axis=0, ddof=1)
        self.sigma = np.maximum(self.measured, float(floor))
        self.frames = x.shape[0]

    def snr(self, change) -> np.ndarray:
        """|change| per feature in units of the noise of a two-frame difference (σ·√2)."""
        return np.abs(np.asarray(change, dtype=float)) / (self.sigma * np.sqrt(2.0))

    def describe(self) -> str:
        return (f"feature noise from {self.frames} frames at rest: σ median {np.median(self.measured):.3g}, "
                f"max {np.max(self.measured):.3g}")


class OutlierGate:
    """Flags a frame whose prediction error stands out from both the noise and the recent typical
    error (nonlinearity makes every error of a long move larger; a jump stands out against it).
    Two flagged frames in a row are accepted: the scene changed, e.g. a camera was bumped."""

    def __init__(self, noise: FeatureNoise, outlier_snr: float, history: int = 10):
        self.noise, self.outlier_snr = noise, float(outlier_snr)
        self._recent: list[float] = []
        self._history = history
        self._flagged = False
        self.outliers = 0

    def is_outlier(self, residual) -> bool:
        worst = float(np.max(self.noise.snr(residual)))
        typical = float(np.median(self._recent)) if self._recent else 0.0
        flagged = worst > max(self.outlier_snr, 4.0 * typical)
        if flagged and not self._flagged:
            self._flagged = True
            self.outliers += 1
            return True
        self._flagged = False
        self._recent = (self._recent + [worst])[-self._history:]
        return False
