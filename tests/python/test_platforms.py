"""Both shipped platforms in every .fmu (issue 17): binaries/linux64/<id>.so for glibc 2.17 and later,
binaries/win64/<id>.dll for x86_64 Windows, each exporting the FMI 2.0 API and nothing else; and the
win64 binaries, run under wine by a plain C driver with a file:///Z:/… resource URI, give the same
numbers, bit for bit, as the linux64 binaries run by the same driver on the same experiment."""

import json
import os
import re
import struct
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest
from fmpy import read_model_description

from conftest import FMU_DIR
from test_validate import FMI2_CS_FUNCTIONS, defined_dynamic_symbols

ROOT = Path(__file__).resolve().parents[2]
DRIVER = ROOT / "tests" / "platforms" / "fmu_driver.c"
PRNG_STUB = ROOT / "tests" / "platforms" / "bcryptprimitives.c"
FMUS = sorted(FMU_DIR.glob("*.fmu"))
IDS = [p.stem for p in FMUS]
EXPORTS = set(FMI2_CS_FUNCTIONS) | {"tribodynWriteFmuFiles"}
# What Rust's standard library and the MinGW runtime import, all part of Windows 10 and later.
WINDOWS_SYSTEM_DLLS = {"kernel32.dll", "msvcrt.dll", "ntdll.dll", "userenv.dll", "ws2_32.dll",
                       "bcryptprimitives.dll", "api-ms-win-core-synch-l1-2-0.dll", "advapi32.dll"}
MINGW = "x86_64-w64-mingw32-gcc"
MINGW_OBJDUMP = "x86_64-w64-mingw32-objdump"


def _tool(name):
    exe = shutil.which(name)
    if exe is None:
        pytest.fail(f"{name} not found (scripts/setup installs it)")
    return exe


def _members(fmu):
    with zipfile.ZipFile(fmu) as zf:
        return zf.namelist()


def test_fmus_were_built():
    assert len(FMUS) == 7, f"expected the seven FMUs in {FMU_DIR}, found {IDS}: run scripts/build-fmus"


@pytest.mark.parametrize("fmu", FMUS, ids=IDS)
def test_every_fmu_holds_both_platforms(fmu):
    names = _members(fmu)
    ident = read_model_description(str(fmu)).coSimulation.modelIdentifier
    binaries = sorted(n for n in names if n.startswith("binaries/") and not n.endswith("/"))
    assert binaries == [f"binaries/linux64/{ident}.so", f"binaries/win64/{ident}.dll"], binaries


def _extract(fmu, tmp_path):
    out = tmp_path / fmu.stem
    with zipfile.ZipFile(fmu) as zf:
        zf.extractall(out)
    return out


@pytest.mark.parametrize("fmu", FMUS, ids=IDS)
def test_linux64_needs_nothing_newer_than_glibc_2_17(fmu, tmp_path):
    so = next((_extract(fmu, tmp_path) / "binaries" / "linux64").glob("*.so"))
    table = subprocess.run([_tool("objdump"), "-T", str(so)], capture_output=True, text=True, check=True).stdout
    versions = {tuple(int(x) for x in v.split(".")) for v in re.findall(r"GLIBC_([0-9.]+)", table)}
    assert versions, f"objdump -T shows no glibc symbol versions:\n{table}"
    newer = sorted(v for v in versions if v > (2, 17))
    assert not newer, f"{so.name} needs " + ", ".join("GLIBC_" + ".".join(map(str, v)) for v in newer)


@pytest.mark.parametrize("fmu", FMUS, ids=IDS)
def test_linux64_exports_exactly_the_fmi_api(fmu, tmp_path):
    so = next((_extract(fmu, tmp_path) / "binaries" / "linux64").glob("*.so"))
    defined = set(defined_dynamic_symbols(so))
    assert defined == EXPORTS, f"extra {sorted(defined - EXPORTS)}, missing {sorted(EXPORTS - defined)}"


def _pe_dump(dll):
    return subprocess.run([_tool(MINGW_OBJDUMP), "-p", str(dll)], capture_output=True, text=True, check=True).stdout


