"""Plugin factories for the rendered (pybullet TinyRenderer) simulation.

Same convention as `uibvs_sim.plugins`: the robot plugin builds the world, leaves it in
``context.shared["world"]`` and installs a `SimClock`; cameras built after it render that world.
Frames carry the image (what detectors on this rig use) and the ground-truth projections (for
tests and for the `projected_point` cheat detectors).
"""
from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field, PositiveInt

from uibvs_bt.interfaces import Frame, RigContext, validate_params

from .plugins import ProjectiveCameraPlugin, _seed, _WorldRobot

# The rendering stack (pybullet) is imported when a rendered rig is built, not when the registry
# lists plugins.


class RenderedDissectorRobot(_WorldRobot):
    """Rendered micro stage (encoder counts) with forceps, cone, blade and tray; cameras deliver images."""

    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")

        scene: str | None = Field(None, description="scene file (path, or a name in uibvs_sim/scenes); "
                                                    "None = dissector.yaml")
        seed: int | None = Field(None, description="world seed (tip start, sensor noise); None uses the rig's "
                                                   "seed, then 0")
        image_size: tuple[PositiveInt, PositiveInt] = Field((320, 240), description="camera image [width, height] "
                                                                                     "(px)")
        noise_std: float = Field(0.0, ge=0.0, description="Gaussian sensor noise std (0–255 intensity levels)")
        blur_sigma: float = Field(0.0, ge=0.0, description="Gaussian blur sigma (px)")
        k1: float = Field(0.0, description="radial lens distortion k1 of both cameras (normalised coordinates)")
        k2: float = Field(0.0, description="radial lens distortion k2 of both cameras (normalised coordinates)")
        speed_counts_s: float = Field(2000.0, gt=0.0, description="stage speed limit per axis (counts/s; the "
                                                                  "paper's 1–4 mm/s = 2000–8000)")
        supersample: int | None = Field(None, ge=1, le=4, description="render at N× resolution and box-filter "
                                                                      "down; None uses the scene file's")
        frame_rate_hz: float | None = Field(None, gt=0.0, description="camera frame rate = simulated tick rate "
                                                                     "(Hz); None uses the rig's frame_rate_hz")
        realtime_factor: float | None = Field(None, gt=0.0, description="pace the simulation against the wall "
                                                                         "clock (1.0 = real time); None = as fast "
                                                                         "as possible")

    def __init__(self, params=None, context: RigContext | None = None):
        p = validate_params(type(self), params)
        context = RigContext() if context is None else context
        from .dissector import dissector_world
        world = dissector_world(scene=p.scene, seed=_seed(p.seed, context), image_size=tuple(p.image_size),
                                noise_std=p.noise_std, blur_sigma=p.blur_sigma, k1=p.k1, k2=p.k2,
                                speed_counts_s=p.speed_counts_s, supersample=p.supersample)
        self._install(world, context, p.frame_rate_hz, p.realtime_factor)


class RenderedCameraPlugin(ProjectiveCameraPlugin):
    """Camera of a rendered world: frames carry the RGB image and the ground-truth point projections."""

    kind = "rendered"
    robots_hint = "rendered_dissector"

    @staticmethod
    def accepts(world) -> bool:
        return callable(getattr(world, "render", None))

    def grab(self) -> Frame:
        w = self.world
        return Frame(camera=self.name, index=w.frame_index, time_s=w.time_s, image=w.render(self.view),
                     projections=w.project(self.view))


__all__ = ["RenderedDissectorRobot", "RenderedCameraPlugin"]
