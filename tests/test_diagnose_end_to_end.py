"""End-to-end diagnose() on concealed cases built from paper 1's model: the effect is hidden
below the single-cycle noise (noise RMS 1.5x the effect's RMS per cycle) and recovered
through the cycle average; the FULL vocabulary is enabled. Recordings are machdyn.io
Recordings (synthetic=True), so the diagnose() input path is the real one."""
import json

import numpy as np
import pytest

from machdyn.diagnose import diagnose, simulated_recording, validate_report
from machdyn.models import load_model, simulate
from machdyn.paths import resolve

F_CYCLE = 500 / 60
N_CYCLES = 40


@pytest.fixture(scope="module")
def paper1():
    return load_model(resolve("params/models/dalpiaz1992_3dof.yaml"))


def _effect_rms(truth, base):
    t = N_CYCLES / F_CYCLE
    a = simulate(truth, t, output_rate_hz=10000).coordinate("y3", "acceleration")
    b = simulate(base, t, output_rate_hz=10000).coordinate("y3", "acceleration")
    return float(np.sqrt(np.mean((a - b)[a.size // 4:] ** 2)))


@pytest.fixture(scope="module")
def friction_case(paper1, tmp_path_factory):
    # (a) the guide's Coulomb friction (mu |F_rod| tan psi + Fls, Fls = 10 N) is removed
    # from the model but present in the "recording"
    base = paper1.without_element("guide_friction")
    noise = 1.5 * _effect_rms(paper1, base)
    rec = simulated_recording(paper1, channel_dof="y3", n_cycles=N_CYCLES,
                              cycle_frequency_hz=F_CYCLE, noise_sigma=noise, seed=11)
    out = tmp_path_factory.mktemp("diag_friction")
    res = diagnose(base, rec, jobs=2, seed=0, max_steps=2, out_dir=out, progress=False)
    return res, noise, out


@pytest.mark.slow  # ~220 s on 2 cores (adaptive settling, 13 cycles per fit): make validate
def test_friction_hidden_below_single_cycle_noise_is_named_on_y3(friction_case):
    res, noise, _ = friction_case
    assert res.verdict == "missing_physics"
    best = res.best
    assert (best.effect, best.where.dofs) == ("coulomb_friction", ("y3",))
    # the fitted seal force is near the true Fls = 10 N (the guide's mu|N| part is folded into
    # a constant-ratio mu, so allow 30 %)
    assert best.params["seal_force"]["value"] == pytest.approx(10.0, rel=0.3)
    # held-out NRMSE improves by >= 50 % (issue 5's proof criterion)
    assert best.heldout_nrmse_after <= 0.5 * best.heldout_nrmse_before
    assert best.p_value < 0.01 and best.bic_delta < 0


@pytest.mark.slow  # ~220 s on 2 cores (adaptive settling, 13 cycles per fit): make validate
def test_report_and_files_are_written(friction_case):
    res, _, out = friction_case
    doc = json.loads((out / "report.json").read_text())
    validate_report(doc)
    assert doc["best"]["effect"] == "coulomb_friction"
    assert doc["sequence"][0]["effect"] == "coulomb_friction"
    md = (out / "report.md").read_text()
    assert "Coulomb friction on y3" in md and "held-out NRMSE" in md
    for name in ("diagnose_fit.png", "diagnose_scalogram.png", "diagnose_ranking.png"):
        assert (out / name).stat().st_size > 1000


def test_null_recording_is_no_significant_mismatch(paper1):
    # the recording is the model + white noise (30 m/s^2): nothing to find at alpha = 0.01
    rec = simulated_recording(paper1, channel_dof="y3", n_cycles=24, cycle_frequency_hz=F_CYCLE,
                              noise_sigma=30.0, seed=3)
    res = diagnose(paper1, rec, seed=0, progress=False)
    assert res.verdict == "no_significant_mismatch"
    assert res.report["best"] is None and res.steps == []


def test_cli_parser_has_the_documented_options():
    import argparse
    from machdyn.diagnose._cli import add_diagnose_parser
    p = argparse.ArgumentParser()
    add_diagnose_parser(p.add_subparsers(dest="command"))
    a = p.parse_args(["diagnose", "--model", "m.yaml", "--recording", "r.csv", "--channel", "acc",
                      "--out", "o", "--effects", "backlash,coulomb_friction", "--jobs", "2"])
    assert (a.model, a.recording, a.channel, a.out, a.effects, a.jobs) == \
        ("m.yaml", "r.csv", "acc", "o", "backlash,coulomb_friction", 2)
