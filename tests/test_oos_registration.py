"""The out-of-sample suite of issue 13 is registered before tuning: its test part is frozen.

``params/suites/diagnose_oos_paper1.yaml`` fixes the cases, seeds, split and scoring rule
before any issue-13 change to the diagnoser. This test pins a hash of everything that
defines the **test** part (cases, nulls, acquisition, noise, base perturbation, cycles):
editing any of it fails here. A deliberate new suite version bumps ``version`` and this
hash in the same commit, and the report keeps the old version's score.
"""
from __future__ import annotations

import hashlib
import json

from machdyn.params import load_yaml
from machdyn.paths import resolve

SUITE_FILE = "params/suites/diagnose_oos_paper1.yaml"
#: sha256 of the frozen part of version 1 (registered 2026-12-16)
FROZEN_SHA256 = {1: "7bfe1756e28f764e8cbe2e1da4fa61bd8ad39eec6abab9d87bb97914938d5526"}
KNOWN_EFFECT_NAMES = {
    "backlash", "coulomb_friction", "hertz_contact", "squeeze_film", "unmodelled_mode",
    "profile_error", "position_dependent_stiffness", "speed_fluctuation",
    "stiffness_change", "damping_change", "nonlinear_stiffness",
}


def _suite():
    return load_yaml(resolve(SUITE_FILE))


def _frozen_hash(d):
    test = [c for c in d["cases"] if c["split"] == "test"]
    frozen = {"version": d["version"], "test": test, "nulls": d["nulls"],
              "acquisition": d["acquisition"], "noise": d["noise_defaults"],
              "pert": d["base_perturbation_defaults"], "cycles": d["cycles"],
              "truth_integration": d["truth_integration"]}
    return hashlib.sha256(json.dumps(frozen, sort_keys=True, default=str).encode()).hexdigest()


def test_test_part_is_frozen():
    d = _suite()
    assert d["version"] in FROZEN_SHA256, "a new suite version needs its hash registered here"
    assert _frozen_hash(d) == FROZEN_SHA256[d["version"]], (
        f"{SUITE_FILE}: the test part of the out-of-sample suite changed after registration; "
        "bump `version` (a new suite) instead of editing the registered cases")


def test_hash_detects_an_edit():
    d = _suite()
    d["cases"][-1]["seed"] += 1
    assert _frozen_hash(d) != FROZEN_SHA256[1]


def test_cases_are_well_formed():
    d = _suite()
    ids = [c["id"] for c in d["cases"]]
    assert len(ids) == len(set(ids))
    seeds = [c["seed"] for c in d["cases"]]
    assert len(seeds) == len(set(seeds)), "every case has its own seed"
    splits = {c["split"] for c in d["cases"]}
    assert splits == {"dev", "test"}
    for c in d["cases"]:
        names = set(c.get("accept", [])) | set(c.get("accept_ambiguous_with", []))
        assert names <= KNOWN_EFFECT_NAMES, (c["id"], names - KNOWN_EFFECT_NAMES)
        assert c["family"] in {"within", "outside", "two_effects", "no_effect", "null_param_off"}
    test_families = {c["family"] for c in d["cases"] if c["split"] == "test"}
    # issue 13: effects outside the fitted families, two at once, and nulls are in the test part
    assert {"within", "outside", "two_effects", "no_effect"} <= test_families
    assert d["nulls"]["count"] >= 300
