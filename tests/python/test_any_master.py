"""Issue 18: the bundled engine systems in any plain fixed-step master. libcosim loads each .ssd
unchanged (its parameter sets and FMUs beside it) and steps it at the system's own macro step
(2° on the E6, 1° on the others) for its four cycles, handing every input the other side's output
of the last communication point; each conjunction's last-cycle mean friction power must then be
within 1 % of our master's default run (Gauss–Seidel with its consistent exchange), and each
minimum film within 2 %. Our master in the same plain scheme (Jacobi, --no-exchange) must meet the
same bounds. What makes that possible lives in the FMUs and the systems' wiring: the main bearings
report the journal motion their force holds at, from which the crank train continues it by K and
C, and the big end is loaded along the crank-pin load's rate from the time the crank gives it at."""

import math
import re
import shutil
import subprocess

import numpy as np
import pytest

from conftest import FMU_DIR, REPO, TRIBODYN
from test_engine_system import read_csv

SYSTEMS = REPO / "fmu" / "systems"
ENGINES = ["ricardo_e6", "honda_crf450r_4250", "honda_crf450r_6250", "liner_vibration_gasoline", "research_diesel"]
CONJUNCTIONS = ["main1", "main2", "big_end", "skirt", "rings"]
FILMS = ["main1.min_film_thickness", "main2.min_film_thickness", "big_end.min_film_thickness",
         "skirt.min_film_thrust", "skirt.min_film_antithrust",
         "rings.ring1_min_film", "rings.ring2_min_film", "rings.ring3_min_film"]
SIGNALS = ["crank.crank_angle"] + [f"{c}.power_loss" for c in CONJUNCTIONS] + FILMS
POWER_BOUND, FILM_BOUND = 0.01, 0.02


def master_settings(engine):
    """The system's own macro step and stop time (its annotation and default experiment)."""
    ssd = (SYSTEMS / f"{engine}.ssd").read_text()
    step = float(re.search(r'<tribodyn:Master [^>]*step="([^"]+)"', ssd).group(1))
    stop = float(re.search(r'<ssd:DefaultExperiment [^>]*stopTime="([^"]+)"', ssd).group(1))
    return step, stop


def last_cycle_figures(data):
    """Per conjunction the last complete cycle's mean power (trapezoid over the communication
    points) and each film's minimum over that cycle, the same arithmetic for every master."""
    k = np.floor(data["crank.crank_angle"] / (4 * math.pi))
    mask = k == k[-1] - 1
    t = data["time"][mask]
    figures = {f"{c}.power_loss": np.trapezoid(data[f"{c}.power_loss"][mask], t) / (t[-1] - t[0]) for c in CONJUNCTIONS}
    figures.update({f: data[f][mask].min() for f in FILMS})
    return figures


def tribodyn(engine, out, *args):
    proc = subprocess.run([str(TRIBODYN), "simulate", str(SYSTEMS / f"{engine}.ssd"), "--output", str(out),
                           "--record", ",".join(SIGNALS[1:] + ["crank.crank_angle"]), *args],
                          cwd=REPO, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, f"{engine} {args}: {proc.stderr}"
    return read_csv(out)


def libcosim(engine, directory):
    """The system as shipped (the .ssd, its .ssv files and the FMUs in one directory) in libcosim
    at the system's own macro step, rounded to libcosim's nanosecond time base."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    for f in SYSTEMS.glob("*.ss?"):
        shutil.copy(f, directory / f.name)
    for f in FMU_DIR.glob("*.fmu"):
        shutil.copy(f, directory / f.name)
    step, stop = master_settings(engine)
    step_ns = int(round(step * 1e9))
    steps = int(round(stop / step))
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_ssp_file(str(directory / f"{engine}.ssd"), step_size=step_ns)
    refs = {}
    for s in execution.slave_infos():
        for v in execution.slave_variables(s.index):
            refs[f"{s.name.decode()}.{v.name.decode()}"] = (s.index, v.reference)
    observer = CosimObserver.create_time_series(buffer_size=steps + 10)
    assert execution.add_observer(observer)
    for s in SIGNALS:
        assert observer.start_time_series(*refs[s], CosimVariableType.REAL), s
    assert execution.step(steps), f"{engine}: libcosim stopped at t = {execution.status().current_time * 1e-9} s"
    data = {}
    for s in SIGNALS:
        # Step 0 (the initial values) is read on its own: libcosimpy drops it from longer reads.
        t0, _, v0 = observer.time_series_real_samples(*refs[s], from_step=0, sample_count=2)
        t, _, v = observer.time_series_real_samples(*refs[s], from_step=1, sample_count=steps)
        data["time"] = np.array(t0[:1] + t) * 1e-9
        data[s] = np.array(v0[:1] + v)
    return data


@pytest.fixture(scope="module", params=ENGINES)
def runs(request, tmp_path_factory):
    engine = request.param
    d = tmp_path_factory.mktemp(engine)
    default = last_cycle_figures(tribodyn(engine, d / "default.csv"))
    plain = last_cycle_figures(tribodyn(engine, d / "jacobi.csv", "--algorithm", "jacobi", "--no-exchange"))
    cosim = last_cycle_figures(libcosim(engine, d))
    return engine, default, plain, cosim


def skirt_roughness(engine):
    """The composite roughness σ of the engine system's skirt set (m)."""
    ssv = (SYSTEMS / f"{engine}_skirt.ssv").read_text()
    return float(re.search(r'name="roughness"[^>]*><ssv:Real value="([^"]+)"', ssv).group(1))


def compare(engine, default, other, who):
    """Powers within POWER_BOUND and films within FILM_BOUND of the default run's. A skirt film
    the default run puts below 0.5 σ, where the rough-film model ends and the FMU warns (the E6's
    rigid skirt on the liner in the intake stroke, issue 22), has no meaningful relative error:
    the other master's must be below 0.5 σ too."""
    lines, failed = [], []
    for name, reference in default.items():
        limit = 0.5 * skirt_roughness(engine) if name.startswith("skirt.min_film") else 0.0
        if reference < limit:
            lines.append(f"{name} {other[name]:.6g} vs {reference:.6g} (below 0.5 σ = {limit:.3g}: must be too)")
            if not other[name] < limit:
                failed.append(lines[-1])
            continue
        bound = POWER_BOUND if name.endswith("power_loss") else FILM_BOUND
        error = abs(other[name] - reference) / abs(reference)
        lines.append(f"{name} {other[name]:.6g} vs {reference:.6g} ({error:.2e})")
        if not error < bound:
            failed.append(lines[-1])
    print(f"{engine}, {who}:\n  " + "\n  ".join(lines))
    assert not failed, f"{engine}, {who} against the default run: " + "; ".join(failed)


def test_libcosim_runs_every_bundled_engine_at_its_own_step_as_our_master_does(runs):
    engine, default, _, cosim = runs
    compare(engine, default, cosim, "libcosim")


def test_our_master_in_the_plain_scheme_gives_the_default_run(runs):
    engine, default, plain, _ = runs
    compare(engine, default, plain, "jacobi --no-exchange")
