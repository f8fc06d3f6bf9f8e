"""Every notebook follows the workbook convention (see machdyn.runner and README).

These are structural checks nbval cannot make: a run file per notebook, a first markdown
cell naming what is regenerated, a tagged papermill parameters cell whose defaults are
the fast run, no stored outputs, and no logic (def/class) in notebooks.
"""
from pathlib import Path

import nbformat
import pytest

from machdyn.paths import repo_root
from machdyn.runner import _load_run_file

ROOT = repo_root()
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


def test_there_are_notebooks():
    assert NOTEBOOKS, "notebooks/ is empty"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_convention(path: Path):
    nb = nbformat.read(path, as_version=4)
    first = nb.cells[0]
    assert first.cell_type == "markdown" and first.source.lstrip().startswith("#"), \
        f"{path.name}: first cell must be a markdown title naming the figure"
    params = [c for c in nb.cells if "parameters" in c.metadata.get("tags", [])]
    assert len(params) == 1, f"{path.name}: exactly one cell tagged 'parameters'"
    src = params[0].source
    assert "fast = True" in src, f"{path.name}: parameters default must be the fast run"
    assert "output_dir" in src and "seed" in src
    for cell in nb.cells:
        if cell.cell_type == "code":
            assert not cell.get("outputs"), f"{path.name}: store notebooks without outputs"
            for line in cell.source.splitlines():
                assert not line.startswith(("def ", "class ")), \
                    f"{path.name}: logic belongs in lib/machdyn, not in a notebook ({line})"
    run = _load_run_file(ROOT / "params" / "runs" / f"{path.stem}.yaml")
    assert run["parameters"].get("output_dir", f"figures/{path.stem}").startswith("figures/")
    assert run["parameters"].get("fast") is False, "run files describe the full run"
