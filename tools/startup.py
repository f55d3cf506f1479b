#!/usr/bin/env python3
# Whole-process time of `verletbox diff A.png A.png` on a small pair (the 120 x 240 drop golden),
# and of --help and check: median of 20 runs each, interleaved.
import subprocess, sys, time, statistics
b = sys.argv[1]; root = sys.argv[2]
cmds = {'diff': [b, 'diff', root + '/tests/golden/drop.png', root + '/tests/golden/drop.png'],
        'help': [b, '--help'], 'check': [b, 'check', root + '/scenes/chain.toml']}
ts = {k: [] for k in cmds}
for i in range(20):
    for k, c in cmds.items():
        t = time.perf_counter(); subprocess.run(c, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        ts[k].append(time.perf_counter() - t)
for k in cmds: print(f"{k}: median {statistics.median(ts[k])*1000:.1f} ms over 20 runs")
