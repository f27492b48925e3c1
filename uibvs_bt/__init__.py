"""Uncalibrated image-based visual servoing driven by YAML behavior trees."""

__version__ = "0.1.0"
