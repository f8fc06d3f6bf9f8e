"""The kernel specialised to a model's structure gives the generic kernel's numbers.

Reference: the generic, data-driven kernel :func:`machdyn.integrators.fd_kernel.fd_kernel`
(itself checked against analytic solutions and solve_ivp in test_integrators.py). The
specialised kernel runs the same element functions and the same time loop with the
structure bound to literals, so the histories must be identical (bit for bit) on every
model shipped in params/models/ and (tests/test_specialise_truth.py) on the virtual bench's
truth mechanism. A new structure compiles once (~20 s on the shared 2-core machine), then
loads from the disk cache.
"""
from __future__ import annotations

import re

import numpy as np
import pytest
import yaml

from machdyn.integrators import specialise as S
from machdyn.models import load_model, simulate
from machdyn.paths import resolve

from _specialise_check import assert_specialised_equals_generic


#: the papers' large models: their specialised modules take minutes to compile on a loaded
#: 2-core machine (one module per element, 20-40 elements), so `make test` (CI) checks them
#: under `make validate` (marker `slow`); every element type they use is also in a small demo
#: model (demo_cam_rotating_2dof, demo_belt_cam_impact_2dof, ...) that CI does check
LARGE_MODELS = {"rivola2002_12dof", "rivola2002_valvetrain", "adams_gear_pair"}


def _models():
    out = []
    for f in sorted(resolve("params/models").glob("*.yaml")):
        if "model" in yaml.safe_load(f.read_text()):   # dalpiaz1992_truth.yaml is a table
            marks = [pytest.mark.slow] if f.stem in LARGE_MODELS else []
            out.append(pytest.param(f.stem, lambda f=f: load_model(f), marks=marks, id=f.stem))
    return out   # the bench's truth mechanism: tests/test_specialise_truth.py (another worker)


def test_every_large_model_exists():
    """The slow list names real model files (a renamed model must not drop out silently)."""
    stems = {f.stem for f in resolve("params/models").glob("*.yaml")}
    assert LARGE_MODELS <= stems


@pytest.mark.parametrize("name,make", _models())
def test_specialised_equals_generic_on_every_model(name, make):
    assert_specialised_equals_generic(name, make())


def test_edited_values_reuse_the_compiled_kernel():
    """Values (clearance, stiffness) are arrays: a variant compiles nothing new."""
    model = load_model(resolve("params/models/dalpiaz1992_3dof.yaml"))
    base = simulate(model, 0.02, kernel="specialised")
    kern = S.specialised_kernel(model.compile())
    n_mods = len(S.loaded_kernels())
    outs = []
    for g in (30e-6, 60e-6, 90e-6):
        edited = model.with_params("cam_roller", clearance_total=g).with_params(
            "lever", stiffness=2.5e6)
        assert S.structure_key(edited.compile()) == S.structure_key(model.compile())
        outs.append(simulate(edited, 0.02, kernel="specialised").acceleration)
    assert len(S.loaded_kernels()) == n_mods
    assert len(kern.signatures) == 1
    assert S.max_kernel_signatures() == 1
    # and the values did reach the kernel
    assert not np.array_equal(outs[0], outs[2])
    assert not np.array_equal(outs[0], base.acceleration)


def test_structure_change_gives_a_new_key_and_auto_falls_back_to_generic(tmp_path, monkeypatch):
    """Adding an element changes the structure; ``auto`` never compiles implicitly."""
    model = load_model(resolve("params/models/dalpiaz1992_3dof.yaml"))
    cut = model.without_element("guide_friction")
    assert S.structure_key(cut.compile()) != S.structure_key(model.compile())
    monkeypatch.setenv("MACHDYN_KERNEL_CACHE", str(tmp_path))
    S._KERNELS.pop(S.structure_key(cut.compile()), None)
    assert S.select_kernel(cut.compile(), "auto")[1] == "generic"
    assert S.select_kernel(cut.compile(), "generic")[1] == "generic"


def test_generated_source_binds_the_structure():
    """The generated module holds literal structure, the element functions and the loop."""
    cm = load_model(resolve("params/models/dalpiaz1992_3dof.yaml")).compile()
    src = S.kernel_source(S.structure_key(cm))
    assert "def element_force_0(" in src and "def friction_step_3(" in src
    assert re.search(r"endpoint_input\(ipv\[\d+\]", src)      # cam_roller: a = the cam input
    assert re.search(r"endpoint_coupled\(ipv\[\d+\]", src)    # rod: a = the coupled y2
    assert "def fd_kernel(" in src
    compile(src, "generated", "exec")
    # sizes are structure: bound to literals in the copied loop (3 dofs, 28 channels)
    assert "    n_dof = 3\n" in src and "    n_ch = 28\n" in src
    # values stay arrays, read once per call into the tuples fpv/ipv: no read of a value
    # array at a literal index is left anywhere else in the module
    fill = [ln for ln in src.splitlines() if ln.lstrip().startswith(("fpv = (", "ipv = ("))]
    assert len(fill) == 2 and "el_fp[2, 0]" in fill[0] and "ea_idx[0]" in fill[1]
    rest = "\n".join(ln for ln in src.splitlines() if ln not in fill)
    assert not re.search(r"\b(el_fp|el_ip)\[\d+, \d+\]|\b(ea_idx|eb_idx)\[\d+\]", rest)


def test_specialised_kernel_refuses_arrays_of_another_structure():
    """The sizes are compiled in: a call with another model's arrays raises, never reads
    out of bounds."""
    from machdyn.integrators.fd_kernel import channel_count, work_buffer
    cm = load_model(resolve("params/models/dalpiaz1992_3dof.yaml")).compile()
    kern = S.specialised_kernel(cm)
    n, nch = 40, channel_count(cm.mass.size, cm.n_couplings, cm.el_type.size, 1)
    x = np.zeros((1, n + 1))
    args = (1e-5, n, 4, cm.mass, cm.w_init, cm.v_init, x, x, x, np.zeros((0, n + 1)),
            *cm.fd_arrays, np.zeros((0, 0)))
    wk = work_buffer(cm.mass.size, cm.n_couplings, cm.el_type.size, 1, 0)
    assert kern(*args, np.zeros((n // 4, nch)), wk) == n // 4
    with pytest.raises(ValueError, match="another structure"):
        kern(*args, np.zeros((n // 4, nch + 1)), wk)


def test_result_histories_are_assembled_only_when_read():
    """Lazy assembly: a group is decimated on first read; reading one leaves the others."""
    model = load_model(resolve("params/models/dalpiaz1992_3dof.yaml"))
    r = simulate(model, 0.05, output_rate_hz=20000)
    assert "acceleration" not in r._cache and "energy" not in r._cache
    a = r.coordinate("y3", "acceleration")
    assert "acceleration" in r._cache and "element_force" not in r._cache
    assert a.shape == r.time_s.shape
    # the decimated history follows the every-step one (block + FIR of the same run):
    # compare at the output times, away from the FIR edges
    full = simulate(model, 0.05, dt_s=r.info["dt_s"])
    y = np.interp(r.time_s, full.time_s, full.coordinate("y3", "position"))
    sel = slice(20, -20)
    assert np.max(np.abs(r.coordinate("y3", "position")[sel] - y[sel])) < \
        1e-3 * np.ptp(y)
