"""Issue 26: the master steps its FMUs side by side — under Jacobi all of them, under Gauss–Seidel
each level of its order (on the engines the crank train, then the bearings, skirt and rings
together) — on `--threads N` threads (default one per core). Every FMU is handed the values the
serial run hands it, so the results are the serial run's bit for bit: the whole CSV, every
output of every component at every macro step."""

import subprocess

import pytest

from conftest import REPO, TRIBODYN

SYSTEMS = REPO / "fmu" / "systems"


def run(system, out, *args):
    proc = subprocess.run([str(TRIBODYN), "simulate", str(system), "--output", str(out), *args],
                          cwd=REPO, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    return out.read_bytes()


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
@pytest.mark.parametrize("system", ["ricardo_e6.ssd", "oscillator/oscillator.ssd"])
def test_side_by_side_steps_give_the_serial_run_bit_for_bit(system, algorithm, tmp_path):
    serial = run(SYSTEMS / system, tmp_path / "serial.csv", "--algorithm", algorithm, "--threads", "1")
    # Two threads (the machine's cores) and more threads than FMUs: the same bytes.
    for threads in ("2", "7"):
        side_by_side = run(SYSTEMS / system, tmp_path / f"threads{threads}.csv", "--algorithm", algorithm, "--threads", threads)
        assert side_by_side == serial, f"{system}, {algorithm}, {threads} threads"
    assert serial.count(b"\n") > 100


def test_the_report_says_the_components_overlap_on_several_threads(tmp_path):
    """Side by side, the time inside the components' calls overlaps: the report does not give the
    master the rest of the wall time then."""
    proc = subprocess.run([str(TRIBODYN), "simulate", str(SYSTEMS / "ricardo_e6.ssd"), "--threads", "2", "--stop-time", "0.07",
                           "--output", str(tmp_path / "run.csv"), "--report", str(tmp_path / "report")],
                          cwd=REPO, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    assert "wall time inside each component's calls, 2 threads (overlapping)" in proc.stdout, proc.stdout
