#!/usr/bin/env python3
"""Measures the ventral-loop saturation risk of MODEL.md §2 with `animat bg`.

For salience profiles from narrow to flat (with the appendix's 0.2 P persistence on), runs the
36-channel ventral loop for 3 s, and prints the steady EP/SNr outputs: min, max, how many
channels are saturated at 1, the STN sum and the vector-sum heading. Traces are kept in
out/bg_saturation/ for plotting. Usage: tools/bg_saturation.py [path/to/animat]
"""
import csv, math, os, subprocess, sys

animat = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "build", "animat")
outdir = os.path.join("out", "bg_saturation")
os.makedirs(outdir, exist_ok=True)

def raised_cosine(height, width, centre=9):
    # `width` channels wide at the base, peak `height` at `centre` (10 deg per channel)
    v = []
    for k in range(36):
        d = min(abs(k - centre), 36 - abs(k - centre))
        v.append(height * 0.5 * (1 + math.cos(math.pi * d / (width / 2))) if d < width / 2 else 0.0)
    return v

profiles = [
    ("narrow h0.5 w2", [0.5 if k in (9, 10) else 0.0 for k in range(36)]),
    ("cosine h0.5 w9", raised_cosine(0.5, 9)),
    ("cosine h0.8 w9", raised_cosine(0.8, 9)),
    ("cosine h0.8 w18", raised_cosine(0.8, 18)),
    ("cosine h0.8 w36", raised_cosine(0.8, 36)),
    ("flat 0.5", [0.5] * 36),
    ("flat 0.8", [0.8] * 36),
]

print(f"{'profile':18s} {'EP min':>7s} {'EP max':>7s} {'sat':>4s} {'STN sum':>8s} {'heading':>8s}")
for name, sal in profiles:
    tag = name.replace(" ", "_")
    sched = os.path.join(outdir, f"{tag}_saliences.csv")
    trace = os.path.join(outdir, f"{tag}_trace.csv")
    with open(sched, "w") as f:
        f.write("t," + ",".join(f"v{k}" for k in range(36)) + "\n")
        f.write("0," + ",".join(repr(x) for x in sal) + "\n")
    subprocess.run([animat, "bg", "--loop", "ventral", "--saliences", sched, "--duration", "3",
                    "--every", "10", "--persistence", "--out", trace], check=True, stdout=subprocess.DEVNULL)
    with open(trace) as f:
        rows = list(csv.DictReader(f))
    last = rows[-1]
    ep = [float(last[f"ventral.ep.{k}"]) for k in range(36)]
    stn = sum(float(last[f"ventral.stn.{k}"]) for k in range(36))
    sat = sum(1 for e in ep if e >= 0.999)
    h = last["ventral.heading_deg"]
    print(f"{name:18s} {min(ep):7.3f} {max(ep):7.3f} {sat:4d} {stn:8.2f} {(float(h) if h else float('nan')):8.1f}")
print(f"traces: {outdir}/")
