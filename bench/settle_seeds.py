#!/usr/bin/env python3
"""How far a pile settles, over many jitter seeds: the last second's mean kinetic energy a
circle (`kinetic_energy_last_s_mean` / N) after a run of `bench`, once for each seed.

One run of a dense frictionless pile says little: whether it still rearranges at 30 s is close
to a coin flip, and nearby seeds differ by three orders of magnitude. The median over seeds,
and how many seeds end below a bound, are the figures to compare (docs/physics.md "Contacts").

    python3 bench/settle_seeds.py build/release/verletbox scenes/pile_5k.toml --seeds 1-24
    python3 bench/settle_seeds.py build/release/verletbox scenes/pile_5k.toml --substeps 16
    python3 bench/settle_seeds.py build/release/verletbox scenes/pile_5k.toml --sweeps 3

Each seed is a copy of the scene in a temporary folder with every `seed = …` line set to it
(and `substeps = …` with --substeps; with --sweeps a `velocity_sweeps` line under
`[collisions]`); runs go two at a time, one thread each.
"""
import argparse
import concurrent.futures
import csv
import io
import pathlib
import re
import statistics
import subprocess
import tempfile


def seed_list(text):
    seeds = []
    for part in text.split(","):
        lo, _, hi = part.partition("-")
        seeds.extend(range(int(lo), int(hi or lo) + 1))
    return seeds


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("exe", help="the verletbox binary")
    ap.add_argument("scene", type=pathlib.Path)
    ap.add_argument("--seeds", default="1-8", help="e.g. 1-24 or 1,3,5 (default 1-8)")
    ap.add_argument("--seconds", type=float, default=30.0, help="simulated time (default 30)")
    ap.add_argument("--substeps", type=int, help="override the scene's substeps")
    ap.add_argument("--sweeps", type=int, help="set [collisions] velocity_sweeps")
    ap.add_argument("--bound", type=float, default=1e-6, help="J a circle to count seeds below")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()

    text = args.scene.read_text()
    if not re.search(r"^\s*seed\s*=", text, re.M):
        ap.error(f"{args.scene}: no 'seed = …' line to vary")
    fps = int(re.search(r"^\s*fps\s*=\s*(\d+)", text, re.M).group(1))
    if args.substeps:
        text, n = re.subn(r"^(\s*substeps\s*=\s*)\d+", rf"\g<1>{args.substeps}", text, flags=re.M)
        if n != 1:
            ap.error(f"{args.scene}: --substeps needs exactly one 'substeps = …' line")
    if args.sweeps:
        if re.search(r"^\s*velocity_sweeps\s*=", text, re.M):
            ap.error(f"{args.scene}: has a 'velocity_sweeps = …' line already")
        text, n = re.subn(r"^(\[collisions\][^\n]*\n)", rf"\g<1>velocity_sweeps = {args.sweeps}\n", text, flags=re.M)
        if n != 1:
            ap.error(f"{args.scene}: --sweeps needs exactly one '[collisions]' line")
    frames = round(args.seconds * fps)

    with tempfile.TemporaryDirectory() as tmp:

        def run(seed):
            path = pathlib.Path(tmp) / f"seed_{seed}.toml"
            path.write_text(re.sub(r"^(\s*seed\s*=\s*)\d+", rf"\g<1>{seed}", text, flags=re.M))
            out = subprocess.run([args.exe, "bench", str(path), "--frames", str(frames), "--threads", "1"],
                                 capture_output=True, text=True, check=True).stdout
            row = next(csv.DictReader(io.StringIO(out)))
            return float(row["kinetic_energy_last_s_mean"]) / int(row["particles"]), float(row["ms_per_frame"])

        seeds = seed_list(args.seeds)
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            results = list(pool.map(run, seeds))

    label = f"{args.scene}" + (f", {args.substeps} substeps" if args.substeps else "")
    label += f", {args.sweeps} velocity sweeps" if args.sweeps else ""
    print(f"{label}: {args.seconds:g} s, J a circle over the last second, {len(seeds)} seeds")
    for seed, (ke, ms) in zip(seeds, results):
        print(f"  seed {seed:3d}  {ke:.2e}  ({ms:.2f} ms/frame)")
    kes = [ke for ke, _ in results]
    below = sum(ke < args.bound for ke in kes)
    print(f"  median {statistics.median(kes):.2e}, {below} of {len(kes)} below {args.bound:g}")


if __name__ == "__main__":
    main()
