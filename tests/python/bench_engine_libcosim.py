"""The bundled E6 system in libcosim at its own 2° macro step, as shipped: the .ssd, its .ssv sets
and the .fmu files in one directory, CosimExecution.from_ssp_file, four cycles through
execution.step. Prints, as one JSON object a line,

  engine_cycle_rtf_libcosim   wall time of the stepping / simulated time (median of 3 runs),

beside scripts/bench's engine_cycle_rtf (our master's default run of the same system), so that one
run of scripts/bench compares the two on the same machine. Loading is not counted.
Usage: python tests/python/bench_engine_libcosim.py (after scripts/build-fmus)."""

import json
import re
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SYSTEMS = REPO / "fmu" / "systems"
FMU_DIR = REPO / "target" / "fmu"
RUNS = 3


def main():
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.ERROR)
    ssd = (SYSTEMS / "ricardo_e6.ssd").read_text()
    step = float(re.search(r'<tribodyn:Master [^>]*step="([^"]+)"', ssd).group(1))
    stop = float(re.search(r'<ssd:DefaultExperiment [^>]*stopTime="([^"]+)"', ssd).group(1))
    steps = int(round(stop / step))
    factors = []
    with tempfile.TemporaryDirectory() as d:
        for f in list(SYSTEMS.glob("*.ss?")) + list(FMU_DIR.glob("*.fmu")):
            shutil.copy(f, Path(d) / f.name)
        for _ in range(RUNS):
            execution = CosimExecution.from_ssp_file(str(Path(d) / "ricardo_e6.ssd"), step_size=int(round(step * 1e9)))
            start = time.perf_counter()
            if not execution.step(steps):
                print(f"libcosim stopped the E6 at {execution.status().current_time * 1e-9} s", file=sys.stderr)
                return 1
            factors.append((time.perf_counter() - start) / (steps * step))
            del execution
    print(f"engine_cycle_rtf_libcosim: runs {', '.join(f'{x:.3f}' for x in factors)}", file=sys.stderr)
    print(json.dumps({"name": "engine_cycle_rtf_libcosim", "value": round(statistics.median(factors), 6), "unit": "1"}), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
