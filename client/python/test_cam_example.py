#!/usr/bin/env python3
"""Runs the CAM example against a real sphcutd (synthetic orthogonal runner, so the SPH sweep
takes a second) and checks its answer: the characterisation it triggered is followed to the end,
forces come back for a full revolution, and power = torque x spindle speed at every angle."""
import argparse
import io
import math
import os
import re
import subprocess
import sys
import tempfile
from contextlib import redirect_stdout


def start_server(sphcutd, data_dir):
    proc = subprocess.Popen([sphcutd, "--listen", "127.0.0.1:0", "--data-dir", data_dir,
                             "--runner", "synthetic", "--synthetic-run-ms", "100"],
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    line = proc.stdout.readline()
    m = re.match(r"sphcutd listening on port (\d+)", line)
    if not m:
        proc.kill()
        raise RuntimeError(f"sphcutd did not start: {line!r}")
    return proc, int(m.group(1))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--sphcutd", required=True)
    p.add_argument("--stubs", required=True)
    a = p.parse_args()
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import cam_forces_example

    with tempfile.TemporaryDirectory() as data_dir:
        proc, port = start_server(a.sphcutd, data_dir)
        try:
            out = io.StringIO()
            with redirect_stdout(out):
                rc = cam_forces_example.main(["--server", f"127.0.0.1:{port}", "--stubs", a.stubs,
                                              "--spindle-rpm", "6000", "--csv"])
            text = out.getvalue()
        finally:
            proc.terminate()
            proc.wait(timeout=20)
    assert rc == 0, text
    lines = text.splitlines()
    assert lines[0].startswith("coefficients coefficients/"), lines[0]
    header = lines.index("angle_deg,fx_n,fy_n,fz_n,torque_nm,power_w")
    rows = [[float(v) for v in l.split(",")] for l in lines[header + 1:]]
    assert len(rows) == 360, len(rows)
    omega = 2 * math.pi * 6000 / 60
    peak = max(abs(r[1]) + abs(r[2]) for r in rows)
    assert peak > 10.0, peak  # a 2 mm deep cut in AA7075 pushes the tool with tens of N
    for angle, fx, fy, fz, torque, power in rows:
        assert abs(power - torque * omega) <= 1e-3 * max(1.0, abs(power)), (angle, torque, power)
    print(f"ok: {len(rows)} angles, peak |Fx|+|Fy| {peak:.1f} N")
    return 0


if __name__ == "__main__":
    sys.exit(main())
