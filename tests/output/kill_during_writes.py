#!/usr/bin/env python3
"""SIGTERM at any moment of a run leaves no file that looks complete but is not.

Usage: kill_during_writes.py FEMPD OUT_DIR

Runs a scene whose output takes about a second to write, and kills it with SIGTERM
after a series of delays that fall before, during and after the writes. After each
kill: a nodes.csv or VTU piece in the folder must be whole (files are written in a
staging folder and renamed in, src/output/output_set.hpp), and a summary.json (the
record that the run finished, moved in last) only beside a complete set.
"""
import os
import signal
import subprocess
import sys
import time

fempd, out = sys.argv[1], sys.argv[2]
NODES = 400001
# Every writer on (csv and VTU are off by default above 1e5 nodes).
scene = ["run", "inputs/bar1d_table2.yaml", "--quiet", "--out", out,
         "--set", f"domain.nodes={NODES}", "--set", "parameters.gamma=3",
         "--set", "output.csv=true", "--set", "output.vtu=true", "--set", "output.exodus=true"]


def whole_csv(path):
    with open(path, "rb") as f:
        data = f.read()
    return data.endswith(b"\n") and data.count(b"\n") == NODES + 1


def whole_vtu(path):
    with open(path, "rb") as f:
        f.seek(max(0, os.path.getsize(path) - 64))
        return f.read().rstrip().endswith(b"</VTKFile>")


# How long a whole run takes here, to spread the kills over it.
t0 = time.monotonic()
subprocess.run([fempd] + scene, check=True)
total = time.monotonic() - t0
failures, summaries = [], 0
for k in range(12):
    delay = total * (0.1 + 0.08 * k)
    p = subprocess.Popen([fempd] + scene)
    time.sleep(delay)
    p.send_signal(signal.SIGTERM)
    p.wait()
    names = set(os.listdir(out)) if os.path.isdir(out) else set()
    if "nodes.csv" in names and not whole_csv(os.path.join(out, "nodes.csv")):
        failures.append(f"kill at {delay:.2f} s: truncated nodes.csv")
    for n in names:
        if n.endswith(".vtu") and not whole_vtu(os.path.join(out, n)):
            failures.append(f"kill at {delay:.2f} s: truncated {n}")
    if "summary.json" in names:
        summaries += 1
        if not {"nodes.csv", "fempd.pvtu", "fempd_0.vtu", "fempd.e"} <= names:
            failures.append(f"kill at {delay:.2f} s: summary.json beside an incomplete set {sorted(names)}")
print(f"run takes {total:.2f} s; 12 kills, {summaries} after the run had finished")
if failures:
    print("\n".join(failures))
    sys.exit(1)
print("every kill left whole files only")
