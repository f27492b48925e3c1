"""The built-in OpenCV detectors, one module per thing found. They register through entry points
(`uibvs_bt.detectors` in pyproject.toml) exactly like third-party plugins; how each works and how
accurate it is: docs/detectors.md."""
