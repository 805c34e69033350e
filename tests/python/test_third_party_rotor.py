"""Issue 18: one JournalBearing as the force element of someone else's drivetrain model, in
someone else's master. RigidRotor (tests/foreign/rigid_rotor.py, built here with pythonfmu) is a
rigid unbalanced rotor at 3000 rpm on two JournalBearing FMUs (their defaults: short bearing,
R 25 mm, L 20 mm, c 25 µm, 10 mPa·s), co-simulated in libcosim, which hands every input the
other side's output of the last communication point. Following docs/fmu-guide.md ("Using a
JournalBearing as a force element") the rotor takes each bearing's force, its stiffness and
damping and the journal motion they were evaluated at (evaluated_*) and continues the force from
there over its step. The reference is the monolithic solution: the same rotor equations with the
bearing force evaluated at every Runge-Kutta stage (the JournalBearing FMU itself, through fmpy),
in steps of 10 µs (halving it moves the orbit by 1.4e-6 of its radius).

The rotor sends the bearings its journal motion predicted 1.5 steps ahead, the midpoint of the
step in which the force comes back. The unbalance orbit of journal 1 over the last of five
revolutions must then agree with the monolithic one within 1 % of the orbit's radius at 20 macro
steps a revolution (1 ms); held forces (the rotor's force_law 0) are unstable even at 200."""

import math
import shutil
import subprocess

import numpy as np
import pytest

from conftest import JOURNAL_BEARING_FMU, REPO

ROTOR_SOURCE = REPO / "tests" / "foreign" / "rigid_rotor.py"
SPEED = 3000.0 * math.pi / 30.0
REVOLUTION = 2 * math.pi / SPEED  # 20 ms
STOP = 5 * REVOLUTION
COEFFICIENTS = [f"{k}_{ij}" for k in ("stiffness", "damping") for ij in ("xx", "xy", "yx", "yy")]
BACK = ["force_x", "force_y"] + COEFFICIENTS + [f"evaluated_{a}" for a in ("x", "y", "vx", "vy")]
KINEMATICS = ["x", "y", "vx", "vy"]


