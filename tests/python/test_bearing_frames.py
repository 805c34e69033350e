"""JournalBearing 0.4.0 with a moving, turning bush (issue 19), through the built FMU: one
physical state written with the bush at rest at the origin, moved and moving, and turned and
turning gives the same film forces turned by bush_angle, for the three film models (the finite
ones with a pressurised groove, which turns with the bush); the reactions on the bush in
JournalBearing and JournalBearingOrbit; and the turned bush through libcosim."""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from conftest import FMU_DIR, JOURNAL_SPEED_1800_RPM, OUTPUTS, RADIAL_CLEARANCE

C = RADIAL_CLEARANCE
W = JOURNAL_SPEED_1800_RPM
H = 1e-4
BUSH = ["bush_x", "bush_y", "bush_vx", "bush_vy", "bush_angle"]
REACTIONS = ["bush_force_x", "bush_force_y", "bush_torque"]

# In the bush frame: the journal at D moving at DD relative to the bush frame; ω_j, ω_b.
D = (0.45 * C, -0.35 * C)
DD = (0.08 * C * W, 0.05 * C * W)
WB = 0.3 * W
FRAMES = {
    "at rest": dict(bush_x=0.0, bush_y=0.0, bush_vx=0.0, bush_vy=0.0, bush_angle=0.0),
    "moved": dict(bush_x=3e-3, bush_y=-1.5e-3, bush_vx=0.4, bush_vy=-0.25, bush_angle=0.0),
    "turned": dict(bush_x=3e-3, bush_y=-1.5e-3, bush_vx=0.4, bush_vy=-0.25, bush_angle=2.3),
}


def turn(v, a):
    c, s = math.cos(a), math.sin(a)
    return (c * v[0] - s * v[1], s * v[0] + c * v[1])


def written(bush):
    """The journal's inputs (user frame) for the one state: j = b + R d,
    v_j = v_b + R(ḋ + ω_b J d), the inverse of d = R(−θ)(j − b), ḋ = R(−θ)(v_j − v_b) − ω_b J d."""
    a = bush["bush_angle"]
    rd = turn(D, a)
    rv = turn((DD[0] - WB * D[1], DD[1] + WB * D[0]), a)
    return dict(journal_x=bush["bush_x"] + rd[0], journal_y=bush["bush_y"] + rd[1],
                journal_vx=bush["bush_vx"] + rv[0], journal_vy=bush["bush_vy"] + rv[1],
                journal_speed=W, bush_speed=WB, **bush)


def run(open_slave, model, bush, steps=3):
    """The outputs after initialisation at the state and `steps` steps with it held (the
    mass-conserving film advances its content)."""
    s = open_slave(f"frame_{model}_{bush['bush_angle']}_{bush['bush_x']}")
    s.fmu.setInteger([s.vr["model"], s.vr["supply"]], [model, 1 if model else 0])
    s.set(supply_pressure=1e5, groove_angle=2.0, groove_width=0.2)
    s.initialize(**written(bush))
    for k in range(steps):
        s.fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
    names = OUTPUTS + REACTIONS + ["journal_x", "journal_y"] + BUSH
    return dict(zip(names, s.get(names)))


def matrix(out, kind):
    return np.array([[out[f"{kind}_xx"], out[f"{kind}_xy"]], [out[f"{kind}_yx"], out[f"{kind}_yy"]]])


