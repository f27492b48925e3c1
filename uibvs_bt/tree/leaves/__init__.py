"""Built-in leaves. Each is a py_trees Behaviour doing one tick of work per tick, never blocking.

One concept per module: base (the `Leaf` class and shared parameters), sources (detections →
features), detect (detect, image_goal), jacobian (init_jacobian), drive (one servo tick on the rig), servo
(point/orientation servos), shadow (shadow servo), motion (store/move/wait), screw (turn_screw).
Everything is importable from here, which is also what the entry points in pyproject.toml name.
"""
from .base import AxesLeaf, Leaf, LeafError, ServoParams, Step, per_axis, probe_steps, servo_speed
from .detect import Detect, ImageGoal
from .drive import ServoDrive
from .jacobian import InitJacobian
from .motion import MoveRelative, MoveTo, StoreJoints, Wait
from .screw import TurnScrew
from .servo import ImageServo, OrientationServo, PointServo
from .shadow import ShadowServo
from .sources import FeatureKind, FeatureSource, ShadowDistanceSource

__all__ = [
    "AxesLeaf", "Leaf", "LeafError", "ServoParams", "Step", "per_axis", "probe_steps", "servo_speed",
    "Detect", "ImageGoal", "ServoDrive", "InitJacobian", "MoveRelative", "MoveTo", "StoreJoints", "Wait",
    "TurnScrew", "ImageServo", "OrientationServo", "PointServo", "ShadowServo", "FeatureKind",
    "FeatureSource", "ShadowDistanceSource",
]
