"""A tip found as two flank lines meeting (`Wedge`), and the settings the tip finders share
(`WedgeConfig`)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


MIN_EDGE_SIGMA_PX = 0.03   # floor on a flank fit's scatter (sub-pixel edges are not better than this)


@dataclass(frozen=True)
class WedgeConfig:
    hough_rho_px: float = 1.0
    hough_theta_deg: float = 1.0
    hough_min_votes: int = 8
    hough_max_lines: int = 10
    line_tol_px: float = 1.0
    min_flank_points: int = 6
    min_wedge_deg: float = 4.0
    max_wedge_deg: float = 120.0
    max_tip_gap_px: float = 15.0
    exclude_tip_px: float = 8.0
    exclude_tip_gap_frac: float = 0.0   # also exclude this × the apex's gap to the vertex beyond the apex
    exclude_base_frac: float = 0.15
    edge_window_px: float = 5.0
    min_contrast: float = 15.0
    refine_iterations: int = 2
    section_step_px: float = 1.0
    max_tip_std_px: float = 0.5
    min_support_frac: float = 0.2     # lines with less support than this × the best are not flanks
    shaded: bool = True               # coverage from the shaded (chromaticity) model, see mix_coverage


@dataclass
class Wedge:
    """The geometric tip of a wedge: intersection of two refined flank lines (crop coordinates)."""

    vertex: np.ndarray            # (2,)
    pointing: np.ndarray          # unit vector from the wedge's inside towards the vertex
    wedge_deg: float              # angle between the two flanks
    rms_px: tuple[float, float]   # residual of each flank's line fit
    n_points: tuple[int, int]     # sub-pixel edge points used per flank
    apex: np.ndarray              # contour point nearest the vertex (the rounded apex)
    lines: tuple                  # ((point, unit outward normal), ...) per flank
    tip_std_px: float = 0.0       # predicted standard error of the vertex
