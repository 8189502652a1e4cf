#!/usr/bin/env python3
"""Wall time of whole `orbit` processes (start, answer, exit), the figure behind the
"`orbit rotation` answers in under 10 ms" target. Prints the median and the 90th percentile of
N runs for each command. Usage: bench/cli_latency.py [path/to/orbit] [N]"""
import statistics
import subprocess
import sys
import time

orbit = sys.argv[1] if len(sys.argv) > 1 else "build/bin/orbit"
runs = int(sys.argv[2]) if len(sys.argv) > 2 else 200
commands = [
    ["rotation", "euler:XYZ:30,45,60", "--to", "euler:zyx"],
    ["rotation", "matrix:0,-1,0,1,0,0,0,0,1"],
    ["slerp", "quat:1,0,0,0", "axis-angle:0,1,0,90", "--t", "0.25"],
]
for args in commands:
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run([orbit, *args], check=True, stdout=subprocess.DEVNULL)
        times.append((time.perf_counter() - start) * 1e3)
    times.sort()
    p90 = times[int(0.9 * (len(times) - 1))]
    print(f"orbit {' '.join(args)}: median {statistics.median(times):.2f} ms, "
          f"p90 {p90:.2f} ms over {runs} runs")
