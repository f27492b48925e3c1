"""The training settings (`TrainConfig`), and how its pixel settings follow the work size of the
model being trained (`for_work_size`); shared by the batches, the loss, the loop, the model card and
the command line. Why the pixel settings scale as they do: docs/learned.md (work size).
"""
from __future__ import annotations

from dataclasses import asdict, dataclass

from ..model import CROP_JITTER_PX, CROP_SIZE


@dataclass
class TrainConfig:
    keypoints: tuple[str, ...] = ("forceps_tip", "blade_centre")
    seed: int = 0
    coarse_steps: int = 2000
    coarse_batch: int = 32
    fine_steps: int = 1800
    fine_batch: int = 64
    lr: float = 3e-3
    weight_decay: float = 1e-4
    warmup_steps: int = 60
    heatmap_sigma_cells: float = 1.0
    w_point: float = 1.0
    w_heatmap: float = 1.0
    w_presence: float = 1.0
    # pixel settings in work px; None = derived from the work size (`for_work_size`, docs/learned.md)
    crop_jitter_px: float | None = None         # 14 px at 320x240 (CROP_JITTER_PX) x width/320
    recentred_jitter_px: float | None = None    # 4 px at 320x240 x width/320
    fine_centred_frac: float = 0.72     # crops centred near a visible keypoint
    fine_hidden_frac: float = 0.10      # ... near a hidden (occluded) keypoint's projection
    crop_border_px: float = 4.0         # a keypoint closer than this to the crop edge is not scored
    flip_prob: float = 0.5
    threads: int | None = None          # torch CPU threads; 0 = pick 1 or all cores by timing, repeatedly
    fine_window_frac: float = 0.5       # windowed models: fine crops centred near an instance's anchor
    window_radius_px: float | None = None   # ... up to this far (work px), the reach `near` may be off by;
                                            # min(28 x width/320, 36): 28 at 320x240, 36 at 640x480
    window_sep_frac: float = 0.4        # ... and at most this fraction of the way to another instance
    window_absent_px: float | None = None   # no anchor within reach + this = "absent" for the windowed
                                            # channels; reach x 12/28 (12 px at 320x240)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["keypoints"] = list(self.keypoints)
        return d

    def for_work_size(self, work_size) -> "TrainConfig":
        """This config with the pixel settings left at None filled in for a model working at
        `work_size` (W, H); given values are kept (they are work px of that model)."""
        from dataclasses import replace
        s = float(work_size[0]) / REFERENCE_WIDTH
        radius = self.window_radius_px
        if radius is None:
            radius = min(WINDOW_RADIUS_PX * s, WINDOW_RADIUS_MAX_PX)
        return replace(self,
                       crop_jitter_px=CROP_JITTER_PX * s if self.crop_jitter_px is None else self.crop_jitter_px,
                       recentred_jitter_px=4.0 * s if self.recentred_jitter_px is None else self.recentred_jitter_px,
                       window_radius_px=float(radius),
                       window_absent_px=(radius * 12.0 / WINDOW_RADIUS_PX if self.window_absent_px is None
                                         else self.window_absent_px))


REFERENCE_WIDTH = 320           # the pixel defaults of TrainConfig are chosen at 320x240
WINDOW_RADIUS_PX = 28.0         # windowed reach at 320x240 (7 % of the diagonal)
WINDOW_RADIUS_MAX_PX = 0.375 * CROP_SIZE    # 36: a head this far from the crop centre is 12 px inside the crop


__all__ = ["TrainConfig", "REFERENCE_WIDTH", "WINDOW_RADIUS_PX", "WINDOW_RADIUS_MAX_PX"]
