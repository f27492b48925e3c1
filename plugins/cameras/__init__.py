"""Real camera backends (see README.md in this folder)."""
