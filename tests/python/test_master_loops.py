"""An algebraic loop between direct-feedthrough ports is found from the FMUs' ModelStructure
dependencies and solved at every communication point, not delayed by a step."""

import csv
import subprocess

import pytest

from conftest import REPO, TRIBODYN, ssd_text


def two_element_loop(source, inputs, outputs, link, factor, offset, stop_time):
    """Two instances p and q of one FMU, each one's output `link[0]` setting the other's input
    `link[1]` through `factor · value + offset`."""
    connectors = {**{c: "input" for c in inputs}, **{c: "output" for c in outputs}}
    out, into = link
    return ssd_text("loop", {"p": (source, connectors), "q": (source, connectors)},
                    [("p", out, "q", into, factor, offset), ("q", out, "p", into, factor, offset)], stop_time=stop_time)


@pytest.mark.parametrize("factor", [2e-9])
def test_a_loop_is_reported_and_solved(tmp_path, factor):
    # Two bearings whose lateral force sets the other's position (x = factor · F + 5 µm): a loop
    # through both force elements' feedthrough, which substitution settles (gain below one). The summary names it, and at every recorded
    # point each bearing's force is its force at the position the other's force sets (1e-6
    # relative; the exchange settles to 1e-12, a loop delayed by a step would be off by far more).
    ssd = tmp_path / "loop.ssd"
    ssd.write_text(two_element_loop("JournalBearing.fmu", ["journal_x"], ["force_y"], ("force_y", "journal_x"), factor, 5e-6, 0.01))
    out = tmp_path / "loop.csv"
    p = subprocess.run([str(TRIBODYN), "simulate", str(ssd), "--step", "1e-3", "--algorithm", "jacobi", "--output", str(out),
                        "--record", "p.force_y,q.force_y"], cwd=REPO, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert "algebraic loop" in p.stdout and "p.force_y → q.journal_x" in p.stdout, p.stdout
    rows = [[float(x) for x in r] for r in list(csv.reader(out.open()))[1:]]
    x_of = lambda f: factor * f + 5e-6
    # Recompute each bearing's force at the solved positions with the standalone physics.
    eval_in = tmp_path / "kin.csv"
    with eval_in.open("w") as f:
        f.write("journal_x,journal_y,journal_vx,journal_vy,journal_speed,bush_speed\n")
        for _, fp, fq in rows:
            f.write(f"{x_of(fq)!r},0,0,0,188.49555921538757,0\n{x_of(fp)!r},0,0,0,188.49555921538757,0\n")
    eval_out = tmp_path / "forces.csv"
    subprocess.run([str(TRIBODYN), "bearing-eval", "--input", str(eval_in), "--output", str(eval_out)], check=True)
    forces = [float(r[1]) for r in list(csv.reader(eval_out.open()))[1:]]
    for n, (_, fp, fq) in enumerate(rows):
        assert abs(forces[2 * n] - fp) <= 1e-6 * abs(fp), (n, forces[2 * n], fp)
        assert abs(forces[2 * n + 1] - fq) <= 1e-6 * abs(fq), (n, forces[2 * n + 1], fq)




def test_a_stiff_loop_is_solved_with_the_interface_jacobian(tmp_path):
    # Two OscillatorA whose coupling force F = kc (x1 − x2), kc = 100 N/m, sets the other's x2 =
    # 0.05 m/N · F + 0.1 m: the loop gain (0.05 · 100)² = 25 makes substitution diverge; Newton
    # with the FMUs' directional derivatives (∂F/∂x2 = −kc) solves it. At every recorded point
    # both equations hold to 1e-9 N.
    ssd = tmp_path / "stiff.ssd"
    ssd.write_text(two_element_loop("OscillatorA.fmu", ["x2"], ["x1", "coupling_force"], ("coupling_force", "x2"), 0.05, 0.1, 0.05))
    out = tmp_path / "stiff.csv"
    p = subprocess.run([str(TRIBODYN), "simulate", str(ssd), "--step", "1e-3", "--algorithm", "jacobi", "--output", str(out),
                        "--record", "p.x1,q.x1,p.coupling_force,q.coupling_force"], cwd=REPO, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert "algebraic loop" in p.stdout
    rows = [[float(x) for x in r] for r in list(csv.reader(out.open()))[1:]]
    for _, x1p, x1q, fp, fq in rows:
        assert abs(fp - 100.0 * (x1p - (0.05 * fq + 0.1))) < 1e-9
        assert abs(fq - 100.0 * (x1q - (0.05 * fp + 0.1))) < 1e-9