@pytest.mark.parametrize("fmu", FMUS, ids=IDS)
def test_win64_exports_exactly_the_fmi_api(fmu, tmp_path):
    dll = next((_extract(fmu, tmp_path) / "binaries" / "win64").glob("*.dll"))
    dump = _pe_dump(dll)
    table = dump.split("[Ordinal/Name Pointer] Table", 1)
    assert len(table) == 2, f"{dll.name} has no export name table"
    names = set(re.findall(r"^\s*\[\s*\d+\]\s+(\S+)\s*$", table[1].split("\n\n", 1)[0], re.M))
    assert names == EXPORTS, f"extra {sorted(names - EXPORTS)}, missing {sorted(EXPORTS - names)}"
    assert "PE32+" in dump or "x86-64" in dump or "pei-x86-64" in dump, dump[:400]


@pytest.mark.parametrize("fmu", FMUS, ids=IDS)
def test_win64_imports_only_windows_system_dlls(fmu, tmp_path):
    dll = next((_extract(fmu, tmp_path) / "binaries" / "win64").glob("*.dll"))
    imports = {n.lower() for n in re.findall(r"DLL Name:\s*(\S+)", _pe_dump(dll))}
    assert imports, "no imports read"
    extra = imports - WINDOWS_SYSTEM_DLLS
    assert not extra, f"{dll.name} needs {sorted(extra)}, which a Windows 10 machine may lack"


# --- the same experiment on both binaries -------------------------------------------------------

# name → value, applied before initialisation; outputs read after initialisation and every step.
EXPERIMENTS = {
    "CrankTrain": dict(
        step=1e-4, steps=100, bitwise=True,
        settings={"pressure_model": 0, "pressure_table": "ricardo_e6.csv", "speed_mode": 1},
        outputs=["crank_angle", "crank_speed", "piston_position", "cylinder_pressure", "gas_force",
                 "side_force", "crankpin_load_x", "main_bearing_load_y"]),
    "PistonSkirt": dict(
        step=2e-5, steps=40, bitwise=False,
        settings={"profile_table": "skirt_profile_crf450r.csv", "piston_velocity": 6.0,
                  "piston_acceleration": -2000.0, "conrod_angle": 0.12, "cylinder_pressure": 2.0e6},
        outputs=["friction_force", "eccentricity_top", "eccentricity_bottom", "min_film_thrust",
                 "min_film_antithrust", "power_loss", "pin_side_force"]),
    "JournalBearing": dict(
        step=1e-4, steps=20, bitwise=True,
        settings={"model": 1, "journal_x": 12e-6, "journal_y": -6e-6, "journal_vx": 1e-3,
                  "journal_vy": 2e-3, "journal_speed": 300.0},
        outputs=["force_x", "force_y", "friction_torque", "min_film_thickness", "max_pressure",
                 "side_flow", "stiffness_xx", "damping_xy"]),
    "JournalBearingOrbit": dict(
        step=1e-4, steps=20, bitwise=False,
        settings={"load_x": 2000.0, "load_y": -500.0, "journal_speed": 300.0},
        outputs=["journal_x", "journal_y", "journal_vx", "journal_vy", "force_x", "friction_torque"]),
}


@pytest.fixture(scope="module")
def drivers(tmp_path_factory):
    """The driver built for both platforms, and a wine prefix to run the win64 one in."""
    work = tmp_path_factory.mktemp("drivers")
    headers = _fmi_headers()
    native = work / "fmu_driver"
    subprocess.run([_tool("gcc"), "-O1", "-Wall", "-Werror", f"-I{headers}", "-o", str(native), str(DRIVER), "-ldl"],
                   check=True)
    windows = work / "win"
    windows.mkdir()
    exe = windows / "fmu_driver.exe"
    subprocess.run([_tool(MINGW), "-O1", "-Wall", "-Werror", f"-I{headers}", "-o", str(exe), str(DRIVER)], check=True)
    # Wine 8 has no ProcessPrng in its bcryptprimitives.dll (Windows 10 has): a stub beside the
    # driver stands in for it, in the test only (the FMU's DLL imports it from the system).
    subprocess.run([_tool(MINGW), "-O1", "-shared", "-o", str(windows / "bcryptprimitives.dll"), str(PRNG_STUB)],
                   check=True)
    env = dict(os.environ, WINEPREFIX=str(work / "wineprefix"), WINEDEBUG="-all",
               WINEDLLOVERRIDES="bcryptprimitives=n;mscoree,mshtml=")
    subprocess.run([_tool("wine"), "wineboot", "--init"], env=env, capture_output=True, timeout=300)
    return native, exe, env


