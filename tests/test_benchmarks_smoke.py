"""Every script in benchmarks/ runs in its smoke mode (tiny sizes, no timing asserts).

A benchmark that no longer runs (an API it uses changed, as ``_sample_inputs`` once did)
fails here instead of silently breaking ``make bench``. What a smoke run does check: the
hand-written paper-1 kernel and the library's kernels agree on every output channel
(bench_integrators raises otherwise), every kernel keeps one compiled signature across
the edited variants, and the diagnosis runs to a verdict.
"""
from __future__ import annotations

import importlib
import sys
from pathlib import Path

import numpy as np
import pytest

BENCH = Path(__file__).resolve().parents[1] / "benchmarks"


@pytest.fixture(autouse=True)
def _bench_on_path(monkeypatch):
    monkeypatch.syspath_prepend(str(BENCH))


def test_every_benchmark_script_is_covered():
    scripts = {p.stem for p in BENCH.glob("*.py")}
    covered = {"bench_integrators", "diagnose_runtime", "diagnose_suite", "run_all",
               "handwritten_dalpiaz1992", "bench_rivola2002", "bench_adams_gear",
               "step_convergence"}
    assert scripts <= covered, f"add a smoke test for {sorted(scripts - covered)}"


def test_bench_integrators_smoke():
    mod = importlib.import_module("bench_integrators")
    lines = []
    rows = mod.main(["--smoke"], out=lines.append)
    names = [r[0] for r in rows]
    assert any(n.startswith("per step (CPU): specialised") for n in names)
    assert any(n.startswith("simulate() per 500-rpm") for n in names)
    variants = [r for r in rows if "edited variants" in r[0]][0]
    assert variants[2].endswith("-> 1")          # no edit recompiled a kernel
    assert all(r[1] > 0 for r in rows)
    assert any("ratio" in ln for ln in lines)


def test_handwritten_kernel_rejects_another_structure():
    mod = importlib.import_module("handwritten_dalpiaz1992")
    from machdyn.models import load_model
    from machdyn.paths import resolve
    m = load_model(resolve("params/models/dalpiaz1992_3dof.yaml")).without_element("guide_friction")
    with pytest.raises(ValueError):
        mod.check_structure(m.compile())


def test_diagnose_runtime_smoke():
    mod = importlib.import_module("diagnose_runtime")
    rows = mod.main(["--smoke"])
    for res in rows.values():
        assert res["verdict"]
        assert res["signatures"][1] == 1


def test_diagnose_suite_smoke(tmp_path):
    mod = importlib.import_module("diagnose_suite")
    rc = mod.main(["--smoke", "--out", str(tmp_path)])
    assert rc in (0, 1)                    # a smoke run proves it runs, not that it scores
    assert (tmp_path / "score_table.md").exists()


def test_run_all_smoke(monkeypatch):
    mod = importlib.import_module("run_all")
    called = []
    monkeypatch.setattr(sys.modules["bench_integrators"], "main",
                        lambda argv=None, **k: called.append(("integrators", argv)))
    monkeypatch.setattr(sys.modules["diagnose_runtime"], "main",
                        lambda argv=None: called.append(("diagnose", argv)))
    monkeypatch.setattr(sys.modules["bench_rivola2002"], "main",
                        lambda argv=None, **k: called.append(("rivola2002", argv)))
    monkeypatch.setattr(sys.modules["bench_adams_gear"], "main",
                        lambda argv=None, **k: called.append(("adams_gear", argv)))
    mod.main(["--smoke"])
    assert [c[0] for c in called] == ["integrators", "rivola2002", "adams_gear", "diagnose"]
    assert all("--smoke" in c[1] for c in called)


def test_bench_rivola2002_smoke():
    mod = importlib.import_module("bench_rivola2002")
    lines = []
    rows = mod.main(["--smoke"], out=lines.append)
    names = [r[0] for r in rows]
    assert any(n.startswith("simulate() one revolution") for n in names)
    assert any(n.startswith("ratio solve_ivp / FD") for n in names)
    assert all(r[1] > 0 for r in rows)


def test_bench_adams_gear_smoke():
    mod = importlib.import_module("bench_adams_gear")
    lines = []
    rows = mod.main(["--smoke"], out=lines.append)
    by = {r[0]: r[1] for r in rows}
    assert by["FD (specialised) wall"] > 0 and by["solve_ivp (LSODA) wall"] > 0
    assert by["delta.position max diff / range"] < 1e-3      # the two integrators agree
    assert any("ratio" in ln for ln in lines)


def test_step_convergence_smoke_halving_the_step_lowers_the_error():
    mod = importlib.import_module("step_convergence")
    lines = []
    conv = mod.main(["--smoke"], out=lines.append)
    e = conv.error_vs_reference
    assert e.shape == (2, 4)
    assert np.all(e[1, :2] < e[0, :2]), e     # dt/2 closer to the reference than dt below 2 kHz
    assert any("| dt [us] |" in ln for ln in lines)
