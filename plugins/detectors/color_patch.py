"""`color_centroid`: the centroid of a colour patch, sub-pixel from coverage-weighted moments."""
from __future__ import annotations

from pydantic import Field

from uibvs_bt.interfaces import Detection, Frame, RigContext, validate_params

from ..geometry.contours import weighted_centroid
from ..geometry.coverage import soft_weights
from ..geometry.masks import Patch
from .common import largest_patch, PatchParams


class ColorPatchCentroid:
    """Centroid (image moments) of the largest patch within an HSV colour range."""

    class Params(PatchParams):
        subpixel: bool = Field(True, description="weight the boundary pixels by their colour-interpolated "
                                                 "coverage (sub-pixel); False = binary-mask moments")

    name = "color_centroid"

    def __init__(self, params=None, context: RigContext | None = None):
        self.params = validate_params(type(self), params)

    def detect(self, frame: Frame) -> Detection:
        patch = largest_patch(frame, self.params, self.name, "colour", margin=4)
        if isinstance(patch, Detection):
            return patch
        c = self._centre(patch)
        if c is None:
            return Detection.not_found(f"{self.name}: empty patch")
        return Detection(True, (c + patch.offset)[None, :])

    def _centre(self, patch: Patch):
        w = soft_weights(patch) if self.params.subpixel else patch.mask
        return weighted_centroid(w)