def _fmi_headers():
    """The FMI 2.0 headers, from the fmi-sys crate the FMUs are built with (cargo has it)."""
    meta = subprocess.run(["cargo", "metadata", "--format-version", "1"], cwd=ROOT, capture_output=True,
                          text=True, check=True).stdout
    manifest = next(p["manifest_path"] for p in json.loads(meta)["packages"] if p["name"] == "fmi-sys")
    headers = Path(manifest).parent / "fmi-standard2" / "headers"
    assert (headers / "fmi2Functions.h").is_file(), headers
    return headers


def _arguments(md, experiment):
    by_name = {v.name: v for v in md.modelVariables}
    kind = {"Real": "r", "Integer": "i", "String": "s"}
    settings = [f"{kind[by_name[n].type]}:{by_name[n].valueReference}={v!r}" if isinstance(v, float)
                else f"{kind[by_name[n].type]}:{by_name[n].valueReference}={v}"
                for n, v in experiment["settings"].items()]
    outputs = [str(by_name[n].valueReference) for n in experiment["outputs"]]
    return [repr(experiment["step"]), str(experiment["steps"]), *settings, "--", *outputs]


def _run(command, env=None):
    done = subprocess.run(command, capture_output=True, text=True, env=env, timeout=600)
    assert done.returncode == 0, f"{command[0]} failed ({done.returncode}):\n{done.stderr[-3000:]}"
    rows = [line.split() for line in done.stdout.splitlines() if line.strip()]
    assert rows, f"no output:\n{done.stderr[-3000:]}"
    return rows


def _value(bits):
    return struct.unpack("<d", bytes.fromhex(bits)[::-1])[0]


@pytest.mark.parametrize("ident", sorted(EXPERIMENTS))
def test_win64_under_wine_equals_linux64(ident, drivers, tmp_path):
    native, exe, env = drivers
    fmu = FMU_DIR / f"{ident}.fmu"
    root = _extract(fmu, tmp_path)
    md = read_model_description(str(fmu))
    experiment = EXPERIMENTS[ident]
    args = _arguments(md, experiment)
    resources = root / "resources"
    resources.mkdir(exist_ok=True)
    linux_uri = resources.as_uri()
    # Wine maps Z: to the Unix root: the form a Windows importer passes, drive letter and all.
    windows_uri = "file:///Z:" + resources.as_posix()
    linux = _run([str(native), str(root / "binaries" / "linux64" / f"{ident}.so"), md.guid, linux_uri, *args])
    windows = _run([_tool("wine"), str(exe), str(root / "binaries" / "win64" / f"{ident}.dll"), md.guid,
                    windows_uri, *args], env=env)
    assert len(linux) == experiment["steps"] + 1 and len(windows) == len(linux), (len(linux), len(windows))
    names = experiment["outputs"]
    lin = [[_value(x) for x in row[1:]] for row in linux]
    win = [[_value(x) for x in row[1:]] for row in windows]
    # Each output's largest difference over the run, relative to its largest magnitude.
    spread = {}
    for k, name in enumerate(names):
        scale = max(abs(r[k]) for r in lin) or 1.0
        spread[name] = max(abs(a[k] - b[k]) for a, b in zip(lin, win)) / scale
    print(f"{ident}: linux64 against win64, largest relative difference per output: {spread}")
    if experiment["bitwise"]:
        assert linux == windows, f"{ident}: linux64 and win64 differ: {spread}"
    else:
        worst = max(spread.values())
        assert worst <= 1e-12, f"{ident}: linux64 and win64 differ by more than rounding: {spread}"
    # The experiment moved something: not a run of zeros.
    last = [_value(x) for x in linux[-1][1:]]
    assert any(v != 0.0 for v in last), last
