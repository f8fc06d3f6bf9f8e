"""machdyn.sweep: exact results, resumption after a kill, refusal of changed sweeps, bad
run files, and the same sweep on a Dask LocalCluster giving the same table."""
import json
import logging
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from machdyn.errors import MachdynInputError
from machdyn.sweep import load_results, load_sweep_file, point_seed, run_sweep

TESTS = Path(__file__).resolve().parent


@pytest.fixture(autouse=True)
def _functions_importable(monkeypatch):
    # the sweep functions live in tests/sweep_functions.py; workers (spawned processes,
    # Dask workers, the CLI subprocess) find it through PYTHONPATH
    monkeypatch.syspath_prepend(str(TESTS))
    old = os.environ.get("PYTHONPATH", "")
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(p for p in (str(TESTS), old) if p))


def _write(path, text):
    path.write_text(text)
    return path


def _analytic_file(tmp_path, out="out.csv", seed=7):
    return _write(tmp_path / "analytic.yaml", f"""
sweep: analytic
function: sweep_functions:analytic
seed: {seed}
grid:
  a: [0.5, 1.0, 2.0]
  b: [-1.0, 0.25]
constants: {{scale: 2.0}}
output: {tmp_path / out}
""")


def test_analytic_sweep_exact_on_local_processes(tmp_path):
    spec = load_sweep_file(_analytic_file(tmp_path))
    out = run_sweep(spec, jobs=2, progress=False)
    assert (out.computed, out.skipped, out.failed) == (6, 0, 0)
    t = out.table
    # full factorial, last key fastest, in run-file order
    assert list(zip(t["a"], t["b"])) == [(0.5, -1.0), (0.5, 0.25), (1.0, -1.0), (1.0, 0.25),
                                         (2.0, -1.0), (2.0, 0.25)]
    assert list(t["point"]) == list(range(6))
    np.testing.assert_array_equal(t["f"], 2.0 * (t["a"] ** 2 + 3.0 * t["b"]))
    np.testing.assert_array_equal(t["g"], t["a"] * t["b"])
    seeds = [point_seed(7, {"a": a, "b": b}) for a, b in zip(t["a"], t["b"])]
    assert list(t["seed"]) == seeds and len(set(seeds)) == 6
    np.testing.assert_array_equal(t["u"], [np.random.default_rng(s).uniform() for s in seeds])
    assert (t["status"] == "ok").all() and (t["error"] == "").all()
    assert (t["wall_time_s"] >= 0).all()
    assert list(t.columns) == ["point", "a", "b", "f", "g", "u", "seed", "wall_time_s",
                               "status", "error"]
    # the CSV round-trips every float exactly
    back = load_results(out.path)
    pd.testing.assert_frame_equal(back, t, check_dtype=False)


def test_point_seed_depends_on_the_point_only():
    s = point_seed(7, {"a": 1.0, "b": 2.0})
    assert s == point_seed(7, {"b": 2.0, "a": 1.0})       # key order irrelevant
    assert s != point_seed(8, {"a": 1.0, "b": 2.0})       # the root seed matters
    assert s != point_seed(7, {"a": 1.0, "b": 2.5})
    assert 0 <= s < 2 ** 63


def _markers(calls_dir):
    out = {}
    for name in os.listdir(calls_dir):
        key = "_".join(name.split("_")[:2])
        out[key] = out.get(key, 0) + 1
    return out