@pytest.mark.parametrize("model", [0, 1, 2])
def test_one_state_in_three_frames_gives_one_turned_force(open_slave, model):
    """Forces turned by θ to 1e-10 of |F| (the film sees the same bush-frame inputs to round-off
    of the turning, ~1e-16; the finite films solve to ~1e-12); K and C turned, R M R(−θ), to 1e-8
    of their norm (the finite films' coefficients are differences over 1e-6 c, which amplify the
    inputs' round-off by ~1e6); torques, ε and h_min the same; the reactions −F exactly and the
    bush torque the same in every frame (it is frame invariant, 1e-10)."""
    out = {name: run(open_slave, model, bush) for name, bush in FRAMES.items()}
    ref = out["at rest"]
    f0 = (ref["force_x"], ref["force_y"])
    fm = math.hypot(*f0)
    assert fm > 100.0, ref
    for name, o in out.items():
        a = FRAMES[name]["bush_angle"]
        f = turn(f0, a)
        err = math.hypot(o["force_x"] - f[0], o["force_y"] - f[1]) / fm
        assert err < 1e-10, (model, name, err)
        rot = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
        for kind in ["stiffness", "damping"]:
            want = rot @ matrix(ref, kind) @ rot.T
            assert np.linalg.norm(matrix(o, kind) - want) < 1e-8 * np.linalg.norm(want), (model, name, kind)
        for k in ["friction_torque", "eccentricity_ratio", "min_film_thickness", "attitude_angle", "max_pressure"]:
            assert o[k] == pytest.approx(ref[k], rel=1e-10), (model, name, k)
        assert (o["bush_force_x"], o["bush_force_y"]) == (-o["force_x"], -o["force_y"])
        e = (o["journal_x"] - o["bush_x"], o["journal_y"] - o["bush_y"])
        assert o["bush_torque"] == -(o["friction_torque"] + (e[0] * o["force_y"] - e[1] * o["force_x"]))
        assert o["bush_torque"] == pytest.approx(ref["bush_torque"], rel=1e-10), (model, name)
    # The frames differ: a turned force is not the unturned one.
    assert abs(out["turned"]["force_x"] - ref["force_x"]) > 0.1 * fm


def test_orbit_reactions_are_the_journals_turned_about(tmp_path):
    """JournalBearingOrbit 0.5.0: under a 2 kN load the reactions are −F exactly and the torque
    −(T_j + e × F) with e the journal position (the bush centre is the origin), exactly: one
    shared function writes them, so only the printing of the doubles could separate them."""
    r = simulate_fmu(str(FMU_DIR / "JournalBearingOrbit.fmu"), stop_time=0.02, output_interval=1e-3,
                     start_values={"load_x": -2000.0, "load_y": 500.0},
                     output=["journal_x", "journal_y", "force_x", "force_y", "friction_torque"] + REACTIONS)
    for row in r[1:]:
        assert (row["bush_force_x"], row["bush_force_y"]) == (-row["force_x"], -row["force_y"])
        exf = row["journal_x"] * row["force_y"] - row["journal_y"] * row["force_x"]
        assert row["bush_torque"] == -(row["friction_torque"] + exf)
        assert abs(exf) > 1e-3 * abs(row["friction_torque"])


def test_turned_bush_in_libcosim(journal_bearing_fmu, open_slave):
    """The turned, moving bush through libcosim's fixed-step master: the force is the at-rest
    one (fmpy) turned by θ to 1e-10 of |F|, and the reactions −F exactly."""
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_step_size(step_size=100_000)
    slave = CosimLocalSlave(fmu_path=str(journal_bearing_fmu), instance_name="turned")
    index = execution.add_local_slave(slave)
    assert index >= 0
    real = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer)
    inputs = written(FRAMES["turned"])
    for k, x in inputs.items():
        assert execution.real_initial_value(index, real[k], float(x)), k
    assert execution.step(2)
    names = ["force_x", "force_y"] + REACTIONS
    got = dict(zip(names, observer.last_real_values(index, [real[k] for k in names])))
    ref = run(open_slave, 0, FRAMES["at rest"], steps=2)
    f = turn((ref["force_x"], ref["force_y"]), FRAMES["turned"]["bush_angle"])
    fm = math.hypot(*f)
    assert math.hypot(got["force_x"] - f[0], got["force_y"] - f[1]) < 1e-10 * fm
    assert (got["bush_force_x"], got["bush_force_y"]) == (-got["force_x"], -got["force_y"])
