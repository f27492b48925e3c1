"""Scene variants (uibvs_sim.variants) and the robustness study (uibvs_experiments.variants):
deterministic per seed, inside the issue's ranges, unsolvable draws rejected with what is hidden
where, scene files that load and build a world, and a study that writes one row per variant."""
from __future__ import annotations

import csv
import pathlib

import numpy as np
import pytest
import yaml

from uibvs_sim.variants import (DISSECTOR_RANGES, SCREWCELL_RANGES, draw_variants, dissector_variant,
                                screwcell_variant)

ROOT = pathlib.Path(__file__).resolve().parents[1]
BASE = {name: yaml.safe_load((ROOT / "sim" / "scenes" / f"{name}.yaml").read_text())
        for name in ("dissector", "screwcell")}


@pytest.fixture(scope="module")
def dissector_draws():
    return list(draw_variants("dissector", 4, seed=0))


@pytest.fixture(scope="module")
def screwcell_draws():
    return list(draw_variants("screwcell", 2, seed=0))


# -- the generators ----------------------------------------------------------------------------------
@pytest.mark.parametrize("make", [dissector_variant, screwcell_variant])
def test_same_seed_same_scene_data_other_seeds_differ(make):
    a, b, c = make(11), make(11), make(12)
    assert a.data == b.data and a.params == b.params and a.problems == b.problems
    assert c.data != a.data


def test_the_ranges_are_at_least_the_issues():
    def covers(ranges, key, lo, hi):
        return ranges[key][0] <= lo and ranges[key][1] >= hi
    for cam in ("overhead", "side"):
        k = f"cameras.{cam}."
        assert covers(DISSECTOR_RANGES, k + "d_azimuth_deg", -25, 25)
        assert covers(DISSECTOR_RANGES, k + "d_elevation_deg", -10, 10)
        assert covers(DISSECTOR_RANGES, k + "d_roll_deg", -15, 15)
        assert covers(DISSECTOR_RANGES, k + "distance_scale", 0.7, 1.3)
        assert covers(DISSECTOR_RANGES, k + "fov_scale", 0.7, 1.3)
        assert covers(SCREWCELL_RANGES, k + "d_roll_deg", -15, 15)
    for ranges in (DISSECTOR_RANGES, SCREWCELL_RANGES):
        assert covers(ranges, "light.d_azimuth_deg", -30, 30) and covers(ranges, "light.d_tilt_deg", -10, 10)
        assert covers(ranges, "light.intensity_scale", 0.7, 1.3)
    for body in ("cone", "blade", "tray"):
        assert covers(DISSECTOR_RANGES, f"{body}.dx_mm", -1.5, 1.5) and covers(DISSECTOR_RANGES, f"{body}.dy_mm", -1.5, 1.5)
    assert covers(DISSECTOR_RANGES, "blade.d_yaw_deg", -20, 20)
    assert all(covers(DISSECTOR_RANGES, f"stage.d_r{a}_deg", -5, 5) for a in "xyz")
    assert covers(SCREWCELL_RANGES, "cameras.d_bisector_azimuth_deg", -25, 25)
    assert covers(SCREWCELL_RANGES, "cameras.d_bisector_elevation_deg", -10, 10)
    assert covers(SCREWCELL_RANGES, "cameras.distance_scale", 0.7, 1.3)
    assert covers(SCREWCELL_RANGES, "cameras.fov_scale", 0.7, 1.3)
    for s in ("screw1", "screw2", "screw3"):
        assert covers(SCREWCELL_RANGES, f"{s}.dx_mm", -20, 20) and covers(SCREWCELL_RANGES, f"{s}.tilt_deg", 0, 25)


def _within(params: dict, ranges: dict) -> list[str]:
    return [f"{k} = {params[k]} outside {r}" for k, r in ranges.items() if not r[0] <= params[k] <= r[1]]


