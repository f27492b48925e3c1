"""Suite-wide fixtures.

A run without a seed draws one at random (`runner.draw_seed`), which is right for users and wrong
for a test: its outcome would change from one CI run to the next. Here an unseeded run "draws" a
fixed seed, so every test is deterministic; tests/test_seed.py checks the real draw.
"""
import pytest

from uibvs_bt import runner

DRAWN_IN_TESTS = 4242


@pytest.fixture(autouse=True)
def _deterministic_drawn_seed(monkeypatch, request):
    if request.node.get_closest_marker("real_seed_draw") is None:
        monkeypatch.setattr(runner, "draw_seed", lambda: DRAWN_IN_TESTS)


def pytest_configure(config):
    config.addinivalue_line("markers", "real_seed_draw: let unseeded runs draw a random seed")
