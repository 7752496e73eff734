#!/usr/bin/env bash
# A coupled scene's key numbers against the grain diameter, with the finest grains as the reference:
# paper 001's strike-slip scene in the box of its ctest (0.8 x 0.2 x 0.14 m, 2 cm of slip), each
# diameter with its own packings (built by the runs), everything else at its default (0.2 of the
# stable step, the automatic subcycling). One packing's scatter (2-6 % in the peak strains) is as
# large as a step in grain size, so each diameter runs an ensemble of packings (SEEDS, the random
# cloud's seeds) and the ensemble means are compared, each with its standard error. Writes <out>/diameter_sweep.csv (one
# row per diameter), <out>/runs.txt (one line per run) and a PNG of the means' difference from the
# finest against the wall time per run (packing included); docs/accuracy.md shows it.
# Not part of CI (about 7 minutes per seed on one core; the box height 0.14 m needs d < 2.25 cm to
# bury the pipe).
#   SEEDS="1 2 3" bash bench/diameter_sweep.sh [build dir, default build/release] [out dir, default out/diameter_sweep]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
out=${2:-out/diameter_sweep}
exe="$build/examples/strike_slip/strike_slip"
[ -x "$exe" ] || { echo "build $exe first (cmake --build $build --target strike_slip)"; exit 2; }
mkdir -p "$out"
scene=(--width 0.2 --height 0.14 --slip 0.02)
if [ -z "${REUSE_RUNS:-}" ]; then  # REUSE_RUNS=1: only tabulate and plot an earlier sweep's runs.txt
  for seed in ${SEEDS:-7}; do
    for d in 0.02 0.0175 0.015 0.0125; do
      run="d_${d}_seed_$seed"
      "$exe" "${scene[@]}" --grain-d "$d" --seed "$seed" --out "$out/$run" > "$out/$run.log" 2>&1
      grains=$(grep -m1 ' grains, dt' "$out/$run.log" | cut -d' ' -f1)
      echo "$run grain_d=$d seed=$seed grains=$grains $(grep '^key:' "$out/$run.log" | cut -d' ' -f2-)"
    done
  done | tee "$out/runs.txt"
fi
python3 - "$out" <<'PY'
import sys
sys.path.insert(0, "bench")
from ensemble import write_ensembles
out = sys.argv[1]
runs = []
for line in open(out + "/runs.txt"):
    label, *fields = line.split()
    runs.append({k: float(v) for k, v in (f.split("=") for f in fields)})
write_ensembles(runs, "grain_d", ("ratio", "tension", "compression", "force_slope"), out + "/diameter_sweep.csv",
                lambda r: {"grain_d_m": f"{r['grain_d']}", "runs": f"{r['runs']}", "grains": f"{r['grains']:.0f}",
                           "dt_s": f"{r['dt_s']:.4g}", "wall_s_per_run": f"{r['wall_s']:.1f}"},
                lambda r: f"d {1000*r['grain_d']:5.1f} mm  {r['runs']} runs  {r['grains']:6.0f} grains  {r['wall_s']:5.0f} s/run")
PY
cat > "$out/diameter_sweep.gp" <<'GP'
set terminal pngcairo size 800,560
set output 'diameter_sweep.png'
set datafile separator ','
set logscale xy
set format y '10^{%L}'
set grid
set key bottom left
set xlabel 'wall time per run, packing included [s]'
set ylabel '|ensemble mean - finest mean| / finest mean'
set title 'strike-slip scene: key numbers against grain diameter (bars: standard error; labels: d in mm)'
# columns: 5 wall per run; ratio 6-9, tension 10-13, compression 14-17 (value, se, difference, its se)
plot 'diameter_sweep.csv' every ::1 using 5:(abs($8) > 0 ? abs($8) : 1/0):9 with yerrorlines pt 7 title 'tension / compression', \
     '' every ::1 using 5:(abs($12) > 0 ? abs($12) : 1/0):13 with yerrorlines pt 5 title 'peak tension', \
     '' every ::1 using 5:(abs($16) > 0 ? abs($16) : 1/0):17 with yerrorlines pt 9 title 'peak compression', \
     '' every ::1 using 5:(abs($8) > 0 ? abs($8) : 1/0):(sprintf('%.1f', 1000*$1)) with labels offset 1.5,0.5 notitle
GP
(cd "$out" && gnuplot diameter_sweep.gp) || echo "(gnuplot missing: $out/diameter_sweep.gp left for later)"