def test_accepted_dissector_variants_are_within_the_ranges(dissector_draws):
    accepted = [v for v in dissector_draws if v.accepted]
    assert len(accepted) == 4
    base = BASE["dissector"]
    for v in accepted:
        assert set(v.params) == set(DISSECTOR_RANGES) and not _within(v.params, DISSECTOR_RANGES)
        d = v.data                         # the scene data moved by no more than the ranges
        for cam, c0 in base["cameras"].items():
            c = d["cameras"][cam]
            assert abs(c["azimuth_deg"] - c0["azimuth_deg"]) <= 25
            assert abs(c["below_horizontal_deg"] - c0["below_horizontal_deg"]) <= 10
            assert abs(c["roll_deg"] - c0["roll_deg"]) <= 15
            assert 0.7 <= c["distance_mm"] / c0["distance_mm"] <= 1.3
            assert 0.7 <= c["field_of_view_mm"] / c0["field_of_view_mm"] <= 1.3
        assert abs(d["light"]["azimuth_deg"] - base["light"]["azimuth_deg"]) <= 30
        assert abs(d["light"]["tilt_deg"] - base["light"]["tilt_deg"]) <= 10
        assert np.all(np.abs(np.subtract(d["cone"]["base_centre_xy_mm"], base["cone"]["base_centre_xy_mm"])) <= 1.5)
        assert np.all(np.abs(np.subtract(d["blade"]["centre_xy_mm"], base["blade"]["centre_xy_mm"])) <= 1.5)
        assert abs(d["blade"]["yaw_deg"] - base["blade"]["yaw_deg"]) <= 20
        assert np.all(np.abs(d["stage"]["rotation_deg"]) <= 5)


def test_accepted_screwcell_variants_are_within_the_ranges(screwcell_draws):
    accepted = [v for v in screwcell_draws if v.accepted]
    assert len(accepted) == 2
    base = BASE["screwcell"]
    for v in accepted:
        assert set(v.params) == set(SCREWCELL_RANGES) and not _within(v.params, SCREWCELL_RANGES)
        for name, s0 in base["screws"].items():
            s = v.data["screws"][name]
            assert np.all(np.abs(np.subtract(s["position_xy_mm"], s0["position_xy_mm"])) <= 20)
            assert 0 <= s["tilt_deg"] <= 25
        for got, want in ((v.data["platform"]["rgb"], base["platform"]["rgb"]),
                          (v.data["screw_shape"]["head_rgb"], base["screw_shape"]["head_rgb"])):
            assert np.all(np.abs(np.subtract(got, want)) <= 30)


def test_rejected_draws_say_why(dissector_draws, screwcell_draws):
    rejected = [v for v in dissector_draws + screwcell_draws if not v.accepted]
    assert rejected, "the issue's ranges reject some draws at these seeds"
    assert all(v.reason and all(p.strip() for p in v.problems) for v in rejected)
    assert any(p.startswith(("overhead: ", "side: ")) for v in rejected for p in v.problems)   # where


def test_a_cone_moved_out_of_the_side_view_is_rejected_naming_it():
    ranges = {"cone.dx_mm": (-8.0, -8.0)}
    v = dissector_variant(0, ranges)
    assert not v.accepted
    assert "side: cone_vertex not in view" in v.problems
    assert dissector_variant(0, {}).accepted      # nothing varied: the shipped layout is solvable


def test_a_blade_in_front_of_the_cone_is_rejected_as_hiding_it():
    # side camera at -y looking +y: the blade 1 mm in front of the cone, its face towards the camera,
    # hides the lower part of both flanks
    ranges = {"blade.dx_mm": (-6.5, -6.5), "blade.dy_mm": (5.0, 5.0),
              "blade.d_yaw_deg": (45.0, 45.0)}
    v = dissector_variant(0, ranges)
    assert "side: cone_vertex hidden by blade" in v.problems


def test_a_screw_moved_off_the_image_is_rejected_naming_it():
    ranges = {"cameras.fov_scale": (0.5, 0.5)}
    v = screwcell_variant(0, ranges)
    assert not v.accepted and any("not in view" in p and "screw" in p for p in v.problems)
    assert screwcell_variant(0, {}).accepted


def test_too_many_rejections_fail_clearly():
    impossible = {**DISSECTOR_RANGES, "cone.dx_mm": (-8.0, -8.0)}
    with pytest.raises(RuntimeError, match=r"only 0 of 1 variants accepted in 3 draws.*: cone_rim0 not in view \(3×\)"):
        list(draw_variants("dissector", 1, seed=0, ranges=impossible, max_draws=3))