@pytest.mark.parametrize("jobs", ["1", "2"])
def test_resume_after_kill_computes_only_the_missing_points(tmp_path, jobs):
    calls = tmp_path / "calls"
    calls.mkdir()
    run = _write(tmp_path / "counted.yaml", f"""
function: sweep_functions:counted
seed: 1
grid:
  a: [1, 2, 3, 4]
  b: [0, 1]
constants: {{calls_dir: "{calls}", delay_s: 0.4}}
output: {tmp_path / "counted.csv"}
""")
    rows = tmp_path / "counted.csv.rows.jsonl"
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(TESTS), os.environ["PYTHONPATH"]]))
    proc = subprocess.Popen([sys.executable, "-m", "machdyn", "sweep", str(run), "--jobs", jobs,
                             "--no-progress"], env=env, start_new_session=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            if rows.exists() and rows.read_text().count("\n") >= 3:
                break
            time.sleep(0.05)
        else:
            pytest.fail("the sweep never recorded 3 points: "
                        + proc.stderr.read().decode() if proc.poll() is not None else "")
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # the process group this test started
        proc.wait(timeout=30)
    finished_before = {(r["a"], r["b"]) for r in map(json.loads, rows.read_text().splitlines())}
    assert 3 <= len(finished_before) < 8, "the kill came too late to test anything"
    before = _markers(calls)
    # a torn line, as a write cut by the kill would leave
    with open(rows, "a") as fh:
        fh.write('{"point": 7, "a": 4, "b"')
    out = run_sweep(run, jobs=int(jobs), progress=False)
    after = _markers(calls)
    assert out.skipped == len(finished_before)
    assert out.computed == 8 - len(finished_before)
    assert sum(after.values()) - sum(before.values()) == out.computed
    for a, b in finished_before:                        # never called again
        assert after[f"a{a}_b{b}"] == 1
    assert (out.table["status"] == "ok").all() and len(out.table) == 8
    np.testing.assert_array_equal(out.table["f"], out.table["a"] + 10.0 * out.table["b"])
    # a third run computes nothing
    again = run_sweep(run, jobs=1, progress=False)
    assert (again.computed, again.skipped) == (0, 8)
    assert sum(_markers(calls).values()) == sum(after.values())


def test_changed_grid_is_refused_unless_restart(tmp_path):
    path = _analytic_file(tmp_path)
    run_sweep(path, jobs=1, progress=False)
    path.write_text(path.read_text().replace("b: [-1.0, 0.25]", "b: [-1.0, 0.5]"))
    with pytest.raises(MachdynInputError) as err:
        run_sweep(path, jobs=1, progress=False)
    assert "grid/points" in str(err.value) and "--restart" in err.value.fix
    assert err.value.file == str(path)
    out = run_sweep(path, jobs=1, restart=True, progress=False)
    assert (out.computed, out.skipped) == (6, 0)
    # a changed root seed changes every point's seed: refused too
    path.write_text(path.read_text().replace("seed: 7", "seed: 8"))
    with pytest.raises(MachdynInputError, match="changed: seed"):
        run_sweep(path, jobs=1, progress=False)


def test_changed_function_signature_is_refused(tmp_path):
    mod = tmp_path / "sweepmod_sig.py"
    mod.write_text("def f(a, k=1.0):\n    return {'y': a * k}\n")
    sys.path.insert(0, str(tmp_path))
    try:
        run = _write(tmp_path / "sig.yaml", f"function: sweepmod_sig:f\nseed: 0\n"
                                            f"grid: {{a: [1.0, 2.0]}}\noutput: {tmp_path / 's.csv'}\n")
        run_sweep(run, jobs=1, progress=False)
        mod.write_text("def f(a, k=2.0):\n    return {'y': a * k}\n")
        sys.modules.pop("sweepmod_sig", None)
        import importlib
        importlib.invalidate_caches()
        with pytest.raises(MachdynInputError, match="changed: function signature"):
            run_sweep(run, jobs=1, progress=False)
    finally:
        sys.path.remove(str(tmp_path))
        sys.modules.pop("sweepmod_sig", None)


def test_changed_package_code_is_a_different_sweep_and_stale_restarts_it(tmp_path):
    """Results made by other code are not resumed: a body edit that keeps the signature
    is refused (named), ``restart="stale"`` recomputes it, and resumes an unchanged one."""
    pkg = tmp_path / "sweeppkg_code"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "law.py").write_text("def f(a):\n    return {'y': 2.0 * a}\n")
    sys.path.insert(0, str(tmp_path))
    try:
        run = _write(tmp_path / "code.yaml", f"function: sweeppkg_code.law:f\nseed: 0\n"
                                             f"grid: {{a: [1.0, 2.0]}}\n"
                                             f"output: {tmp_path / 'c.csv'}\n")
        assert run_sweep(run, jobs=1, progress=False).computed == 2
        # unchanged code: "stale" resumes (nothing recomputed)
        out = run_sweep(run, jobs=1, restart="stale", progress=False)
        assert (out.computed, out.skipped) == (0, 2)
        # another file of the same package changes: same signature, other code
        (pkg / "helper.py").write_text("SCALE = 3.0\n")
        from machdyn.sweep._spec import _package_digest
        _package_digest.cache_clear()
        with pytest.raises(MachdynInputError, match="source code of the function's package"):
            run_sweep(run, jobs=1, progress=False)
        out = run_sweep(run, jobs=1, restart="stale", progress=False)
        assert (out.computed, out.skipped) == (2, 0)
        np.testing.assert_array_equal(out.table["y"], [2.0, 4.0])
        with pytest.raises(MachdynInputError, match="restart must be"):
            run_sweep(run, jobs=1, restart="yes", progress=False)
    finally:
        sys.path.remove(str(tmp_path))
        for name in ("sweeppkg_code", "sweeppkg_code.law"):
            sys.modules.pop(name, None)


