"""The specialised kernel gives the generic kernel's numbers on the virtual bench's truth
mechanism (the check of tests/test_specialise.py; a file of its own, so that its cold
compile of a large structure runs on the other pytest-xdist worker)."""
from __future__ import annotations

from _specialise_check import assert_specialised_equals_generic


def test_specialised_equals_generic_on_the_bench_truth_mechanism():
    from machdyn.studies import truth_model
    assert_specialised_equals_generic("bench_truth_mechanism", truth_model())
