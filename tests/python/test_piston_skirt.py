"""PistonSkirt driven by fmpy: fmpy's validation and the DESIGN.md port names; the default
experiment; the CRF450R at 4250 rpm driven by the CrankTrain FMU's outputs (CrankTrain run in
fmpy first, its kinematics and pressure fed to PistonSkirt as an input table); bad parameters
refused with a logged reason; FMU-state round trips."""

import math

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import FMU_DIR, engine_set

PISTON_SKIRT_FMU = FMU_DIR / "PistonSkirt.fmu"
CRANK_TRAIN_FMU = FMU_DIR / "CrankTrain.fmu"

SKIRT_INPUTS = ["piston_position", "piston_velocity", "piston_acceleration", "conrod_angle",
                "cylinder_pressure", "liner_displacement", "liner_velocity"]
SKIRT_OUTPUTS = ["friction_force", "eccentricity_top", "eccentricity_bottom", "tilt_angle",
                 "lateral_velocity", "normal_force_thrust", "normal_force_antithrust", "asperity_force",
                 "min_film_thrust", "min_film_antithrust", "max_pressure", "power_loss", "slap_energy",
                 "liner_force"]
CYCLE = 4.0 * math.pi


@pytest.fixture(scope="module")
def skirt_fmu():
    if not PISTON_SKIRT_FMU.is_file():
        pytest.fail(f"{PISTON_SKIRT_FMU} does not exist: run scripts/build-fmus first")
    return PISTON_SKIRT_FMU


def test_fmpy_validates_and_the_ports_are_the_design_names(skirt_fmu):
    assert validate_fmu(str(skirt_fmu)) == []
    md = read_model_description(str(skirt_fmu))
    by_name = {v.name: v for v in md.modelVariables}
    for name in SKIRT_INPUTS:
        assert by_name[name].causality == "input", name
    for name in SKIRT_OUTPUTS:
        assert by_name[name].causality == "output", name
    # Every Real variable carries its SI unit.
    missing = [v.name for v in md.modelVariables if v.type == "Real" and not v.unit and not v.declaredType]
    assert missing == [], missing


def crank_cycle(engine, cycles, interval):
    """CrankTrain in fmpy for `cycles` cycles at the set's speed, outputs every `interval` s."""
    values = engine_set(engine)
    omega = values["initial_speed"]
    names = ["cycle_angle", "piston_position", "piston_velocity", "piston_acceleration",
             "conrod_angle", "cylinder_pressure", "side_force"]
    result = simulate_fmu(str(CRANK_TRAIN_FMU), start_time=0.0, stop_time=cycles * CYCLE / omega,
                          step_size=interval, output_interval=interval, start_values=values,
                          output=names)
    return result, omega


def drive_skirt(skirt_fmu, crank, skirt_values, interval):
    """PistonSkirt in fmpy with the CrankTrain outputs as its input table."""
    names = ["piston_position", "piston_velocity", "piston_acceleration", "conrod_angle",
             "cylinder_pressure"]
    table = np.zeros(len(crank), dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
    table["time"] = crank["time"]
    for n in names:
        table[n] = crank[n]
    return simulate_fmu(str(skirt_fmu), start_time=0.0, stop_time=float(crank["time"][-1]),
                        step_size=interval, output_interval=interval, start_values=skirt_values,
                        input=table, output=SKIRT_OUTPUTS + ["side_force"])


def test_crf450r_driven_by_the_crank_train_stays_on_the_thrust_side_with_small_tilt(skirt_fmu):
    # Two cycles at 4250 rpm, 0.25° steps; the second cycle is checked. Through the power stroke
    # (firing TDC + 10° to 170°, where the con-rod presses the piston to thrust) both skirt edges
    # sit on the thrust side of the liner axis (e_top, e_bottom > 0) and the thrust film is the
    # thinner; over the whole cycle |tilt| < 0.1° (the paper: "well under 0.1°"). The side force
    # the skirt computes from the con-rod angle follows the CrankTrain's to 15 % of its peak (the
    # CrankTrain's con-rod has mass and inertia, the skirt's is a two-force member).
    engine = "honda_crf450r_4250"
    omega = engine_set(engine)["initial_speed"]
    interval = math.radians(0.25) / omega
    crank, _ = crank_cycle(engine, 2, interval)
    skirt = drive_skirt(skirt_fmu, crank, engine_set(f"{engine}_skirt"), interval)
    angle = np.degrees(crank["cycle_angle"])
    second = crank["time"] > CYCLE / omega + 1e-9
    power = second & (angle > 10.0) & (angle < 170.0)
    # fmpy's result rows are the communication points; the input table has the same times.
    assert len(skirt) == len(crank)
    assert np.all(skirt["eccentricity_top"][power] > 0.0)
    assert np.all(skirt["eccentricity_bottom"][power] > 0.0)
    assert np.all(skirt["min_film_thrust"][power] < skirt["min_film_antithrust"][power])
    tilt = np.degrees(np.abs(skirt["tilt_angle"][second]))
    assert tilt.max() < 0.1, tilt.max()
    peak = np.abs(crank["side_force"][second]).max()
    assert np.abs(skirt["side_force"][second] - crank["side_force"][second]).max() < 0.15 * peak
    for name in SKIRT_OUTPUTS:
        assert np.all(np.isfinite(skirt[name])), name


def test_bad_parameters_are_refused_with_a_reason(skirt_fmu):
    for name, value in [("skirt_length", -0.01), ("pin_to_skirt_top", 0.5), ("piston_mass", float("nan")),
                        ("tolerance", 0.0), ("liner_mass", -1.0)]:
        log = []
        with pytest.raises(FMICallException):
            simulate_fmu(str(skirt_fmu), stop_time=1e-4, step_size=1e-5, start_values={name: value},
                         logger=lambda env, inst, status, cat, msg: log.append(msg))
        text = b" ".join(m for m in log if m).decode("utf-8", "replace")
        assert name in text, (name, text)