@pytest.fixture(scope="module")
def rotor_fmu(tmp_path_factory):
    """RigidRotor.fmu, built by pythonfmu from its script."""
    d = tmp_path_factory.mktemp("rotor")
    pythonfmu = shutil.which("pythonfmu", path=str(REPO / ".venv" / "bin"))
    assert pythonfmu, "pythonfmu is not installed in .venv (tests/python/requirements.txt)"
    proc = subprocess.run([pythonfmu, "build", "-f", str(ROTOR_SOURCE), "-d", str(d)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return d / "RigidRotor.fmu"


def cosimulate(rotor_fmu, macro_steps_per_revolution, force_law, lead=0.0):
    """Journal 1's orbit in libcosim: (times in s, x, y) at every communication point."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    step_ns = int(round(REVOLUTION / macro_steps_per_revolution * 1e9))
    execution = CosimExecution.from_step_size(step_size=step_ns)
    rotor = execution.add_local_slave(CosimLocalSlave(fmu_path=str(rotor_fmu), instance_name="rotor"))
    bearings = [execution.add_local_slave(CosimLocalSlave(fmu_path=str(JOURNAL_BEARING_FMU), instance_name=f"bearing{n}")) for n in (1, 2)]
    refs = {}
    for name, index in [("rotor", rotor), ("bearing1", bearings[0]), ("bearing2", bearings[1])]:
        for v in execution.slave_variables(index):
            refs[f"{name}.{v.name.decode()}"] = v.reference
    assert execution.integer_initial_value(rotor, refs["rotor.force_law"], force_law)
    assert execution.real_initial_value(rotor, refs["rotor.lead"], lead)
    for n, b in zip((1, 2), bearings):
        for a in KINEMATICS:
            assert execution.connect_real_variables(rotor, refs[f"rotor.bearing{n}_journal_{a}"], b, refs[f"bearing{n}.journal_{a}"]) == 0
        assert execution.connect_real_variables(rotor, refs["rotor.journal_speed"], b, refs[f"bearing{n}.journal_speed"]) == 0
        for p in BACK:
            assert execution.connect_real_variables(b, refs[f"bearing{n}.{p}"], rotor, refs[f"rotor.bearing{n}_{p}"]) == 0
    steps = int(round(STOP / (step_ns * 1e-9)))
    observer = CosimObserver.create_time_series(buffer_size=steps + 10)
    assert execution.add_observer(observer)
    for a in ("x", "y"):
        assert observer.start_time_series(rotor, refs[f"rotor.journal1_{a}"], CosimVariableType.REAL)
    assert execution.step(steps), f"libcosim stopped at {execution.status().current_time * 1e-9} s"
    out = []
    for a in ("x", "y"):
        t, _, v = observer.time_series_real_samples(rotor, refs[f"rotor.journal1_{a}"], from_step=1, sample_count=steps)
        out.append(np.array(v))
    return np.array(t) * 1e-9, out[0], out[1]


class Bearing:
    """The JournalBearing FMU as a force law, through fmpy: its inputs set, its force read."""

    def __init__(self, path, workdir):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        md = read_model_description(str(path))
        self.refs = {v.name: v.valueReference for v in md.modelVariables}
        unzipped = extract(str(path), unzipdir=str(workdir))
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="JournalBearing", instanceName="law")
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.inputs = [self.refs[f"journal_{a}"] for a in KINEMATICS] + [self.refs["journal_speed"]]
        self.outputs = [self.refs["force_x"], self.refs["force_y"]]

    def force(self, r, v):
        self.fmu.setReal(self.inputs, [r[0], r[1], v[0], v[1], SPEED])
        return self.fmu.getReal(self.outputs)


def monolithic(tmp_path, h):
    """The rotor's own equations (RigidRotor.accelerations) and Runge-Kutta step with the film
    force evaluated at every stage."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("rigid_rotor", ROTOR_SOURCE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    rotor = module.RigidRotor(instance_name="monolithic")
    rotor.force_law = 0  # forces given as they are, here exact at each stage
    law = Bearing(JOURNAL_BEARING_FMU, tmp_path / f"law_{h}")
    a1, a2 = rotor.bearing1_position, rotor.bearing2_position

    def rate(q, v, t):
        forces = [law.force((q[0] + a * q[2], q[1] + a * q[3]), (v[0] + a * v[2], v[1] + a * v[3])) for a in (a1, a2)]
        return rotor.accelerations(q, v, t, [(f, None, None) for f in forces])

    q, v = [0.0] * 4, [0.0] * 4
    times, xs, ys = [], [], []
    for k in range(int(round(STOP / h))):
        q, v = module.runge_kutta_step(q, v, k * h, h, rate)
        times.append((k + 1) * h)
        xs.append(q[0] + a1 * q[2])
        ys.append(q[1] + a1 * q[3])
    return np.array(times), np.array(xs), np.array(ys)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return monolithic(tmp_path_factory.mktemp("monolithic"), 1e-5)


def orbit_error(run, reference):
    """The largest distance over the last revolution between the co-simulated journal and the
    monolithic one at the communication points, relative to the monolithic orbit's radius."""
    t, x, y = run
    tr, xr, yr = reference
    last = t > STOP - REVOLUTION * (1 + 1e-9)
    xm, ym = np.interp(t[last], tr, xr), np.interp(t[last], tr, yr)
    lastr = tr > STOP - REVOLUTION
    radius = np.hypot(xr[lastr] - xr[lastr].mean(), yr[lastr] - yr[lastr].mean()).max()
    return np.hypot(x[last] - xm, y[last] - ym).max() / radius, radius


def test_the_reference_is_converged(tmp_path, reference):
    """Halving the monolithic step moves journal 1's last-revolution orbit by under 1e-4 of its
    radius (measured 1.4e-6)."""
    error, radius = orbit_error(monolithic(tmp_path, 5e-6), reference)
    print(f"monolithic 10 us against 5 us: {error:.2e} of the orbit radius {radius * 1e6:.3f} um")
    assert error < 1e-4


def test_the_bearing_as_force_element_of_a_foreign_rotor_in_libcosim(rotor_fmu, reference):
    """Journal 1's last-revolution orbit against the monolithic one, relative to its radius
    (2.1 µm): the recipe — force continued by K and C from the evaluated point, the journal sent
    1.5 steps ahead — within 1 % at 20 macro steps a revolution (measured 3.6e-3; 4.2e-4 at 40);
    the journal sent as it is, 2.9e-2 at 20 and 7.8e-3 at 40 (second order); held forces are
    unstable even at 200 steps a revolution (libcosim stops when the journal leaves the bush)."""
    errors = {}
    for per_revolution, force_law, lead in [(20, 1, 1.5), (40, 1, 1.5), (20, 1, 0.0), (40, 1, 0.0), (200, 0, 0.0)]:
        try:
            errors[(per_revolution, force_law, lead)] = orbit_error(cosimulate(rotor_fmu, per_revolution, force_law, lead), reference)[0]
        except AssertionError as e:
            errors[(per_revolution, force_law, lead)] = math.inf
            print(f"{per_revolution} steps a revolution, force_law {force_law}, lead {lead}: {e}")
    for (per_revolution, force_law, lead), error in errors.items():
        print(f"{per_revolution} steps a revolution, force_law {force_law}, lead {lead}: orbit off by {error:.2e} of its radius")
    assert errors[(20, 1, 1.5)] < 0.01
    # Second order: halving the step divides the error by about four.
    assert errors[(20, 1, 0.0)] / errors[(40, 1, 0.0)] > 3.0
    assert errors[(200, 0, 0.0)] > 0.1
