"""The engine study: the co-simulated Ricardo E6 against the in-process reference (the same physics
coupled directly at 0.05 deg). The reference is converged, the co-simulation converges to it at
first order in the macro step, and the bundled default settings keep the coupling error in
cycle-mean friction power far under 1 %."""

import csv
import io
import math
import re
import subprocess

import pytest

from conftest import REPO, TRIBODYN


@pytest.fixture(scope="module")
def study():
    proc = subprocess.run([str(TRIBODYN), "engine-study", "--steps", "0.5,1,2", "--algorithms", "gauss-seidel,jacobi"],
                          cwd=REPO, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    comments = [l for l in proc.stdout.splitlines() if l.startswith("#")]
    table = list(csv.DictReader(io.StringIO("\n".join(l for l in proc.stdout.splitlines() if not l.startswith("#")))))
    return comments, table


def test_the_reference_is_converged(study):
    """Halving the reference step (0.05°) changes the total friction power by under 2e-4
    relative (measured 1.1e-5) and every conjunction's by under 2e-3 (measured 5.6e-5, the big
    end), below the coupling errors the study resolves; the minimum films by under 1 % (measured
    1.0e-4)."""
    comments, _ = study
    m = re.search(r"total power by ([\d.e+-]+), a conjunction's by ([\d.e+-]+), a minimum film by ([\d.e+-]+)", comments[0])
    assert m, comments
    assert float(m.group(1)) < 2e-4 and float(m.group(2)) < 2e-3 and float(m.group(3)) < 1e-2


def test_cosimulation_converges_to_the_reference_at_first_order(study):
    """For both algorithms the errors in cycle-mean friction power fall as the macro step halves,
    by a factor within [1.5, 3] (first order: 2; measured 1.6–2.0)."""
    _, table = study
    for algorithm in ["gauss-seidel", "jacobi"]:
        rows = sorted((r for r in table if r["algorithm"] == algorithm), key=lambda r: float(r["step_deg"]))
        assert [float(r["step_deg"]) for r in rows] == [0.5, 1.0, 2.0]
        for key in ["total_power_error", "conjunction_power_error"]:
            e = [float(r[key]) for r in rows]
            for fine, coarse in zip(e, e[1:]):
                assert 1.5 < coarse / fine < 3.0, f"{algorithm} {key}: {e}"


def test_the_default_settings_keep_the_error_under_one_percent(study):
    """The bundled settings (Gauss–Seidel, 2 deg, the skirt one step per macro step): total
    friction power within 1 % of the reference (the acceptance; measured 1.5e-3), every
    conjunction within 1 % (4.7e-3, the rings); minimum films within 2 % (2.9e-3)."""
    _, table = study
    ssd = (REPO / "fmu" / "systems" / "ricardo_e6.ssd").read_text()
    master = re.search(r'<tribodyn:Master algorithm="([\w-]+)" step="([\d.e+-]+)"', ssd)
    speed = 1800 * math.pi / 30
    assert master.group(1) == "gauss-seidel"
    assert math.degrees(float(master.group(2)) * speed) == pytest.approx(2.0, rel=1e-12), "the bundled step is not 2 deg"
    [row] = [r for r in table if r["algorithm"] == "gauss-seidel" and float(r["step_deg"]) == 2.0]
    assert float(row["total_power_error"]) < 0.01
    assert float(row["conjunction_power_error"]) < 0.01
    assert float(row["film_error"]) < 0.02