@pytest.mark.parametrize("scene", ["dissector", "screwcell"])
def test_an_accepted_scene_file_round_trips_and_builds_its_world(scene, tmp_path, dissector_draws, screwcell_draws):
    v = next(v for v in (dissector_draws if scene == "dissector" else screwcell_draws) if v.accepted)
    path = v.write(tmp_path / f"{scene}_variant.yaml")
    assert yaml.safe_load(path.read_text()) == v.data
    if scene == "dissector":
        from uibvs_sim.worlds.dissector import dissector_world, load_scene
        spec, source = load_scene(str(path))
        world = dissector_world(scene=str(path), seed=v.seed)
        want = [*v.data["cone"]["base_centre_xy_mm"], v.data["tray"]["top_z_mm"] + v.data["cone"]["height_mm"]]
        np.testing.assert_allclose(world.points["cone_vertex"], want)
    else:
        from uibvs_sim.worlds.screwcell import screwcell_world
        from uibvs_sim.worlds.screws import load_scene
        spec, source = load_scene(str(path))
        world = screwcell_world(scene=str(path), seed=v.seed, image_size=(640, 480))
        np.testing.assert_allclose(world.points["screw1_shank"][:2], v.data["screws"]["screw1"]["position_xy_mm"])
    try:
        assert source == str(path) and world.visibility_problems() == []
    finally:
        world.close()


# -- the study ---------------------------------------------------------------------------------------
def test_failure_groups_keep_names_and_drop_numbers():
    from uibvs_experiments.variants import failure_group
    assert (failure_group("turn screw1: tip 0.7 mm from screw1 head (tolerance 0.5 mm)")
            == "turn screw1: tip N mm from screw1 head (tolerance N mm)")
    assert failure_group("tick budget of 30 ticks used up") == "tick budget of N ticks used up"


def test_near_hints_are_the_variants_screw_positions(tmp_path, screwcell_draws):
    from uibvs_experiments.variants import near_hints
    from uibvs_sim.worlds.screwcell import screwcell_world
    v = next(v for v in screwcell_draws if v.accepted)
    path = v.write(tmp_path / "cell.yaml")
    hints = near_hints(ROOT / "rigs" / "screwcell_rendered.yaml", path)
    assert len(hints) == 6                                    # head and axis detector of each screw
    world = screwcell_world(scene=str(path), seed=v.seed, image_size=(640, 480))
    try:
        for cam in ("overhead", "side"):
            px = world.project(cam)["screw2_head"] / [639, 479]
            np.testing.assert_allclose(hints["detectors.screw2_head.params.near"][cam], px, atol=0.006)
    finally:
        world.close()


def test_a_tiny_study_writes_one_row_per_variant(tmp_path):
    from uibvs_experiments.variants import main
    out = tmp_path / "study"
    rig = ROOT / "rigs" / "dissector_rendered_truth.yaml"         # ground-truth detectors: fast
    code = main(["--scene", "dissector", "--n", "2", "--seed", "0", "--rig", str(rig), "--max-ticks", "15",
                 "--out", str(out), "--workers", "1"])
    assert code == 1                                          # 15 ticks do not calibrate anything
    rows = list(csv.DictReader((out / "results.csv").open()))
    assert len(rows) == 2
    rejected = list(csv.DictReader((out / "rejected.csv").open()))
    for r in rows:
        assert r["status"] == "failed" and r["failure"] == "tick budget of N ticks used up"
        assert (out / "scenes" / f"variant_{r['seed']}.yaml").is_file()
        assert (out / "runs" / f"variant_{r['seed']}" / "result.yaml").is_file()
        assert (out / "runs" / f"variant_{r['seed']}" / "scene.yaml").is_file()
        assert set(DISSECTOR_RANGES) <= set(r)                  # the drawn parameters
        assert -25 <= float(r["cameras.side.d_azimuth_deg"]) <= 25
    assert all(r["reason"] for r in rejected)
    table = (out / "table.md").read_text()
    assert "2 variant(s) run, 0 succeeded (0 %)" in table
    assert "| tick budget of N ticks used up | 2 |" in table
    assert sum(line.startswith(f"| {r['seed']} | failed |") for r in rows for line in table.splitlines()) == 2
