"""Servo math core (numpy/scipy only): features, Jacobian estimation, probe, control law, servo loop.

Vectors in, vectors out: nothing here knows about py_trees, YAML, images or robots, so it can be
used on its own from a notebook::

    from uibvs_bt.servo import point_features, ServoLoop, BroydenEstimator, ControllerConfig
"""
from .controller import (AdaptiveGain, ControllerConfig, ControlStep, Outcome, ServoController,
                         damped_pinv, max_step_from_speed)
from .errors import ProbeError, ServoInputError
from .features import (ORIENTATION_FORMS, Features, concatenate, distance_feature, energy_form,
                       form_angle, form_magnitude, orientation_features, point_features, signed_form,
                       wrap_angle)
from .fit import LineFit, fit_line
from .jacobian import (ESTIMATORS, BroydenEstimator, CentralDifferenceProbe, JacobianEstimator,
                       LevenbergMarquardtEstimator, RLSEstimator, make_estimator)
from .loop import LoopTick, Phase, ServoLoop
from .noise import FeatureNoise, NoiseAware, OutlierGate
from .probe import ProbeStep, ProbeStepper, ProbeTimeout, ProbeWait

__all__ = [
    "AdaptiveGain", "ControllerConfig", "ControlStep", "Outcome", "ServoController", "damped_pinv",
    "max_step_from_speed", "ProbeError", "ServoInputError", "ORIENTATION_FORMS", "Features",
    "concatenate", "distance_feature", "energy_form", "orientation_features", "point_features",
    "signed_form", "wrap_angle", "ESTIMATORS", "BroydenEstimator", "CentralDifferenceProbe",
    "JacobianEstimator", "LevenbergMarquardtEstimator", "RLSEstimator", "make_estimator",
    "LoopTick", "Phase", "ServoLoop", "ProbeStep", "ProbeStepper", "ProbeTimeout", "ProbeWait", "form_angle",
    "form_magnitude", "LineFit", "fit_line", "FeatureNoise", "NoiseAware", "OutlierGate",
]
