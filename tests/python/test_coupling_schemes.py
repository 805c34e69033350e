"""Tests that tell the coupling schemes apart (issue 25, item 4): a Gauss–Seidel that quietly
degraded to Jacobi, or a Jacobi that used new values, must fail here.

The case: the two-mass oscillator (OscillatorA, OscillatorB; m1 = m2 = 1, k1 = 10, kc = 100,
k2 = 1000, v(0) = (100, −100)) cut into a cascade: only a.coupling_force → b.coupling_force is
connected, so A sees x2 = 0 and moves on its own, x1'' = −110 x1, and drives B,
x2'' = −1000 x2 + 100 x1(t). The cascade is linear: its exact solution is exp(A t) z0.

With inputs held (extrapolation 0), Jacobi steps B over [t, t + H] with A's output at t and
Gauss–Seidel (A first) with A's output at t + H. The forcing errors, F(t_n) − F(t) and
F(t_n+1) − F(t), are opposite to first order in H, and B responds to them linearly, so the two
global errors are opposite: e_GS = −e_J + O(H²), while each is O(H). Checked at H = 1 and 0.5 ms
over 2 s: the least-squares ratio e_GS·e_J / e_J·e_J within 0.01 of −1 (measured −1.00008 and
−1.00005; a Gauss–Seidel that degraded to Jacobi gives +1); |e_J| falls at first order (ratio
in [1.8, 2.2], measured 2.00); |e_GS + e_J| falls at second order (ratio above 3.5, measured
4.0)."""

import csv
import shutil
import subprocess

import numpy as np

from conftest import FMU_DIR, REPO, TRIBODYN

SSD = REPO / "fmu" / "systems" / "oscillator" / "oscillator.ssd"
STOP = 2.0


def exact_x2(times):
    a = np.array([[0, 1, 0, 0], [-110, 0, 0, 0], [0, 0, 0, 1], [100, 0, -1000, 0]], float)
    w, v = np.linalg.eig(a)
    c = np.linalg.solve(v, np.array([0.0, 100.0, 0.0, -100.0]))
    return (v @ (c[:, None] * np.exp(np.outer(w, np.asarray(times))))).real[2]


def cascade(tmp_path):
    text = SSD.read_text()
    lines = [l for l in text.splitlines(keepends=True) if not ('startElement="b"' in l and "<ssd:Connection" in l)]
    assert sum("<ssd:Connection " in l for l in lines) == 1, "the cascade keeps only a -> b"
    (tmp_path / "cascade.ssd").write_text("".join(lines))
    for f in ["OscillatorA.fmu", "OscillatorB.fmu"]:
        shutil.copy(FMU_DIR / f, tmp_path / f)
    return tmp_path / "cascade.ssd"


def x2_error(system, algorithm, step):
    out = system.parent / f"{algorithm}_{step}.csv"
    proc = subprocess.run([str(TRIBODYN), "simulate", str(system), "--algorithm", algorithm, "--extrapolation", "0",
                           "--step", repr(step), "--stop-time", repr(STOP), "--output", str(out), "--record", "b.x2"],
                          cwd=REPO, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    with open(out, newline="") as f:
        rows = [[float(x) for x in r] for r in list(csv.reader(f))[1:]]
    t, x2 = np.array(rows).T
    return x2 - exact_x2(t)


def test_gauss_seidel_and_jacobi_errors_are_opposite_on_a_cascade(tmp_path):
    system = cascade(tmp_path)
    errors = {(a, h): x2_error(system, a, h) for a in ("jacobi", "gauss-seidel") for h in (1e-3, 5e-4)}
    for h in (1e-3, 5e-4):
        ej, eg = errors[("jacobi", h)], errors[("gauss-seidel", h)]
        ratio = (eg @ ej) / (ej @ ej)
        print(f"H = {h}: max |e_J| {np.abs(ej).max():.3e}, max |e_GS| {np.abs(eg).max():.3e}, ratio {ratio:.5f}")
        assert abs(ratio + 1.0) < 0.01, f"H = {h}: e_GS / e_J = {ratio}"
    jacobi = np.abs(errors[("jacobi", 1e-3)]).max() / np.abs(errors[("jacobi", 5e-4)]).max()
    residual = [np.abs(errors[("jacobi", h)] + errors[("gauss-seidel", h)]).max() for h in (1e-3, 5e-4)]
    print(f"Jacobi's error falls by {jacobi:.3f}, e_GS + e_J by {residual[0] / residual[1]:.3f}")
    assert 1.8 < jacobi < 2.2
    assert residual[0] / residual[1] > 3.5
