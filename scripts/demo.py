"""Runs every packed FMU's default experiment in FMPy and writes one CSV per FMU to out/demo/."""
import pathlib
import subprocess
import sys

import numpy as np
from fmpy import simulate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main():
    out = ROOT / "out" / "demo"
    out.mkdir(parents=True, exist_ok=True)
    names = subprocess.run([str(ROOT / "target/release/xtask"), "list"], check=True,
                           capture_output=True, text=True).stdout.split("\n")
    for line in filter(None, names):
        name = line.split()[0]
        result = simulate_fmu(str(ROOT / "target" / "fmu" / f"{name}.fmu"))
        path = out / f"{name}.csv"
        np.savetxt(path, result, delimiter=",", header=",".join(result.dtype.names), comments="",
                   fmt="%.17g")
        print(f"{name}: {len(result)} rows -> {path.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
