#!/usr/bin/env bash
# Paper 004's pull-out (examples/axial_pullout) at its default size: the key numbers (peak F'_A, the
# displacement at the peak, the post-peak F'_A) against
#   1. the DEM step, on one packing (the pipe is stepped every DEM step at this size: the automatic
#      subcycling ratio is 1); the finest step, 0.05 of the stable limit, is the reference;
#   2. the grain size, each size an ensemble of packings (SEEDS) whose means are compared with the
#      finest size's, each with its standard error.
# PHASES="step size" (the default) runs both; they are independent, so two calls with one phase
# each can share an out dir and run side by side. Writes <out>/step.csv, <out>/grain_size.csv, the
# runs' key lines (<out>/runs_step.txt, <out>/runs_size.txt) and a PNG of each (difference from the
# reference against wall time per run); docs/accuracy.md shows them. Not part of CI (about 35
# minutes on one core, both phases, at the old 1.4 m default; about 80 at the 2.5 m one).
#   SEEDS="4 1 2" bash bench/pullout_accuracy.sh [build dir, default build/release] [out dir, default out/pullout_accuracy]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
out=${2:-out/pullout_accuracy}
exe="$build/examples/axial_pullout/axial_pullout"
[ -x "$exe" ] || { echo "build $exe first (cmake --build $build --target axial_pullout)"; exit 2; }
mkdir -p "$out"
key() { echo "$1 $2 $(grep '^key:' "$out/$1.log" | cut -d' ' -f2-)"; }
phases=" ${PHASES:-step size} "
if [ -z "${REUSE_RUNS:-}" ]; then  # REUSE_RUNS=1: only tabulate and plot earlier runs
  if [[ $phases == *" step "* ]]; then
    # the packing is built once; every run of the series pulls on the saved file (a run that builds
    # its packing starts from velocities and contacts the file does not keep)
    "$exe" --out "$out/step_packing" > "$out/step_packing.log" 2>&1
    for f in 0.2 0.1 0.05; do
      run="step_dt_$f"
      "$exe" --packing "$out/step_packing/packing.txt" --dt-fraction "$f" --out "$out/$run" > "$out/$run.log" 2>&1
      key "$run" "series=step dt_fraction=$f"
    done | tee "$out/runs_step.txt"
  fi
  if [[ $phases == *" size "* ]]; then
    # grain sizes d_min-d_max in the default's ratio 3:5 (30-50 mm), each built from its own cloud
    for seed in ${SEEDS:-4 1 2}; do
      for d in 0.03 0.025; do
        run="d_${d}_seed_$seed"
        "$exe" --d-min "$d" --d-max "$(python3 -c "print(round($d * 5 / 3, 6))")" --seed "$seed" --out "$out/$run" > "$out/$run.log" 2>&1
        key "$run" "series=grain_size d_min=$d seed=$seed dt_fraction=0.2"
      done
    done | tee "$out/runs_size.txt"
  fi
fi
python3 - "$out" <<'PY'
import os, sys
sys.path.insert(0, "bench")
from ensemble import write_ensembles
out = sys.argv[1]
runs = []
lines = [l for name in ("runs_step.txt", "runs_size.txt") if os.path.exists(f"{out}/{name}") for l in open(f"{out}/{name}")]
for line in lines:
    label, *fields = line.split()
    r = {k: v for k, v in (f.split("=") for f in fields)}
    r = {k: (v if k == "series" else float(v)) for k, v in r.items()}
    r["label"] = label
    runs.append(r)
keys = ("peak", "peak_at_m", "post_peak")
steps = [r for r in runs if r["series"] == "step"]
ref = min(steps, key=lambda r: r["dt_fraction"]) if steps else None
with open(out + "/step.csv", "w") as f:
    f.write("run,dt_s,beam_every,wall_s," + ",".join(f"{k},{k}_difference" for k in keys) + "\n")
    for r in steps:
        diffs = [r[k] / ref[k] - 1 for k in keys]
        f.write(f"{r['label']},{r['dt_s']},{int(r['beam_every'])},{r['wall_s']}," + ",".join(f"{r[k]},{d}" for k, d in zip(keys, diffs)) + "\n")
        print(f"{r['label']:14s} dt {r['dt_s']:.3g} s  every {int(r['beam_every']):4d}  " +
              "  ".join(f"{k} {r[k]:.4g} ({100*d:+.2f} %)" for k, d in zip(keys, diffs)) + f"  {r['wall_s']:.0f} s")
write_ensembles([r for r in runs if r["series"] == "grain_size"], "d_min", keys, out + "/grain_size.csv",
                lambda r: {"d_min_m": f"{r['d_min']}", "runs": f"{r['runs']}", "grains": f"{r['grains']:.0f}",
                           "wall_s_per_run": f"{r['wall_s']:.1f}"},
                lambda r: f"d {1000*r['d_min']:4.0f}-{1000*r['d_min']*5/3:4.0f} mm  {r['runs']} runs  {r['grains']:6.0f} grains  {r['wall_s']:5.0f} s/run")
PY
cat > "$out/pullout_accuracy.gp" <<'GP'
set terminal pngcairo size 1200,520
set output 'pullout_accuracy.png'
set datafile separator ','
set multiplot layout 1,2
set logscale xy
set format y '10^{%L}'
set grid
set key bottom left
set xlabel 'wall time per run [s]'
set ylabel '|difference| from the reference'
set title 'pull-out: the DEM step on one packing (labels: dt in s)'
plot 'step.csv' every ::1 using 4:(abs($6) > 0 ? abs($6) : 1/0) with linespoints pt 7 title "peak F'_A", \
     '' every ::1 using 4:(abs($8) > 0 ? abs($8) : 1/0) with linespoints pt 5 title 'displacement at the peak', \
     '' every ::1 using 4:(abs($10) > 0 ? abs($10) : 1/0) with linespoints pt 9 title "post-peak F'_A", \
     '' every ::1 using 4:(abs($6) > 0 ? abs($6) : 1/0):(sprintf('%.2g', $2)) with labels offset 1.5,0.5 notitle
set title 'pull-out: grain size, ensemble means (bars: standard error; labels: d_{min} in mm)'
plot 'grain_size.csv' every ::1 using 4:(abs($7) > 0 ? abs($7) : 1/0):8 with yerrorlines pt 7 title "peak F'_A", \
     '' every ::1 using 4:(abs($11) > 0 ? abs($11) : 1/0):12 with yerrorlines pt 5 title 'displacement at the peak', \
     '' every ::1 using 4:(abs($15) > 0 ? abs($15) : 1/0):16 with yerrorlines pt 9 title "post-peak F'_A", \
     '' every ::1 using 4:(abs($7) > 0 ? abs($7) : 1/0):(sprintf('%.0f', 1000*$1)) with labels offset 1.5,0.5 notitle
unset multiplot
GP
(cd "$out" && gnuplot pullout_accuracy.gp) || echo "(gnuplot missing: $out/pullout_accuracy.gp left for later)"
