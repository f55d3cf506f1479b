#!/usr/bin/env python3
"""Stepping from Python against the C++ `bench`, side by side: pile_20k, 600 steps (75 frames of
8 substeps) from the scene's start on one thread, interleaved, median of 5 rounds each.

    PYTHONPATH=build/release/python python3 bench/python_step.py build/release/verletbox scenes/pile_20k.toml
"""
import csv
import io
import statistics
import subprocess
import sys
import time

import verletbox as vb

exe, scene_file = sys.argv[1], sys.argv[2]
rounds = int(sys.argv[3]) if len(sys.argv) > 3 else 5
scene = vb.load_scene(scene_file)
frames = 600 // scene.substeps
cpp, py = [], []
for _ in range(rounds):
    out = subprocess.run([exe, "bench", scene_file, "--frames", str(frames), "--threads", "1"],
                         capture_output=True, text=True, check=True).stdout
    row = next(csv.DictReader(io.StringIO(out)))
    cpp.append(float(row["ms_per_frame"]) / scene.substeps)
    world = vb.World(scene, threads=1)
    t = time.perf_counter()
    world.step(frames * scene.substeps)
    py.append((time.perf_counter() - t) * 1e3 / (frames * scene.substeps))
c, p = statistics.median(cpp), statistics.median(py)
print(f"{scene_file}: {frames * scene.substeps} steps, 1 thread, median of {rounds} interleaved rounds")
print(f"  C++ bench          {c:.4f} ms/step  (rounds: {', '.join(f'{x:.4f}' for x in cpp)})")
print(f"  Python World.step  {p:.4f} ms/step  (rounds: {', '.join(f'{x:.4f}' for x in py)})")
print(f"  Python / C++ = {p / c:.4f}")
