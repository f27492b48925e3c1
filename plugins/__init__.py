"""Built-in plugins, registered exactly like third-party ones: `detectors` (one module per thing found,
over the shared image `geometry`); `robots/` and `cameras/` are for real backends (none yet)."""
