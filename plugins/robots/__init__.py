"""Real robot backends (see README.md in this folder)."""
