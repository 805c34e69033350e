"""The linear-implicit macro-step coupling (`--algorithm linear-implicit`, src/master/cosim.rs):
one Newton step on the interface with the FMUs' step sensitivities from perturbed re-steps.

On the linear two-mass oscillator the interface map is affine, so the one Newton step lands on
the fixed point the iterative coupling converges to; with a stiff coupling spring (kc = 1e5 and
1e6 N/m instead of 100) Jacobi and Gauss-Seidel diverge at H = 1 ms where the linear-implicit
scheme with linear inputs stays bounded, and it converges at its order once H resolves the
coupling's frequency. Needs the release build (scripts/build-fmus)."""

import csv
import io
import math
import subprocess

import numpy as np
import pytest

from conftest import REPO, TRIBODYN, oscillator_with, ssd_text

RECORD = ["a.x1", "b.x2"]
OSCILLATOR_SSD = REPO / "fmu" / "systems" / "oscillator" / "oscillator.ssd"


def study(*args):
    """`tribodyn oscillator-study ARGS` as {(algorithm, extrapolation, step): max_error}."""
    out = subprocess.run([str(TRIBODYN), "oscillator-study", *args], cwd=REPO, capture_output=True, text=True,
                         check=True, timeout=600)
    rows = list(csv.DictReader(io.StringIO(out.stdout)))
    return {(r["algorithm"], int(r["extrapolation"]), float(r["step"])): float(r["max_error"]) for r in rows}


