"""The bench parameter table (``params/dalpiaz1992_bench.yaml``)."""
from __future__ import annotations

from machdyn.params import ParamTable, load_table
from machdyn.paths import resolve

__all__ = ["load_bench_params", "BENCH_PARAMS_FILE"]

#: Repo-relative path of the bench parameters.
BENCH_PARAMS_FILE = "params/dalpiaz1992_bench.yaml"


def load_bench_params(path=BENCH_PARAMS_FILE) -> ParamTable:
    """Load the virtual-bench parameter table (values in SI).

    Parameters
    ----------
    path : str or Path
        Table file; default the repo's ``params/dalpiaz1992_bench.yaml`` (repo-relative
        paths resolve from any working directory).

    Returns
    -------
    machdyn.params.ParamTable
        Case modes, force paths, sensor chains, noise, seeds, tach; ``.sha256`` goes
        into every bench recording's notes.
    """
    return load_table(resolve(path))
