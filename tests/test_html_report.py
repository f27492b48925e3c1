"""The HTML run report: written into every run folder, self-contained, and shown by a real browser.

The browser test runs headless Chromium (Debian package `chromium`, installed by .ci/run); where no
browser is installed it is skipped with the reason — except under .ci/run, which sets
UIBVS_REQUIRE_BROWSER=1 so a missing browser fails instead of silently skipping.
"""
from __future__ import annotations

import base64
import os
import re
import shutil
import subprocess
from html.parser import HTMLParser
from pathlib import Path

import cv2
import numpy as np
import pytest

from uibvs_bt.cli import main
from uibvs_bt.record import load_run, write_html
from uibvs_bt.record.reader import load_detections, load_key_frames

ROOT = Path(__file__).resolve().parents[1]


class _Tags(HTMLParser):
    """Collects tags and attributes; fails on nothing, so checks below say what is wrong."""

    def __init__(self):
        super().__init__()
        self.tags: list[tuple[str, dict]] = []
        self.text: list[str] = []

    def handle_starttag(self, tag, attrs):
        self.tags.append((tag, dict(attrs)))

    def handle_data(self, data):
        self.text.append(data)


def _parse(path: Path) -> _Tags:
    p = _Tags()
    p.feed(path.read_text(encoding="utf-8"))
    return p


