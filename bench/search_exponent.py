#!/usr/bin/env python3
"""Fits the cost-versus-N exponent of each contact search from bench_contact_search's JSON:
   build/release/bench/bench_contact_search --benchmark_format=json > search.json
   python3 bench/search_exponent.py search.json
Prints, per search and size ratio, time per particle at each N and the slope of log(time) on log(N)."""
import json, math, sys, collections

runs = json.load(open(sys.argv[1]))["benchmarks"]
series = collections.defaultdict(list)
for r in runs:
    if r.get("run_type") == "aggregate":
        continue
    name, n, ratio = r["name"].split("/")[:3]
    t = r["real_time"] * {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[r["time_unit"]]
    series[(name, int(ratio))].append((int(n), t))
print("search, r_max/r_min, N: ns per particle ..., exponent of total time in N")
for (name, ratio), pts in sorted(series.items()):
    pts.sort()
    xs = [math.log(n) for n, _ in pts]
    ys = [math.log(t) for _, t in pts]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / max(1e-30, sum((x - mx) ** 2 for x in xs))
    per = "  ".join("%d: %.0f" % (n, t / n * 1e9) for n, t in pts)
    print("%-32s 1:%-3d %s  exponent %.2f" % (name, ratio, per, slope))
