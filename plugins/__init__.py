"""Built-in plugins (detectors, robot backends); they register exactly like third-party ones."""