def test_stale_restart_also_discards_a_table_without_record(tmp_path):
    path = _analytic_file(tmp_path)
    (tmp_path / "out.csv").write_text("point,a\n0,1\n")
    out = run_sweep(path, jobs=1, restart="stale", progress=False)
    assert (out.computed, out.skipped) == (6, 0)


def test_existing_table_without_record_is_refused(tmp_path):
    path = _analytic_file(tmp_path)
    (tmp_path / "out.csv").write_text("point,a\n0,1\n")
    with pytest.raises(MachdynInputError, match="no sweep record"):
        run_sweep(path, jobs=1, progress=False)


@pytest.mark.parametrize("body,field,words", [
    ("function: sweep_functions:analytic\nseed: 1\ngird: {a: [1]}\n", "gird", "grid"),
    ("function: sweep_functions:analytic\nseed: 1\ngrid: {}\n", "grid", "at least one"),
    ("function: sweep_functions:analytic\nseed: 1\ngrid: {a: [], b: [1]}\n", "grid.a",
     "at least one value"),
    ("function: sweep_functions:analytic\nseed: 1\ngrid: {a: 1.0, b: [1]}\n", "grid.a",
     "[value, ...]"),
    ("function: no_such_module_xyz:f\nseed: 1\ngrid: {a: [1], b: [2]}\n", "function",
     "PYTHONPATH"),
    ("function: sweep_functions:analytc\nseed: 1\ngrid: {a: [1], b: [2]}\n", "function",
     "analytic"),
    ("function: sweep_functions:analytic\nseed: 1\ngrid: {a: [1], c: [2]}\n", "function",
     "rename"),
    ("function: sweep_functions:analytic\nseed: 1\ngrid: {a: [1]}\n", "function", "'b'"),
    ("function: sweep_functions:analytic\nseed: -3\ngrid: {a: [1], b: [2]}\n", "seed",
     "seed: 12345"),
    ("function: sweep_functions:analytic\ngrid: {a: [1], b: [2]}\n", "seed", "seed:"),
    ("function: sweep_functions:analytic\nseed: 1\ngrid: {a: [1], b: [2]}\n"
     "points: [{a: 1, b: 2}]\n", "grid", "one of the two"),
    ("function: sweep_functions:analytic\nseed: 1\npoints: [{a: 1, b: 2}, {a: 1, b: 2}]\n",
     "points[1]", "once"),
    ("function: sweep_functions:analytic\nseed: 1\ngrid: {a: [1], b: [2]}\noutput: x.parquet\n",
     "output", ".csv"),
    ("function: sweep_functions:analytic\nseed: 1\ngrid: {a: [1], b: [2]}\nconstants: {a: 3}\n",
     "grid.a", "one place"),
    ("function: sweep_functions:analytic\nseed: 1\npoints: [{a: 1, b: 2}, {a: 1}]\n",
     "points[1]", "same parameters"),
    ("function: sweep_functions:analytic\nseed: 1\ngrid: {a: [1], seed: [2]}\n",
     "grid.seed", "reserved"),
])
def test_bad_run_files_name_file_field_and_fix(tmp_path, body, field, words):
    path = _write(tmp_path / "bad.yaml", body)
    with pytest.raises(MachdynInputError) as err:
        load_sweep_file(path)
    e = err.value
    assert e.file == str(path) and e.field == field, str(e)
    assert e.fix and words in (e.fix + e.what), str(e)


def test_failed_point_is_recorded_and_retried(tmp_path, capsys):
    from machdyn.cli import main

    path = _write(tmp_path / "fail.yaml", f"function: sweep_functions:failing\nseed: 0\n"
                                          f"grid: {{a: [1, 2, 3]}}\noutput: {tmp_path / 'f.csv'}\n")
    assert main(["sweep", str(path), "--jobs", "1", "--no-progress"]) == 1
    t = load_results(tmp_path / "f.csv")
    assert list(t["status"]) == ["ok", "error", "ok"]
    assert "ValueError: a == 2 is not allowed" in t["error"][1]
    assert list(t["twice"][[0, 2]]) == [2, 6]
    assert "point 1: ValueError" in capsys.readouterr().err
    out = run_sweep(path, jobs=1, progress=False)         # only the failed point again
    assert (out.computed, out.skipped, out.failed) == (1, 2, 1)


def test_cli_help_and_check(tmp_path):
    out = subprocess.run([sys.executable, "-m", "machdyn", "sweep", "--help"],
                         capture_output=True, text=True)
    assert out.returncode == 0
    for w in ("RUNFILE", "--scheduler", "--jobs", "--restart"):
        assert w in out.stdout
    code = ("import sys; from machdyn.cli import build_parser; build_parser().format_help(); "
            "print('machdyn.sweep' in sys.modules, 'dask' in sys.modules)")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert res.stdout.split() == ["False", "False"], res.stderr
    path = _analytic_file(tmp_path)
    from machdyn.cli import main
    assert main(["check", str(path)]) == 0


