"""jodtune's functions against the CLI on the same files."""

import json

import numpy as np
import pytest

import jodtune
from conftest import TUNE_FLAGS, TUNE_OPTIONS, load_json, run_cli, sphere, torus, write_obj


def without_timings(j):
    if isinstance(j, dict):
        return {k: without_timings(v) for k, v in j.items() if "seconds" not in k}
    if isinstance(j, list):
        return [without_timings(v) for v in j]
    return j


def test_metric_arrays_equal_the_cli_on_the_same_meshes(tmp_path):
    V, F = sphere(30, 40, bumps=0.0)
    Vt = V + 0.004 * np.sin(7 * V[:, [1, 2, 0]])  # a smooth distortion, so both metrics see it
    write_obj(tmp_path / "ref.obj", V, F)
    write_obj(tmp_path / "test.obj", Vt, F)
    cli = json.loads(run_cli("metric", tmp_path / "ref.obj", tmp_path / "test.obj", "--metric", "msdm2,fmpd",
                             "--json").stdout)
    # int32 faces and a Fortran-ordered copy of the test vertices: the paths that convert.
    got = jodtune.metric_arrays(V, F.astype(np.int32), np.asfortranarray(Vt), F)
    assert set(got["metrics"]) == {"msdm2", "fmpd"}
    for name in ("msdm2", "fmpd"):
        assert got["metrics"][name]["value"] > 0
        assert got["metrics"][name]["value"] == pytest.approx(cli["metrics"][name]["value"], rel=1e-12)
    # the module's file path gives the CLI's object too
    files = jodtune.metric(tmp_path / "ref.obj", tmp_path / "test.obj")
    assert files["metrics"]["msdm2"]["value"] == cli["metrics"]["msdm2"]["value"]


def test_metric_arrays_rejects_bad_arrays():
    V, F = sphere(10, 12)
    with pytest.raises(jodtune.Error, match="refers to vertex"):
        jodtune.metric_arrays(V, F, V, F + 1000)
    with pytest.raises(jodtune.Error, match=r"\(n, 3\)"):
        jodtune.metric_arrays(V[:, :2], F, V, F)
    with pytest.raises(jodtune.Error, match="integer"):
        jodtune.metric_arrays(V, F.astype(float), V, F)


def test_info_is_the_cli_object(tmp_path):
    write_obj(tmp_path / "t.obj", *torus(30, 20))
    cli = json.loads(run_cli("info", tmp_path / "t.obj", "--json").stdout)
    assert jodtune.info(tmp_path / "t.obj") == cli


def test_tune_is_the_cli_report(tmp_path):
    mesh = tmp_path / "s.obj"
    write_obj(mesh, *sphere(30, 40, bumps=0.05))
    run_cli("tune", mesh, *TUNE_FLAGS, "--visual-angle", "12", "--quiet",
            "--report", tmp_path / "cli.json", "--out", tmp_path / "cli.glb")
    got = jodtune.tune(mesh, out=tmp_path / "py.glb", report=tmp_path / "py.json", visual_angle=12,
                       **TUNE_OPTIONS)
    cli = load_json(tmp_path / "cli.json")
    assert got == load_json(tmp_path / "py.json")
    for key in ("chosen", "baselines", "input"):
        assert without_timings(got[key]) == without_timings(cli[key])
    assert (tmp_path / "py.glb").read_bytes() == (tmp_path / "cli.glb").read_bytes()


def test_errors_carry_the_cli_message(tmp_path):
    with pytest.raises(jodtune.Error, match="unknown options: colour, speedy"):
        jodtune.tune(tmp_path / "x.obj", colour=1, speedy=2)
    with pytest.raises(jodtune.Error, match=r"jodtune tune: .*x\.obj"):
        jodtune.tune(tmp_path / "x.obj")
    with pytest.raises(jodtune.Error, match="search"):
        jodtune.tune(tmp_path / "x.obj", search="random")
    assert issubclass(jodtune.Error, RuntimeError)


def test_lod_writes_levels(tmp_path):
    write_obj(tmp_path / "t.obj", *torus(40, 24))
    j = jodtune.lod(tmp_path / "t.obj", tmp_path / "lods", ratios=[1, 0.5, 0.25])
    assert len(j["levels"]) == 3 and (tmp_path / "lods" / "lod.json").exists()


def test_names_are_tune_alls():
    assert jodtune.report_name("/in", "/in/a/b.obj") == "a__b.obj.json"
    assert jodtune.tuned_name("/in", "/in/a/b.obj") == "a/b.glb"
    assert jodtune.tuned_name("/in", "/in/a/c.gltf") == "a/c.gltf"
