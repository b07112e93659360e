# Type stubs for jodtune.fleet: tuning many assets on Dask distributed.
from os import PathLike
from typing import Any, Dict, List, Optional, Sequence, Union

from distributed import Client

_Paths = Union[str, "PathLike[str]", Sequence[Union[str, "PathLike[str]"]]]

def tune_many(
    paths_or_dir: _Paths,
    out_dir: Union[str, "PathLike[str]"],
    client: Optional[Client] = ...,
    retries: int = ...,
    progress: bool = ...,
    **options: Any,
) -> List[Dict[str, Any]]: ...
def main(argv: Optional[Sequence[str]] = ...) -> int: ...
