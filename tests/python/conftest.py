"""Shared pieces of the Python tests: generated meshes, the CLI, one LocalCluster per session.

ctest runs these with PYTHONPATH=build/python and JODTUNE_BINARY set; JODTUNE_MAKE_TEST_ASSETS
names build/tests/make_test_assets for the textured glTF asset. Anything missing is a failure,
not a skip: a fleet that cannot be tested is not a tested fleet.
"""

import csv
import json
import os
import shutil
import subprocess

import numpy as np
import pytest

import jodtune  # noqa: F401  (a module that does not import must fail the run)

# Small enough that the whole run stays well under three minutes on two busy cores.
# A small grid and two rendered views: these tests are about the fleet doing what tune-all does.
TUNE_OPTIONS = {"qp": "8:12", "ratios": "1,0.5", "views": "2"}
TUNE_FLAGS = ["--qp", "8:12", "--ratios", "1,0.5", "--views", "2"]


def binary():
    path = os.environ.get("JODTUNE_BINARY")
    assert path and os.access(path, os.X_OK), "JODTUNE_BINARY must name the built jodtune program"
    return path


def run_cli(*args):
    r = subprocess.run([binary(), *map(str, args)], capture_output=True, text=True)
    assert r.returncode in (0, 1), r.stderr
    return r


def sphere(rings, segments, radius=1.0, bumps=0.0):
    theta = np.pi * np.arange(1, rings) / rings
    phi = 2 * np.pi * np.arange(segments) / segments
    t, p = np.meshgrid(theta, phi, indexing="ij")
    r = radius * (1 + bumps * np.sin(5 * p) * np.sin(4 * t))
    ring = np.stack([r * np.sin(t) * np.cos(p), r * np.sin(t) * np.sin(p), r * np.cos(t)], -1).reshape(-1, 3)
    V = np.vstack([[0, 0, radius], ring, [0, 0, -radius]])
    faces = []
    j = np.arange(segments)
    j2 = (j + 1) % segments
    faces.append(np.stack([np.zeros(segments, int), 1 + j, 1 + j2], -1))
    for i in range(rings - 2):
        a, b = 1 + i * segments, 1 + (i + 1) * segments
        faces.append(np.stack([a + j, b + j, b + j2], -1))
        faces.append(np.stack([a + j, b + j2, a + j2], -1))
    a, last = 1 + (rings - 2) * segments, len(V) - 1
    faces.append(np.stack([a + j, np.full(segments, last), a + j2], -1))
    return V, np.vstack(faces)


def torus(rings, segments, R=1.0, r=0.35, twist=0.0):
    u = 2 * np.pi * np.arange(rings) / rings
    v = 2 * np.pi * np.arange(segments) / segments
    U, W = np.meshgrid(u, v, indexing="ij")
    rr = r * (1 + twist * np.cos(3 * U + 2 * W))
    V = np.stack([(R + rr * np.cos(W)) * np.cos(U), (R + rr * np.cos(W)) * np.sin(U), rr * np.sin(W)],
                 -1).reshape(-1, 3)
    i, k = np.meshgrid(np.arange(rings), np.arange(segments), indexing="ij")
    a = i * segments + k
    b = ((i + 1) % rings) * segments + k
    c = ((i + 1) % rings) * segments + (k + 1) % segments
    d = i * segments + (k + 1) % segments
    F = np.vstack([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    return V, F


def write_obj(path, V, F):
    with open(path, "w") as f:
        f.writelines("v %.17g %.17g %.17g\n" % tuple(v) for v in V)
        f.writelines("f %d %d %d\n" % tuple(t) for t in F + 1)


# Six meshes of a few thousand triangles each, different enough that their choices differ.
MESHES = {
    "sphere_smooth.obj": lambda: sphere(40, 60),
    "sphere_bumpy.obj": lambda: sphere(50, 70, bumps=0.08),
    "shapes/sphere_small.obj": lambda: sphere(30, 40, radius=0.5, bumps=0.03),
    "torus_plain.obj": lambda: torus(70, 40),
    "torus_twisted.obj": lambda: torus(80, 40, twist=0.15),
    "shapes/torus_thin.obj": lambda: torus(90, 30, r=0.15),
}


def make_fleet(folder):
    """The six meshes plus the project's textured glTF asset (make_test_assets) under folder."""
    for name, make in MESHES.items():
        os.makedirs(os.path.dirname(os.path.join(folder, name)), exist_ok=True)
        write_obj(os.path.join(folder, name), *make())
    maker = os.environ.get("JODTUNE_MAKE_TEST_ASSETS")
    assert maker and os.access(maker, os.X_OK), \
        "JODTUNE_MAKE_TEST_ASSETS must name build/tests/make_test_assets"
    scratch = os.path.join(os.path.dirname(folder), "assets_scratch")
    out = subprocess.run([maker, scratch], capture_output=True, text=True, check=True).stdout.split()
    textured = [p for p in out if "textured_grid" in p]
    assert textured, out
    shutil.copytree(os.path.dirname(textured[0]), os.path.join(folder, "textured"))
    return folder


def summary_rows(out_dir):
    with open(os.path.join(out_dir, "summary.csv")) as f:
        return list(csv.DictReader(f))


def chosen(rows):
    """What must agree between two runs: the file and its choice (timings may differ)."""
    return [(r["mesh"], r["status"], r["ratio"], r["qp"], r["bytes"]) for r in rows]


def temporaries(folder):
    return [os.path.join(d, n) for d, _, names in os.walk(folder) for n in names if ".tmp" in n]


@pytest.fixture(scope="session")
def fleet_dir(tmp_path_factory):
    return make_fleet(str(tmp_path_factory.mktemp("fleet") / "in"))


@pytest.fixture(scope="session")
def tune_all_reference(fleet_dir, tmp_path_factory):
    """jodtune tune-all's summary over the fleet: what every Dask run must reproduce."""
    out = str(tmp_path_factory.mktemp("tune_all"))
    r = subprocess.run([binary(), "tune-all", fleet_dir, "--out-dir", out, "--quiet", *TUNE_FLAGS],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return out, summary_rows(out)


@pytest.fixture(scope="session")
def client():
    from distributed import Client, LocalCluster
    import dask

    with dask.config.set({"distributed.scheduler.allowed-failures": 2}):
        cluster = LocalCluster(n_workers=2, processes=True, threads_per_worker=1, host="127.0.0.1",
                               dashboard_address=None)
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


def load_json(path):
    with open(path) as f:
        return json.load(f)