@pytest.fixture(scope="module")
def projective_run(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("proj")
    assert main(["run", str(ROOT / "tasks/calibrate_points.yaml"), "--out", str(out), "--seed", "3",
                 "--quiet"]) == 0
    return next(out.iterdir())


@pytest.fixture(scope="module")
def rendered_run(tmp_path_factory) -> Path:
    """The rendered EXP-1 task cut short in its first servo leaf: key frames, a tool path."""
    out = tmp_path_factory.mktemp("rendered")
    code = main(["run", str(ROOT / "tasks/dissector_calibration.yaml"), "--out", str(out), "--seed", "1",
                 "--quiet", "--max-ticks", "70"])
    assert code == 1                                   # the tick budget ends it, by design
    return next(out.iterdir())


def test_every_run_folder_gets_a_self_contained_page(projective_run):
    page = projective_run / "report.html"
    assert page.is_file()
    html = page.read_text(encoding="utf-8")
    parsed = _parse(page)
    # Self-contained: no stylesheet, script or image from elsewhere (the SVG namespace is not a fetch).
    for tag, attrs in parsed.tags:
        for key in ("src", "href"):
            value = attrs.get(key)
            assert value is None or value.startswith("data:"), f"<{tag} {key}={value[:60]}> is not inlined"
    assert not any(tag == "script" for tag, _ in parsed.tags)
    text = " ".join(parsed.text)
    assert "succeeded" in text and "Servo leaves against the task's tolerances" in text
    # One row per servo leaf run, each with its verdict; the plots are inlined PNGs.
    servos = load_run(projective_run).result["servos"]
    assert len(servos) == 3 and all(s["passed"] for s in servos)
    assert html.count("class='pass'>pass<") == len(servos)
    assert len(re.findall(r"src=\"data:image/png;base64,", html)) >= 3
    assert "<svg" in html                              # the timeline


def test_servo_outcomes_say_pass_or_fail_against_the_tasks_tolerance(projective_run, rendered_run):
    for s in load_run(projective_run).result["servos"]:
        assert s["status"] == "converged" and s["unit"] == "px"
        assert 0 <= s["error"] <= s["tolerance"] == 0.5
        assert s["start_s"] < s["end_s"]
    halted = load_run(rendered_run).result["servos"]
    assert [s["status"] for s in halted] == ["halted"] and halted[0]["passed"] is False
    assert halted[0]["leaf"] == "servo home" and halted[0]["tolerance"] == 0.2


def test_rendered_run_keeps_first_and_last_frame_of_each_servo_leaf(rendered_run):
    frames = load_key_frames(rendered_run)
    got = {(f["leaf"], f["which"], f["camera"]) for f in frames}
    assert got == {("servo home", w, c) for w in ("first", "last") for c in ("overhead", "side")}
    for f in frames:
        img = cv2.imread(str(f["path"]))
        assert img is not None and img.std() > 5          # a picture, not a blank
    # Per tick, what each detector found in each camera: the tool's path comes from here.
    lines = load_detections(rendered_run)
    assert len(lines) >= 30                    # ticks that looked at a camera (not every probe tick does)
    side = [ln["cameras"]["side"]["forceps_tip"] for ln in lines if "forceps_tip" in ln["cameras"].get("side", {})]
    tips = [d["points"][0] for d in side if "points" in d]
    assert all(isinstance(d["missed"], str) and d["missed"] for d in side if "points" not in d)   # with why
    assert len(tips) >= 20 and np.ptp(np.asarray(tips), axis=0).max() > 3    # it moved


def test_rendered_page_shows_key_frames_and_the_tool_path(rendered_run):
    html = (rendered_run / "report.html").read_text(encoding="utf-8")
    assert len(re.findall(r"src=\"data:image/jpeg;base64,", html)) >= 4 + 2   # 4 key frames, 2 paths
    assert "forceps_tip (" in html                                            # the path's caption
    for uri in re.findall(r"src=\"data:image/(?:jpeg|png);base64,([^\"]+)\"", html):
        img = cv2.imdecode(np.frombuffer(base64.b64decode(uri), np.uint8), cv2.IMREAD_COLOR)
        assert img is not None and min(img.shape[:2]) > 100                  # every image decodes
    assert "halted" in html and "FAIL" in html


def test_report_html_rewrites_the_page(projective_run, capsys):
    page = projective_run / "report.html"
    page.unlink()
    assert main(["report", str(projective_run), "--html"]) == 0
    assert f"html: {page}" in capsys.readouterr().out and page.is_file()


def test_page_of_a_run_folder_with_nothing_in_it(tmp_path):
    """An old or broken run folder still gets a page that says what is missing."""
    run = tmp_path / "empty-run"
    run.mkdir()
    (run / "result.yaml").write_text("status: error\nreason: crashed before the first tick\n")
    text = " ".join(_parse(write_html(run)).text)
    assert "crashed before the first tick" in text and "No ticks were recorded." in text


def _browser() -> str | None:
    for name in ("chromium", "chromium-browser", "google-chrome", "chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def test_report_in_a_headless_browser(rendered_run, tmp_path):
    browser = _browser()
    if browser is None:
        if os.environ.get("UIBVS_REQUIRE_BROWSER"):
            pytest.fail("UIBVS_REQUIRE_BROWSER is set but no Chromium is on PATH")
        pytest.skip("no headless browser installed (apt-get install chromium)")
    page = (rendered_run / "report.html").resolve()
    shot = tmp_path / "shot.png"
    args = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
            f"--user-data-dir={tmp_path / 'profile'}", "--window-size=1280,1600"]
    subprocess.run(args + [f"--screenshot={shot}", page.as_uri()], check=True, timeout=120,
                   capture_output=True)
    img = cv2.imread(str(shot))
    assert img is not None and img.shape[:2] == (1600, 1280)
    # Not blank: a white page has no spread; this one has text, tables, plots and camera images.
    assert img.std() > 20 and (img < 128).mean() > 0.01
    dom = subprocess.run(args + ["--dump-dom", page.as_uri()], check=True, timeout=120,
                         capture_output=True, text=True).stdout
    assert "Servo leaves against the task's tolerances" in dom
    assert "servo home" in dom and "halted" in dom and "tick budget of 70 ticks used up" in dom
    # Colour on the page (the timeline's bars, the plots), not only black text on white.
    b, g, r = (img[..., k].astype(int) for k in range(3))
    assert (np.abs(r - g) + np.abs(g - b) > 60).mean() > 0.001