def simulate(tmp_path, tag, *args):
    out = tmp_path / f"{tag}.csv"
    proc = subprocess.run([str(TRIBODYN), "simulate", str(OSCILLATOR_SSD), "--output", str(out), "--record", ",".join(RECORD), *args],
                          cwd=REPO, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, f"{args}:\n{proc.stdout}\n{proc.stderr}"
    return np.loadtxt(out, delimiter=",", skiprows=1), proc.stdout


@pytest.mark.parametrize("extrapolation", [0, 1, 2])
def test_one_newton_step_is_the_converged_iterative_coupling_on_the_linear_benchmark(tmp_path, extrapolation):
    # The interface residual is affine in the end values, and the forward difference of a linear
    # step is exact to rounding (relative ~1e-8 in S), so the linear-implicit trajectory equals
    # the iterative one converged to 1e-10: measured 2.8e-12 m apart (extrapolation 2) over 10 s,
    # amplitude 9.2 m. Tolerance 1e-8 m. The iterative coupling needs about 3 passes a step here,
    # the linear-implicit one correction.
    args = ["--step", "1e-3", "--extrapolation", str(extrapolation)]
    iterative, _ = simulate(tmp_path, "iterative", "--algorithm", "iterative", *args)
    implicit, summary = simulate(tmp_path, "implicit", "--algorithm", "linear-implicit", *args)
    assert iterative.shape == implicit.shape
    assert np.abs(implicit[:, 1:] - iterative[:, 1:]).max() < 1e-8
    steps = int(summary.split(" macro steps")[0].split()[-1])
    assert f"{steps} iterations" in summary, summary  # one correction per macro step


def test_newton_and_reused_sensitivities_agree_with_the_one_step_scheme(tmp_path):
    # Newton repeats the correction until |r| < 1e-10 of the values: on a linear interface its
    # second residual is already converged (10 005 corrections in 10 002 steps, measured). With
    # the sensitivities kept for 50 steps of the same size S is the same matrix up to rounding:
    # measured 3.2e-11 m from recomputing it every step. Tolerance 1e-8 m for both.
    args = ["--step", "1e-3", "--extrapolation", "2"]
    one, _ = simulate(tmp_path, "one", "--algorithm", "linear-implicit", *args)
    newton, summary = simulate(tmp_path, "newton", "--algorithm", "newton", *args)
    reused, _ = simulate(tmp_path, "reused", "--algorithm", "linear-implicit", "--sensitivity-interval", "50", *args)
    assert np.abs(newton[:, 1:] - one[:, 1:]).max() < 1e-8
    assert np.abs(reused[:, 1:] - one[:, 1:]).max() < 1e-8
    steps = int(summary.split(" macro steps")[0].split()[-1])
    corrections = int(summary.split(" iterations")[0].split()[-1])
    assert steps <= corrections < 1.01 * steps, summary


@pytest.fixture(scope="module")
def stiff():
    """kc = 1e5 and 1e6 N/m (coupling frequency sqrt(2 kc / m) = 447 and 1414 rad/s)."""
    return {kc: study("--kc", kc, "--steps", "5e-3,2e-3,1e-3,5e-4") for kc in ["1e5", "1e6"]}


def test_stiff_coupling_diverges_explicitly_and_stays_bounded_linear_implicit(stiff):
    # Measured at H = 1 ms (amplitude of the exact solution 0.234 m at kc = 1e5, 0.072 m at 1e6:
    # the start velocities excite mostly the fast mode): kc = 1e5: Jacobi 2.2e155 / 1.5e23 m,
    # Gauss-Seidel 3.8e52 / 2.0e14 m with extrapolation 0 / 1; linear-implicit with linear
    # inputs 0.46 m. kc = 1e6: every Jacobi and Gauss-Seidel run diverges (inf or > 1e100 m);
    # linear-implicit 1 gives 0.215 m. Diverged means > 1e3 m; bounded (checked at kc = 1e5),
    # under 3 times the amplitude of the exact solution: the error is the fast mode's phase, and
    # the energy test below checks that its size is kept, at both stiffnesses.
    for algorithm in ["jacobi", "gauss-seidel"]:
        for k in [0, 1]:
            assert stiff["1e5"][(algorithm, k, 1e-3)] > 1e3, (algorithm, k)
        for k in [0, 1, 2]:
            assert stiff["1e6"][(algorithm, k, 1e-3)] > 1e3, (algorithm, k)
    assert stiff["1e5"][("linear-implicit", 1, 1e-3)] < 3 * 0.234
    # kc = 1e5 at every step of 5e-3 ... 5e-4 s (omega H from 2.2 down to 0.22): bounded (measured
    # 0.62, 0.50, 0.46, 0.45 m) while Gauss-Seidel with linear extrapolation diverges at all
    # but the smallest (measured inf, 4.7e111, 2.0e14, 15 m).
    for h in [5e-3, 2e-3, 1e-3, 5e-4]:
        assert stiff["1e5"][("linear-implicit", 1, h)] < 3 * 0.234, h
    for h in [5e-3, 2e-3, 1e-3]:
        assert stiff["1e5"][("gauss-seidel", 1, h)] > 1e3, h


def energy_deviation(tmp_path, kc, algorithm, extrapolation):
    """Largest |E(t)/E(0) - 1| over 10 s of the oscillator with coupling stiffness kc at
    H = 1 ms (E = kinetic + potential, 1e4 J at the start; conserved by the exact solution), and
    whether the run ended normally."""
    ssd = oscillator_with(tmp_path / f"stiff_{kc:g}.ssd", a={"kc": kc})
    out = tmp_path / "energy.csv"
    proc = subprocess.run([str(TRIBODYN), "simulate", str(ssd), "--algorithm", algorithm, "--extrapolation",
                           str(extrapolation), "--step", "1e-3", "--output", str(out), "--record",
                           "a.x1,a.v1,b.x2,b.v2"], cwd=REPO, capture_output=True, text=True, timeout=300)
    _, x1, v1, x2, v2 = np.loadtxt(out, delimiter=",", skiprows=1, ndmin=2).T
    with np.errstate(over="ignore", invalid="ignore"):
        e = 0.5 * (v1**2 + v2**2 + 10.0 * x1**2 + 1000.0 * x2**2 + kc * (x1 - x2) ** 2)
        deviation = float(np.nanmax(np.abs(e / e[0] - 1.0)))
    return (deviation if np.isfinite(deviation) else math.inf), proc.returncode == 0


def test_stiff_coupling_keeps_its_energy_linear_implicit(tmp_path):
    # The undamped oscillator conserves its energy. At H = 1 ms the linear-implicit coupling
    # with linear inputs keeps it within 1.09 % (kc = 1e5) and 15.2 % (kc = 1e6) over 10 s
    # (measured; newton 1.09 % and 9.7 %): its error above is the fast mode's phase (700 periods
    # in 10 s), not its size. Tolerances 2 % and 20 %. The explicit schemes either blow up
    # (Gauss-Seidel with linear inputs at 1e5: energy x 7.8e29; every explicit run at 1e6 stops
    # on a non-finite value) or, with quadratic inputs at 1e5, dissipate 99.996 % of it
    # (measured; checked: more than 90 % lost).
    deviation, ok = energy_deviation(tmp_path, 1e5, "linear-implicit", 1)
    assert ok and deviation < 0.02, deviation
    deviation, ok = energy_deviation(tmp_path, 1e6, "linear-implicit", 1)
    assert ok and deviation < 0.20, deviation
    assert energy_deviation(tmp_path, 1e5, "gauss-seidel", 1)[0] > 1e3
    for algorithm in ["gauss-seidel", "jacobi"]:
        deviation, ok = energy_deviation(tmp_path, 1e5, algorithm, 2)
        assert ok and deviation > 0.9, (algorithm, deviation)
        _, ok = energy_deviation(tmp_path, 1e6, algorithm, 2)
        assert not ok, algorithm


def test_newton_solves_the_stiff_interface_where_fixed_point_iteration_cannot(stiff):
    # The same implicit interface equations, solved two ways: at kc = 1e6, H = 1 ms the
    # iterative coupling's substitution does not contract (|dY/de| > 1) and stops unconverged
    # after 20 passes (the study prints nan), while one Newton step with the step sensitivities
    # solves them (measured 0.215 m). At kc = 1e5, where both solve them (H = 2e-3 ... 5e-4 s,
    # linear inputs), they agree to 1e-5 relative (printed to 7 digits; measured 4.986336e-1 and
    # 4.986327e-1 m at 2 ms: the iterative tolerance 1e-10 on a nearly non-contracting map).
    assert math.isnan(stiff["1e6"][("iterative", 1, 1e-3)])
    assert stiff["1e6"][("linear-implicit", 1, 1e-3)] < 1.0
    for h in [2e-3, 1e-3, 5e-4]:
        a, b = stiff["1e5"][("iterative", 1, h)], stiff["1e5"][("linear-implicit", 1, h)]
        assert abs(a - b) <= 1e-5 * b, (h, a, b)


def test_held_end_values_are_not_enough_for_the_stiff_spring(stiff):
    # What the stiff case also shows, and why the linear inputs above are the ones to use: with
    # extrapolation 0 the inputs are held at their end values over the step, and that implicit
    # scheme (the fixed point the iterative coupling converges to as well) diverges at kc = 1e5,
    # H = 1 ms (measured 9.9e52 m, as the converged iterative coupling); quadratic inputs do at
    # H = 1 ms (95 m) but not at 0.5 ms (0.26 m). The stability of the implicit schemes is that
    # of the input polynomial through the end value, not of the Newton step.
    assert stiff["1e5"][("linear-implicit", 0, 1e-3)] > 1e3
    assert stiff["1e5"][("iterative", 0, 1e-3)] > 1e3
    assert stiff["1e5"][("linear-implicit", 2, 5e-4)] < 1.0


def test_stiff_coupling_converges_at_the_expected_order_once_resolved():
    # kc = 1e5 with omega H = 0.056, 0.028, 0.014: errors (measured) 9.74e-2, 2.45e-2, 6.14e-3 m
    # with linear inputs and 2.76e-3, 3.43e-4, 4.29e-5 m with quadratic ones: orders 2.0 and 3.0,
    # as on the soft benchmark. Each observed order within 0.3 of k + 1.
    errors = study("--kc", "1e5", "--steps", "1.25e-4,6.25e-5,3.125e-5", "--algorithms", "linear-implicit")
    for k, expected in [(1, 2), (2, 3)]:
        e = [errors[("linear-implicit", k, h)] for h in [1.25e-4, 6.25e-5, 3.125e-5]]
        orders = [math.log2(e[0] / e[1]), math.log2(e[1] / e[2])]
        print(f"kc = 1e5, linear-implicit, extrapolation {k}: errors {e}, orders {orders}")
        for observed in orders:
            assert abs(observed - expected) < 0.3, (k, orders)


def test_the_annotation_selects_the_linear_implicit_coupling(tmp_path):
    # algorithm="linear-implicit" sensitivity_interval="5" in the SSD's master annotation, no
    # command-line option: the summary names the scheme, and the run equals the one selected on
    # the command line (exactly: the same settings).
    ssd = tmp_path / "oscillator.ssd"
    ssd.write_text(OSCILLATOR_SSD.read_text().replace('algorithm="gauss-seidel"',
                                                      'algorithm="linear-implicit" sensitivity_interval="5"'))
    for fmu in ["OscillatorA.fmu", "OscillatorB.fmu"]:
        (tmp_path / fmu).write_bytes((REPO / "target" / "fmu" / fmu).read_bytes())
    out = tmp_path / "annotated.csv"
    proc = subprocess.run([str(TRIBODYN), "simulate", str(ssd), "--stop-time", "1", "--output", str(out),
                           "--record", ",".join(RECORD)], cwd=REPO, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0 and "(linear-implicit, extrapolation 1)" in proc.stdout, proc.stdout + proc.stderr
    cli, _ = simulate(tmp_path, "cli", "--stop-time", "1", "--algorithm", "linear-implicit", "--sensitivity-interval", "5")
    np.testing.assert_array_equal(np.loadtxt(out, delimiter=",", skiprows=1), cli)


def test_bad_sensitivity_settings_in_the_annotation_are_refused(tmp_path):
    # sensitivity.<component> names a component and is directional or finite-difference; a
    # component that does not exist and a bad value are each refused with the reason before any
    # step. (A component without directional derivatives: tests/python/test_foreign_fmu.py.)
    ssd = OSCILLATOR_SSD.read_text()
    for attribute, reason in [('sensitivity.nobody="directional"', "no component 'nobody'"),
                              ('sensitivity.a="sometimes"', "not directional or finite-difference")]:
        path = tmp_path / "oscillator.ssd"
        path.write_text(ssd.replace('algorithm="gauss-seidel"', f'algorithm="linear-implicit" {attribute}'))
        for fmu in ["OscillatorA.fmu", "OscillatorB.fmu"]:
            (tmp_path / fmu).write_bytes((REPO / "target" / "fmu" / fmu).read_bytes())
        proc = subprocess.run([str(TRIBODYN), "simulate", str(path), "--stop-time", "0.01", "--output",
                               str(tmp_path / "out.csv")], cwd=REPO, capture_output=True, text=True, timeout=60)
        assert proc.returncode != 0
        assert reason in proc.stdout + proc.stderr, proc.stdout + proc.stderr


# ---------------------------------------------------------------------------------------------
# A stiff film: a journal (OscillatorB: m = 1 kg on k = 1e6 N/m) that moves in x only, on the
# short-bearing film of JournalBearing (model 0, c = 25 um, 1800 rpm, stateless: its force is a
# function of the journal's position and velocity). The squeeze film's damping, about 1e5 N s/m
# near the centre, makes the coupling stiff: an explicit step is unstable above H ~ 2m/c = 15 us.
# Started at x = 10 um at rest, the journal creeps back to the centre over ~0.1 s.
# ---------------------------------------------------------------------------------------------

# The journal's position and velocity drive the film; the film's force drives the journal.
FILM_COMPONENTS = {
    "journal": ("OscillatorB.fmu", {"coupling_force": "input", "x2": "output", "v2": "output"}),
    "film": ("JournalBearing.fmu", {"journal_x": "input", "journal_vx": "input", "force_x": "output"}),
}
FILM_CONNECTIONS = [("journal", "x2", "film", "journal_x"), ("journal", "v2", "film", "journal_vx"),
                    ("film", "force_x", "journal", "coupling_force")]
FILM_PARAMETERS = {"journal.m2": 1.0, "journal.k2": 1e6, "journal.x2_start": 1e-5, "journal.v2_start": 0.0}
X0 = 1e-5


def film_ssd(tmp_path, directional):
    settings = {"sensitivity.film": "directional"} if directional else None
    path = tmp_path / ("film_dd.ssd" if directional else "film.ssd")
    path.write_text(ssd_text("film", FILM_COMPONENTS, FILM_CONNECTIONS, FILM_PARAMETERS, 0.1, settings))
    return path


def run_film(tmp_path, *args, directional=False):
    out = tmp_path / "film.csv"
    proc = subprocess.run([str(TRIBODYN), "simulate", str(film_ssd(tmp_path, directional)), "--output", str(out),
                           "--record", "journal.x2", *args], cwd=REPO, capture_output=True, text=True, timeout=300)
    return proc, np.loadtxt(out, delimiter=",", skiprows=1, ndmin=2)


@pytest.fixture(scope="module")
def film_reference(tmp_path_factory):
    # Gauss-Seidel with linear inputs at H = 1 us, well inside its stability limit: 100 000 steps.
    # Measured against the same with held inputs at 2 us: 1.4e-11 m apart at 0.1 s, far below the
    # 1e-8 m errors checked below.
    proc, rows = run_film(tmp_path_factory.mktemp("film_ref"), "--algorithm", "gauss-seidel", "--step", "1e-6",
                          "--extrapolation", "1")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return rows


def film_error(rows, reference):
    return float(np.abs(rows[:, 1] - np.interp(rows[:, 0], reference[:, 0], reference[:, 1])).max())


def test_stiff_film_diverges_explicitly_and_converges_linear_implicit(tmp_path, film_reference):
    # Gauss-Seidel diverges at H = 0.1 ms and 20 us (the film FMU then refuses the journal
    # position, measured at t = 1.9 ms and 0.5 ms), and the iterative coupling's substitution
    # cannot even take the first 1 ms step. The linear-implicit coupling with the inputs held at
    # their end values (extrapolation 0: implicit in the film force) is stable at every H tried
    # and first order: max errors (measured) 3.46e-7, 2.03e-7, 1.07e-7, 5.51e-8, 2.77e-8 m at
    # H = 1e-3 ... 6.25e-5 s (x0 = 1e-5 m), orders 0.77, 0.93, 0.95, 0.99. Checked: under 5 % of
    # x0 at 1 ms, and the last two observed orders within 0.15 of 1.
    for h in ["1e-4", "2e-5"]:
        proc, _ = run_film(tmp_path, "--algorithm", "gauss-seidel", "--step", h, "--extrapolation", "0")
        assert proc.returncode != 0 and "stopped early" in proc.stderr, (h, proc.stdout, proc.stderr)
    proc, _ = run_film(tmp_path, "--algorithm", "iterative", "--step", "1e-3", "--extrapolation", "0")
    assert proc.returncode != 0, proc.stdout
    errors = []
    for h in ["1e-3", "5e-4", "2.5e-4", "1.25e-4", "6.25e-5"]:
        proc, rows = run_film(tmp_path, "--algorithm", "linear-implicit", "--step", h, "--extrapolation", "0")
        assert proc.returncode == 0, (h, proc.stdout, proc.stderr)
        errors.append(film_error(rows, film_reference))
    orders = [math.log2(a / b) for a, b in zip(errors, errors[1:])]
    print(f"stiff film, linear-implicit with held end values: errors {errors}, orders {orders}")
    assert errors[0] < 0.05 * X0
    for observed in orders[-2:]:
        assert abs(observed - 1.0) < 0.15, orders


def test_stiff_film_sensitivities_from_directional_derivatives_equal_the_perturbed_steps(tmp_path, film_reference):
    # The film is stateless, so its step sensitivity is its direct feedthrough: with
    # sensitivity.film = "directional" the master takes it from fmi2GetDirectionalDerivative (the
    # short bearing's analytic stiffness and damping) instead of two perturbed steps. The
    # trajectories agree to 1.9e-13 m (linear-implicit) and 6e-20 m (newton) at H = 1 ms
    # (measured; x0 = 1e-5 m): tolerance 1e-10 m. Newton converges in about 3 corrections a step
    # (302 in 100 steps, measured; checked under 5) and is closer to the reference than the
    # single correction (2.29e-7 against 3.46e-7 m, measured).
    results = {}
    for algorithm in ["linear-implicit", "newton"]:
        for directional in [False, True]:
            proc, rows = run_film(tmp_path, "--algorithm", algorithm, "--step", "1e-3", "--extrapolation", "0",
                                  directional=directional)
            assert proc.returncode == 0, (algorithm, directional, proc.stdout, proc.stderr)
            results[(algorithm, directional)] = (rows, proc.stdout)
        fd, dd = results[(algorithm, False)][0], results[(algorithm, True)][0]
        assert fd.shape == dd.shape
        assert np.abs(fd[:, 1] - dd[:, 1]).max() < 1e-10, algorithm
    summary = results[("newton", False)][1]
    steps = int(summary.split(" macro steps")[0].split()[-1])
    corrections = int(summary.split(" iterations")[0].split()[-1])
    assert steps < corrections < 5 * steps, summary
    newton_error = film_error(results[("newton", False)][0], film_reference)
    one_step_error = film_error(results[("linear-implicit", False)][0], film_reference)
    assert newton_error < one_step_error, (newton_error, one_step_error)


def test_stiff_film_with_sensitivities_kept_for_twenty_steps(tmp_path, film_reference):
    # The film is nonlinear, so S changes along the way; kept for 20 steps of 1 ms it still gives
    # a stable run, max error (measured) 3.80e-7 m against 3.46e-7 m with S every step, the
    # trajectories 1.3e-7 m apart. Checked: under 1.5 times the every-step error.
    errors = {}
    for interval in ["1", "20"]:
        proc, rows = run_film(tmp_path, "--algorithm", "linear-implicit", "--step", "1e-3", "--extrapolation", "0",
                              "--sensitivity-interval", interval)
        assert proc.returncode == 0, proc.stdout + proc.stderr
        errors[interval] = film_error(rows, film_reference)
    assert errors["20"] < 1.5 * errors["1"], errors
