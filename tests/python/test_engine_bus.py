"""The bundled systems' wiring against an independent list of the engine bus (issue 25, item 4).

scripts/make-engine-systems writes the .ssd files and test_engine_system.py checks they are what it
writes; this test checks what it writes against the engine bus written out here by hand from the
port names of DESIGN.md (and the ports added since, named in docs/fmu-guide.md): every connection,
its direction, nothing missing and nothing extra, and each end's causality in the committed
modelDescription.xml of its FMU (an output starts a connection, an input ends it)."""

import xml.etree.ElementTree as ET

import pytest

from conftest import REPO

SYSTEMS = REPO / "fmu" / "systems"
ENGINES = ["ricardo_e6", "honda_crf450r_4250", "honda_crf450r_6250", "liner_vibration_gasoline", "research_diesel"]
SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
FMU_OF = {"crank": "CrankTrain", "main1": "JournalBearing", "main2": "JournalBearing", "big_end": "JournalBearingOrbit",
          "skirt": "PistonSkirt", "rings": "RingPack"}


def engine_bus():
    """(from component, output, to component, input) of a five-conjunction engine."""
    bus = set()
    for n in (1, 2):
        main = f"main{n}"
        # The crank train's main journal drives its bearing; the film acts back on the journal.
        for a in ("x", "y", "vx", "vy"):
            bus.add(("crank", f"journal{n}_{a}", main, f"journal_{a}"))
        bus.add(("crank", "crank_speed", main, "journal_speed"))
        for p in ("force_x", "force_y", "friction_torque"):
            bus.add((main, p, "crank", f"bearing{n}_{p}"))
        for kind in ("stiffness", "damping"):
            for ij in ("xx", "xy", "yx", "yy"):
                bus.add((main, f"{kind}_{ij}", "crank", f"bearing{n}_{kind}_{ij}"))
        # Where the force and coefficients hold (issue 18).
        for a in ("x", "y", "vx", "vy"):
            bus.add((main, f"evaluated_{a}", "crank", f"bearing{n}_evaluated_{a}"))
    # The big end is loaded by the con-rod force on the crank pin, in the con-rod frame, along its
    # rate from the crank's time (issue 18), at the crank pin's speed relative to the rod.
    bus |= {("crank", "crankpin_load_rod_x", "big_end", "load_x"), ("crank", "crankpin_load_rod_y", "big_end", "load_y"),
            ("crank", "crankpin_load_rod_rate_x", "big_end", "load_rate_x"),
            ("crank", "crankpin_load_rod_rate_y", "big_end", "load_rate_y"),
            ("crank", "output_time", "big_end", "load_time"),
            ("crank", "crankpin_relative_speed", "big_end", "journal_speed"),
            ("big_end", "friction_torque", "crank", "crankpin_friction_torque")}
    # The piston's primary motion and the gas pressure drive the skirt and the rings; their
    # friction acts back on the piston. The crank train's side_force is the skirt's input "used
    # when connected, as in every bundled system" (DESIGN.md; issue 22: one side force).
    for p in ("piston_position", "piston_velocity", "piston_acceleration", "conrod_angle", "cylinder_pressure", "side_force"):
        bus.add(("crank", p, "skirt", p))
    bus.add(("skirt", "friction_force", "crank", "piston_friction_force"))
    for p in ("piston_position", "piston_velocity", "cylinder_pressure"):
        bus.add(("crank", p, "rings", p))
    bus.add(("rings", "friction_force", "crank", "ring_friction_force"))
    return bus


def causalities(model_identifier):
    root = ET.parse(REPO / "modelDescription" / f"{model_identifier}.xml").getroot()
    return {v.get("name"): v.get("causality") for v in root.iter("ScalarVariable")}


@pytest.mark.parametrize("engine", ENGINES)
def test_the_system_wires_the_engine_bus(engine):
    root = ET.parse(SYSTEMS / f"{engine}.ssd").getroot()
    wired = {(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
             for c in root.iter(f"{SSD}Connection")}
    bus = engine_bus()
    assert not bus - wired, f"{engine}: missing {sorted(bus - wired)}"
    assert not wired - bus, f"{engine}: not on the engine bus {sorted(wired - bus)}"
    components = {c.get("name"): c.get("source") for c in root.iter(f"{SSD}Component")}
    assert {n: s.removesuffix(".fmu") for n, s in components.items()} == FMU_OF
    kinds = {m: causalities(m) for m in set(FMU_OF.values())}
    for a, out, b, inp in wired:
        assert kinds[FMU_OF[a]].get(out) == "output", f"{engine}: {a}.{out} is not an output of {FMU_OF[a]}"
        assert kinds[FMU_OF[b]].get(inp) == "input", f"{engine}: {b}.{inp} is not an input of {FMU_OF[b]}"


@pytest.mark.parametrize("engine", ENGINES)
def test_the_skirt_takes_the_side_force_it_is_wired_to(engine):
    """A connected side_force moves the skirt only with side_force_source = 1 (else the skirt uses
    the massless con-rod's and ignores the input): every system's skirt set says 1."""
    root = ET.parse(SYSTEMS / f"{engine}.ssd").getroot()
    [skirt] = [c for c in root.iter(f"{SSD}Component") if c.get("name") == "skirt"]
    [binding] = list(skirt.iter(f"{SSD}ParameterBinding"))
    ssv = ET.parse(SYSTEMS / binding.get("source")).getroot()
    values = {p.get("name"): p for p in ssv.iter("{http://ssp-standard.org/SSP1/SystemStructureParameterValues}Parameter")}
    [integer] = list(values["side_force_source"])
    assert integer.tag.endswith("Integer") and integer.get("value") == "1", f"{engine}: {binding.get('source')}"
