"""Built-in plugins, registered exactly like third-party ones: `detectors` (one module per thing found,
over the shared image `geometry`); `cameras/` holds the real cameras and the replays of recorded frames, `robots/` the real robot backends."""
