"""A SYNTHETIC virtual bench of a hardening single-dof oscillator (issue 13, Sec. 7).

No measured hardening oscillator is in the shared data, so this bench stands in for one:
the truth is ``m x'' + c x' + k x + k3 x^3 = F(t)`` (the core's ``nonlinear_spring``,
``[k, 0, k3]`` to ground), driven by a recorded band-limited random force; the recordings
hold the force (load cell) and the displacement (a dof channel), each with white sensor
noise. The user's first model is **linear** (a ``spring_damper`` and an ``external_force``
whose law is ``recorded`` from the estimation file) — the forward setup of the issue.
Every value and seed comes from ``params/duffing_bench.yaml`` (SYNTHETIC, reconstructed).

The truth is simulated by the FD kernel at a step of ``1 / (32 fs)`` and point-sampled at
``fs`` (the diagnosis runs its models at the stable step nearest ``1 / fs``; the reference
path would take minutes per record on a loaded machine).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.signal import butter, sosfiltfilt

from machdyn.paths import resolve

__all__ = ["DuffingBench", "load_duffing_bench", "random_drive", "write_duffing_bench",
           "write_inverse_setup", "PARAMS_FILE", "LINK_FREQUENCY_FACTOR"]

#: inverse setup: the measured displacement moves the mass through a link whose local
#: natural frequency is this multiple of the diagnosis band (a rigid link within the band)
LINK_FREQUENCY_FACTOR = 50.0
#: damping ratio of that link (light: its phase lag 2 zeta f / f_link at the band top is 0.2 %)
LINK_DAMPING_RATIO = 0.05

PARAMS_FILE = "params/duffing_bench.yaml"


@dataclass(frozen=True)
class DuffingBench:
    """Values of ``params/duffing_bench.yaml`` (SI).

    Attributes
    ----------
    m, k, c : float
        Mass [kg], linear stiffness [N/m], damping [N s/m].
    k3 : float
        Cubic coefficient [N/m^3] (``k3_ratio_1mm k / (1 mm)^2``).
    drive_rms, drive_band_hz, fs_hz, duration_s : float
    displacement_noise_m, force_noise_n, diagnosis_band_hz : float
    seed_estimation, seed_validation : int
    """

    m: float
    k: float
    c: float
    k3: float
    drive_rms: float
    drive_band_hz: float
    fs_hz: float
    duration_s: float
    displacement_noise_m: float
    force_noise_n: float
    diagnosis_band_hz: float
    seed_estimation: int
    seed_validation: int


def load_duffing_bench(path=None) -> DuffingBench:
    """Read the bench values (``params/duffing_bench.yaml`` by default)."""
    from machdyn.params import load_table
    t = load_table(resolve(path or PARAMS_FILE))
    return DuffingBench(t["m"], t["k"], t["c"], t["k3_ratio_1mm"] * t["k"] / 1e-6,
                        t["drive_rms"], t["drive_band"], t["fs"], t["duration"],
                        t["displacement_noise"], t["force_noise"], t["diagnosis_band"],
                        int(t["seed_estimation"]), int(t["seed_validation"]))


def random_drive(fs_hz, duration_s, band_hz, rms, seed) -> np.ndarray:
    """Band-limited white Gaussian force: zero-phase 4th-order low-pass at ``band_hz``,
    scaled to ``rms`` [N] (``numpy.random.default_rng(seed)``)."""
    n = int(round(fs_hz * duration_s))
    rng = np.random.default_rng(int(seed))
    sos = butter(4, float(band_hz), fs=float(fs_hz), output="sos")
    f = sosfiltfilt(sos, rng.standard_normal(n))
    return f * (float(rms) / np.std(f))


def _spring_text(b: DuffingBench, dof: str, *, cubic: bool) -> str:
    """The model-file entry of the bench's spring from ground to ``dof``: the truth's
    hardening cubic (``k x + k3 x^3`` with the bench's damping) or the user's linear
    spring-damper."""
    if cubic:
        return (f"  - id: spring\n    type: nonlinear_spring\n    between: [ground, {dof}]\n"
                f"    coefficients: {{values: [{b.k!r}, 0, {b.k3!r}], force_unit: N, length_unit: m}}\n"
                f"    damping: {{value: {b.c!r}, unit: N*s/m}}\n"
                "    stability_deflection: {value: 6, unit: mm}\n")
    return (f"  - id: spring\n    type: spring_damper\n    between: [ground, {dof}]\n"
            f"    stiffness: {{value: {b.k!r}, unit: N/m}}\n"
            f"    damping: {{value: {b.c!r}, unit: N*s/m}}\n")


def _model_text(b: DuffingBench, record: str, *, cubic: bool) -> str:
    spring = _spring_text(b, "x", cubic=cubic)
    what = ("TRUTH of the SYNTHETIC Duffing bench (cubic spring)" if cubic else
            "the user's first, LINEAR model of the SYNTHETIC Duffing bench")
    return (f"model: duffing_bench_{'truth' if cubic else 'linear'}\n"
            f"description: {what} (machdyn.bench.duffing_bench, {PARAMS_FILE})\n"
            f"dofs:\n  - {{id: x, mass: {{value: {b.m!r}, unit: kg}}}}\n"
            f"elements:\n{spring}"
            f"  - id: drive\n    type: external_force\n    on: x\n"
            f"    law: {{law: recorded, file: {record}, channel: force}}\n")


def write_duffing_bench(out_dir, bench: DuffingBench | None = None, *, duration_s=None,
                        k3=None) -> dict:
    """Write the two SYNTHETIC records and the user's linear model into ``out_dir``.

    Parameters
    ----------
    out_dir : path
    bench : DuffingBench, optional
        Default :func:`load_duffing_bench`.
    duration_s : float, optional
        Shorter records (tests); default the params file's.
    k3 : float, optional
        Override of the truth's cubic coefficient [N/m^3] (0: a linear truth, a null case).

    Returns
    -------
    dict
        ``{"estimation": csv, "validation": csv, "model": linear model yaml,
        "truth_estimation", "truth_validation": truth model yaml}`` (paths).
    """
    from machdyn.io import Recording, write_recording
    from machdyn.models import load_model, simulate
    b = bench or load_duffing_bench()
    if k3 is not None:
        b = DuffingBench(**{**b.__dict__, "k3": float(k3)})
    dur = float(duration_s or b.duration_s)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    files = {}
    for name, seed in (("estimation", b.seed_estimation), ("validation", b.seed_validation)):
        force = random_drive(b.fs_hz, dur, b.drive_band_hz, b.drive_rms, seed)
        n = force.size
        drive_rec = Recording.from_arrays(
            b.fs_hz, {"force": force}, quantities={"force": "force"}, synthetic=True,
            source="machdyn duffing bench drive (noise-free, for the truth run)")
        drive_csv = write_recording(out / f"_drive_{name}.csv", drive_rec)
        truth_yaml = out / f"truth_{name}.yaml"
        truth_yaml.write_text(_model_text(b, drive_csv.name, cubic=True))
        truth = load_model(truth_yaml)
        # every step kept, then point-sampled at fs: the recorded x is the motion at the
        # sample instants (an ideal sensor; no decimation filter's gain/phase at the band top,
        # which the inverse setup's m omega^2 would amplify into a residual)
        res = simulate(truth, (n + 1) / b.fs_hz, dt_s=1.0 / (32 * b.fs_hz))
        x = res.coordinate("x")[::32][:n]
        rng = np.random.default_rng(int(seed) + 1)
        x_rec = x + b.displacement_noise_m * rng.standard_normal(n)
        f_rec = force + b.force_noise_n * rng.standard_normal(n)
        rec = Recording.from_arrays(
            b.fs_hz, {"force": f_rec, "x": x_rec},
            quantities={"force": "force", "x": "displacement"}, dofs={"x": "x"},
            synthetic=True,
            source=f"SYNTHETIC machdyn duffing bench ({PARAMS_FILE}), {name} record, seed "
                   f"{seed}: reference-path truth m x'' + c x' + k x + k3 x^3 = F, k3 = "
                   f"{b.k3:.6g} N/m^3")
        files[name] = write_recording(out / f"{name}.csv", rec)
        files[f"truth_{name}"] = truth_yaml
    model = out / "linear_model.yaml"
    model.write_text(_model_text(b, files["estimation"].name, cubic=False))
    files["model"] = model
    return files


def _inverse_model_text(b: DuffingBench, *, cubic: bool) -> str:
    k_link = float(b.m * (2 * np.pi * LINK_FREQUENCY_FACTOR * b.diagnosis_band_hz) ** 2)
    c_link = float(2 * LINK_DAMPING_RATIO * np.sqrt(k_link * b.m))
    spring = _spring_text(b, "body", cubic=cubic)
    return (f"model: duffing_bench_inverse_{'truth' if cubic else 'linear'}\n"
            "description: inverse setup of the SYNTHETIC Duffing bench - the measured displacement "
            "prescribes x_in, the model predicts the force (the reaction of x_in)\n"
            f"dofs:\n  - {{id: body, mass: {{value: {b.m!r}, unit: kg}}}}\n"
            "inputs:\n  - id: x_in\n    motion: {law: constant, value: {value: 0, unit: m}}\n"
            f"elements:\n  - id: link\n    type: spring_damper\n    between: [x_in, body]\n"
            f"    stiffness: {{value: {k_link!r}, unit: N/m}}\n"
            f"    damping: {{value: {c_link!r}, unit: N*s/m}}\n{spring}")


def write_inverse_setup(out_dir, files: dict, bench: DuffingBench | None = None) -> dict:
    """The inverse setup from the bench's records (:func:`write_duffing_bench` output).

    The same samples, with the displacement as the **drive** of input ``x_in`` and the
    force as the compared channel (the reaction of ``x_in``); a linear and a truth (cubic)
    inverse model. Returns ``{"estimation", "validation", "model", "truth"}`` paths.
    """
    from machdyn.io import Recording, load_recording, write_recording
    b = bench or load_duffing_bench()
    out = Path(out_dir)
    res = {}
    for name in ("estimation", "validation"):
        rec = load_recording(files[name])
        inv = Recording.from_arrays(
            rec.fs_hz, {"x": rec["x"], "force": rec["force"]},
            quantities={"x": "displacement", "force": "force"}, dofs={"x": "x_in", "force": "x_in"},
            roles={"x": "drive"}, synthetic=True, source=rec.source + " (inverse setup)")
        res[name] = write_recording(out / f"inverse_{name}.csv", inv)
    for key, cubic in (("model", False), ("truth", True)):
        p = out / f"inverse_{key}.yaml"
        p.write_text(_inverse_model_text(b, cubic=cubic))
        res[key] = p
    return res
