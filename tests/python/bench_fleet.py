"""Measures jodtune.fleet (not collected by pytest; speed is measured here, never asserted).

    PYTHONPATH=build/python /usr/bin/python3 tests/python/bench_fleet.py [MESH_DIR] [--qp 8:12 ...]

1. tune_many over MESH_DIR (default ../shared/meshes) with 1 and with 2 worker processes: the
   speed-up. Each worker also scores candidates with TBB threads, so on a machine with few cores
   the gain comes only from overlapping the serial parts.
2. The per-asset cost of the Python/Dask path against `jodtune tune-all` on the 100K-triangle
   mesh (nefertiti.obj), run three times under different names in one folder.
"""

import os
import subprocess
import sys
import tempfile
import time

from distributed import Client, LocalCluster

from jodtune import fleet

HERE = os.path.dirname(os.path.abspath(__file__))
BINARY = os.environ.get("JODTUNE_BINARY", os.path.join(HERE, "..", "..", "build", "jodtune"))


def timed_fleet(src, out, workers, options):
    cluster = LocalCluster(n_workers=workers, processes=True, threads_per_worker=1, host="127.0.0.1",
                           dashboard_address=None)
    client = Client(cluster)
    try:
        start = time.monotonic()
        results = fleet.tune_many(src, out, client=client, **options)
        return time.monotonic() - start, results
    finally:
        client.close()
        cluster.close()


def main():
    args = sys.argv[1:]
    src = os.path.abspath(args.pop(0) if args and not args[0].startswith("--") else
                          os.path.join(HERE, "..", "..", "..", "shared", "meshes"))
    flags = args or ["--qp", "8:12", "--ratios", "1,0.5"]
    options = fleet._tune_options(flags)
    with tempfile.TemporaryDirectory() as tmp:
        one, r1 = timed_fleet(src, os.path.join(tmp, "w1"), 1, options)
        two, _ = timed_fleet(src, os.path.join(tmp, "w2"), 2, options)
        print("fleet over %s (%d assets, %s): 1 worker %.1f s, 2 workers %.1f s, speed-up %.2fx"
              % (src, len(r1), " ".join(flags), one, two, one / two))

        big = os.path.join(tmp, "big")
        os.makedirs(big)
        nefertiti = os.path.join(src, "nefertiti.obj")
        for i in range(3):
            os.symlink(nefertiti, os.path.join(big, "nefertiti_%d.obj" % i))
        start = time.monotonic()
        subprocess.run([BINARY, "tune-all", big, "--out-dir", os.path.join(tmp, "ta"), "--quiet", *flags],
                       check=True)
        tune_all = time.monotonic() - start
        dask_one, _ = timed_fleet(big, os.path.join(tmp, "fl"), 1, options)
        print("3 x nefertiti (100K triangles): tune-all %.2f s, fleet with 1 worker %.2f s "
              "(cluster start included): %.2f s per asset more" % (tune_all, dask_one,
                                                                  (dask_one - tune_all) / 3))


if __name__ == "__main__":
    main()
