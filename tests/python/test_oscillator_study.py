"""The two-mass oscillator benchmark through the master (`tribodyn oscillator-study`): every
scheme converges at its order, and the best one at H = 1e-3 s is under 1e-3 m (amplitude 9.2 m)."""

import csv
import io
import math
import subprocess

import pytest

from conftest import REPO, TRIBODYN


@pytest.fixture(scope="module")
def study():
    out = subprocess.run([str(TRIBODYN), "oscillator-study"], cwd=REPO, capture_output=True, text=True, check=True)
    rows = list(csv.DictReader(io.StringIO(out.stdout)))
    return {(r["algorithm"], int(r["extrapolation"]), float(r["step"])): float(r["max_error"]) for r in rows}


# Expected global order: held inputs (order 0) are first order; the inputs' polynomial of order k
# followed over the step (the oscillators interpolate their inputs) makes the scheme order k + 1.
@pytest.mark.parametrize("algorithm", ["jacobi", "gauss-seidel", "iterative", "linear-implicit"])
@pytest.mark.parametrize("extrapolation,order", [(0, 1), (1, 2), (2, 3)])
def test_each_scheme_converges_at_its_order(study, algorithm, extrapolation, order):
    # The observed order between H = 1e-3 and 5e-4 s is within 0.3 of the expected one.
    coarse, fine = study[(algorithm, extrapolation, 1e-3)], study[(algorithm, extrapolation, 5e-4)]
    observed = math.log2(coarse / fine)
    assert abs(observed - order) < 0.3, f"{algorithm}/{extrapolation}: order {observed:.2f}"


def test_the_best_scheme_is_far_better_than_jacobi_zero_order_hold(study):
    best = min(v for (a, k, h), v in study.items() if h == 1e-3)
    assert best < 1e-3
    assert study[("jacobi", 0, 1e-3)] > 100 * best