def test_dask_local_cluster_gives_the_local_table(tmp_path):
    distributed = pytest.importorskip("distributed")
    import dask

    for name in ("distributed", "distributed.scheduler", "distributed.worker",
                 "distributed.nanny", "distributed.core", "distributed.http.proxy"):
        logging.getLogger(name).setLevel(logging.ERROR)
    spec_local = load_sweep_file(_analytic_file(tmp_path), output=tmp_path / "local.csv")
    spec_dask = load_sweep_file(_analytic_file(tmp_path), output=tmp_path / "dask.csv")
    local = run_sweep(spec_local, jobs=2, progress=False).table
    from machdyn.cli import main

    t0 = time.monotonic()
    with dask.config.set({"distributed.worker.daemon": False,
                          "distributed.admin.system-monitor.gil.enabled": False}):
        with distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1,
                                      dashboard_address=None, silence_logs=logging.ERROR,
                                      host="127.0.0.1") as cluster:
            out = run_sweep(spec_dask, scheduler=cluster.scheduler_address, progress=False)
            # the command line on the same cluster
            cli_file = _write(tmp_path / "cli.yaml", _analytic_file(tmp_path).read_text()
                              .replace("out.csv", "cli.csv"))
            assert main(["sweep", str(cli_file), "--scheduler", cluster.scheduler_address,
                         "--no-progress"]) == 0
    assert time.monotonic() - t0 < 20
    assert (out.computed, out.failed) == (6, 0)
    cols = [c for c in local.columns if c != "wall_time_s"]
    pd.testing.assert_frame_equal(out.table[cols], local[cols])
    pd.testing.assert_frame_equal(load_results(out.path)[cols], local[cols], check_dtype=False)
    pd.testing.assert_frame_equal(load_results(tmp_path / "cli.csv")[cols], local[cols],
                                  check_dtype=False)


def test_shipped_sweep_files_load_and_the_contact_ratio_chart_runs(tmp_path):
    import math

    from machdyn.kinematics import SpurGearPair
    from machdyn.paths import repo_root

    files = sorted((repo_root() / "params" / "sweeps").glob("*.yaml"))
    assert files
    for f in files:
        load_sweep_file(f)
    spec = load_sweep_file(repo_root() / "params/sweeps/spur_gear_contact_ratio.yaml",
                           output=tmp_path / "chart.csv")
    t = run_sweep(spec, jobs=1, progress=False).table
    assert len(t) == 24 and (t["status"] == "ok").all()
    for _, r in t.iterrows():
        g = SpurGearPair(int(r["pinion_teeth"]), int(r["gear_teeth"]), 0.003,
                         math.radians(r["pressure_angle_deg"]))
        assert r["contact_ratio"] == g.transverse_contact_ratio
    # more teeth, longer contact; a larger pressure angle, shorter
    z20 = t[t["pressure_angle_deg"] == 20.0].set_index(["pinion_teeth", "gear_teeth"])
    z25 = t[t["pressure_angle_deg"] == 25.0].set_index(["pinion_teeth", "gear_teeth"])
    assert (z25["contact_ratio"] < z20["contact_ratio"]).all()
    assert z20.loc[(30, 100), "contact_ratio"] > z20.loc[(17, 36), "contact_ratio"]


def test_local_workers_fork_with_the_function_module_imported(tmp_path):
    # a fresh interpreter (its fork server starts with this sweep): the workers find the
    # sweep function's module already imported by the server (preload), not by themselves
    run = tmp_path / "pre.yaml"
    run.write_text(f"function: sweep_functions:import_process\nseed: 1\n"
                   f"grid:\n  a: [1, 2, 3, 4]\noutput: {tmp_path / 'pre.csv'}\n")
    code = ("import sys\nfrom machdyn.sweep import run_sweep\n"
            "if __name__ == '__main__':\n"
            f"    t = run_sweep({str(run)!r}, jobs=2, progress=False).table\n"
            "    print(t.imported_here.tolist(), t.status.tolist(), t.pid.nunique())\n")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(Path(__file__).parent),
                                                       os.environ.get("PYTHONPATH", "")]))
    script = tmp_path / "main.py"
    script.write_text(code)
    out = subprocess.run([sys.executable, str(script)], env=env, capture_output=True, text=True,
                         timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.strip().splitlines()[-1].startswith("[0, 0, 0, 0] ['ok', 'ok', 'ok', 'ok']")
