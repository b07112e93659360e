# Type stubs for the jodtune package (the functions are implemented in C++, _jodtune).
from os import PathLike
from typing import Any, Iterable, Sequence, Union

import numpy as np
import numpy.typing as npt

_Path = Union[str, PathLike[str]]
_Metrics = Union[str, Sequence[str]]

class Error(RuntimeError):
    """A jodtune failure; str() is the CLI's one-line message."""

def info(path: _Path) -> dict[str, Any]: ...
def tune(path: _Path, out: _Path | None = ..., report: _Path | None = ..., **options: Any) -> dict[str, Any]: ...
def metric(ref: _Path, test: _Path, metrics: _Metrics = ..., **options: Any) -> dict[str, Any]: ...
def metric_arrays(
    V_ref: npt.ArrayLike,
    F_ref: npt.ArrayLike,
    V_test: npt.ArrayLike,
    F_test: npt.ArrayLike,
    metrics: _Metrics = ...,
    **options: Any,
) -> dict[str, Any]: ...
def lod(path: _Path, out_dir: _Path, **options: Any) -> dict[str, Any]: ...
def report_name(dir: _Path, mesh: _Path) -> str: ...
def tuned_name(dir: _Path, mesh: _Path) -> str: ...
def summary_csv(entries: Iterable[dict[str, Any]]) -> str: ...
