"""jodtune from Python: Draco compression / QEM simplification tuned by predicted perceptual quality.

Every function is the matching ``jodtune`` command run in-process. Keyword options are the
command's flags with ``_`` for ``-`` (``visual_angle=18`` is ``--visual-angle 18``; a list is joined
with commas, ``ratios=[1, 0.5]`` is ``--ratios 1,0.5``; ``True`` sets a flag). The result is the
JSON object the command prints with ``--json`` (``tune``: the ``--report`` object), as a dict.
Failures raise :class:`Error` with the command's one-line message. The C++ work runs without the
GIL, so several calls may run in threads at once.

``jodtune.fleet`` tunes many assets on a Dask cluster.
"""

from ._jodtune import Error
from . import _jodtune

__all__ = [
    "Error",
    "info",
    "tune",
    "metric",
    "metric_arrays",
    "lod",
    "report_name",
    "tuned_name",
    "summary_csv",
]


def info(path):
    """What the loader made of a mesh or glTF file: counts, cleaning, topology, bounds (and the
    scene for glTF); the object of ``jodtune info --json``."""
    return _jodtune.info(str(path))


def tune(path, out=None, report=None, **options):
    """Tune one mesh or glTF asset; the report of ``jodtune tune --report``.

    ``out`` writes the chosen candidate (.glb/.drc, or .gltf for glTF inputs), ``report`` the
    report as JSON. Options: ``threshold``, ``qp``, ``ratios``, ``metric``, ``search``,
    ``distance``/``screen_fraction``/``visual_angle``, ``qt``, ``qn``, ``best_effort``, ``csv``, ...
    A mesh with no candidate within budget is not an error here: ``report["chosen"]["within_budget"]``
    is False (and ``out`` is only written with ``best_effort=True``), as in ``jodtune tune-all``.
    """
    return _jodtune.tune(
        str(path),
        None if out is None else str(out),
        None if report is None else str(report),
        **options,
    )


def metric(ref, test, metrics=("msdm2", "fmpd"), **options):
    """Metrics between two mesh files (or two images with ``metrics="cvvdp"``); the object of
    ``jodtune metric --json``. Options: ``shading``, ``lebedev``, ``samples``, ``map``, ..."""
    return _jodtune.metric(str(ref), str(test), _names(metrics), **options)


def metric_arrays(V_ref, F_ref, V_test, F_test, metrics=("msdm2", "fmpd"), **options):
    """Metrics between two meshes given as arrays: vertices (n, 3) float64, faces (m, 3) integers.

    C-contiguous float64 vertices are read in place (other layouts or dtypes are converted
    first). The meshes are cleaned as a loaded file is, so the values equal ``jodtune metric`` on
    the same meshes written to disk. Returns the ``metric --json`` object.
    """
    return _jodtune.metric_arrays(V_ref, F_ref, V_test, F_test, _names(metrics), **options)


def lod(path, out_dir, **options):
    """Levels of detail with perceptual swap distances, written to ``out_dir`` (level_<i>.glb and
    lod.json); the object of ``jodtune lod --json``. Options: ``ratios``, ``qp``, ``criterion``,
    ``threshold``, ``metric``, viewing options, ..."""
    return _jodtune.lod(str(path), str(out_dir), **options)


def report_name(dir, mesh):
    """The report file ``jodtune tune-all`` writes for ``mesh`` found under ``dir``."""
    return _jodtune.report_name(str(dir), str(mesh))


def tuned_name(dir, mesh):
    """The tuned file ``jodtune tune-all`` writes for ``mesh``, relative to its output folder."""
    return _jodtune.tuned_name(str(dir), str(mesh))


def summary_csv(entries):
    """``summary.csv``'s text, as ``jodtune tune-all`` writes it, for entries (dicts with mesh,
    report, output, status, error, seconds) in order."""
    return _jodtune.summary_csv(list(entries))


def _names(metrics):
    return metrics if isinstance(metrics, str) else ",".join(metrics)
