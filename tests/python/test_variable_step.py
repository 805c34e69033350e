"""The master's variable macro step (step doubling with rollback) on the two-mass oscillator:
a tighter tolerance takes more, smaller steps and gives a smaller error against the exact
solution exp(At)z0."""

import csv
import math
import subprocess

import numpy as np
import pytest

from conftest import REPO, TRIBODYN

OSCILLATOR = "fmu/systems/oscillator/oscillator.ssd"

# z = (x1, v1, x2, v2); m1 = m2 = 1, k1 = 10, kc = 100, k2 = 1000, undamped (benchmark case 1).
A = np.array([[0, 1, 0, 0], [-110, 0, 100, 0], [0, 0, 0, 1], [100, 0, -1100, 0]], float)
Z0 = np.array([0, 100, 0, -100.0])


def exact(t):
    w, v = np.linalg.eig(A)
    return (v @ (np.linalg.solve(v, Z0) * np.exp(w * t))).real


def run(tolerance, tmp_path, algorithm="gauss-seidel"):
    out = tmp_path / f"vs_{algorithm}_{tolerance}.csv"
    p = subprocess.run([str(TRIBODYN), "simulate", OSCILLATOR, "--algorithm", algorithm, "--extrapolation", "2", "--step", "1e-3",
                        "--step-tolerance", str(tolerance), "--output", str(out), "--record", "a.x1,b.x2"],
                       cwd=REPO, capture_output=True, text=True, check=True)
    rows = [[float(x) for x in r] for r in list(csv.reader(out.open()))[1:]]
    error = max(max(abs(r[1] - exact(r[0])[0]), abs(r[2] - exact(r[0])[2])) for r in rows)
    return len(rows), error, p.stdout


def test_tighter_tolerance_means_smaller_steps_and_error(tmp_path):
    # Measured: 1e-5 → 1299 steps, 0.041 m; 1e-7 → 4063 steps, 0.0012 m (amplitude 9.2 m). The
    # assertions: more steps, an error at least 10 times smaller, and under 5e-3 m at 1e-7.
    coarse_steps, coarse_error, _ = run(1e-5, tmp_path)
    fine_steps, fine_error, summary = run(1e-7, tmp_path)
    assert fine_steps > 2 * coarse_steps
    assert fine_error < coarse_error / 10
    assert fine_error < 5e-3
    assert " rejected" in summary


def test_the_variable_step_works_with_the_linear_implicit_coupling(tmp_path):
    # Step doubling from saved states around linear-implicit steps (each with its own perturbed
    # re-steps). Measured at 1e-7: 2682 steps, 185 rejected, 5.4e-4 m (Gauss-Seidel: 4063 steps,
    # 1.2e-3 m). Checked: under 2e-3 m, with rejections, in fewer steps than Gauss-Seidel.
    steps, error, summary = run(1e-7, tmp_path, "linear-implicit")
    gs_steps, _, _ = run(1e-7, tmp_path)
    assert error < 2e-3, error
    assert " 0 rejected" not in summary, summary
    assert steps < gs_steps, (steps, gs_steps)


def max_error(tmp_path, tag, *args, every=1):
    out = tmp_path / f"{tag}.csv"
    subprocess.run([str(TRIBODYN), "simulate", OSCILLATOR, "--output", str(out), "--record", "a.x1,b.x2", *args],
                   cwd=REPO, capture_output=True, text=True, check=True)
    rows = [[float(x) for x in r] for r in list(csv.reader(out.open()))[1:]][::every]
    return max(max(abs(r[1] - exact(r[0])[0]), abs(r[2] - exact(r[0])[2])) for r in rows)


@pytest.mark.parametrize("slow", ["a", "b"])
def test_multi_rate_converges_like_the_slow_rate(tmp_path, slow):
    # One component steps once every two macro steps (--rate a=2 or b=2), compared at its own
    # communication points (every second row). Each connection's held-input error is second order
    # (linear extrapolation); in the multi-rate run the slow component's connections keep the
    # error of the step 2H and the fast one's get that of H, so its error lies between the
    # single-rate runs at H and at 2H, and halving H divides it by four (log2 of the ratio within
    # 0.5 of 2, the order decided). Measured at H = 0.5 ms: 0.02655 (a slow), 0.02653 (b slow)
    # between 0.00681 and 0.02724; ratios 4.00, 4.00. The stiff side b slow, when the exchange
    # at a mid-window point read b's output from its window's end, gave 0.911 and order 1.09.
    args = ["--algorithm", "jacobi", "--extrapolation", "1"]
    rate = ["--rate", f"{slow}=2"]
    multi = max_error(tmp_path, f"multi_{slow}", *args, "--step", "5e-4", *rate, every=2)
    finer = max_error(tmp_path, f"finer_{slow}", *args, "--step", "2.5e-4", *rate, every=2)
    single_slow = max_error(tmp_path, f"single_1ms_{slow}", *args, "--step", "1e-3")
    single_fast = max_error(tmp_path, f"single_05ms_{slow}", *args, "--step", "5e-4")
    assert single_fast < multi <= single_slow, (single_fast, multi, single_slow)
    assert abs(math.log2(multi / finer) - 2.0) < 0.5, multi / finer


def test_output_interval_samples_the_same_run(tmp_path):
    # --output-interval 0.1 s records 101 rows of the same run: at 0, 0.1, …, 10 s, equal to the
    # every-step recording at those times (exact: the same steps).
    every = tmp_path / "every.csv"
    sparse = tmp_path / "sparse.csv"
    for out, extra in [(every, []), (sparse, ["--output-interval", "0.1"])]:
        subprocess.run([str(TRIBODYN), "simulate", OSCILLATOR, "--output", str(out), "--record", "a.x1", *extra],
                       cwd=REPO, capture_output=True, text=True, check=True)
    full = {round(float(r[0]), 9): float(r[1]) for r in list(csv.reader(every.open()))[1:]}
    rows = [[float(x) for x in r] for r in list(csv.reader(sparse.open()))[1:]]
    assert len(rows) == 101
    for k, (t, x) in enumerate(rows):
        assert abs(t - 0.1 * k) < 1e-9
        assert x == full[round(t, 9)]
