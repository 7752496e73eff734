#!/usr/bin/env bash
# A coupled scene's key numbers against the grain diameter, with the finest grains as the reference,
# each diameter with its own packings (built by the runs), everything else at the example's default
# (0.2 of the stable step, the automatic subcycling). One packing's scatter is as large as a step in
# grain size, so each diameter runs an ensemble of packings (SEEDS) and the ensemble means are
# compared, each with its standard error. EXAMPLE chooses the scene:
# - strike_slip (default): paper 001's scene in the box of its ctest (0.8 x 0.2 x 0.14 m, 2 cm of
#   slip), d 20-12.5 mm; key numbers the strain ratio, the peak strains, the force-slip slope
#   (about 7 minutes per seed on one core; the box height 0.14 m needs d < 2.25 cm to bury the pipe);
# - fault_types: the demo, paper 002's reverse fault at scale 0.2 (2.8 x 0.5 x 1 m, 0.15 m of
#   offset, burial 0.6 m), d 40-25 mm; key numbers the peak moment on each side and the axial force
#   (about 17 minutes per seed on one core). A shorter pipe would not do: at scale 0.1 the moments
#   are those of a fixed-ended beam whose end is offset (6 EI delta / L^2), whatever the grains.
# Writes <out>/diameter_sweep.csv (one row per diameter), <out>/runs.txt (one line per run) and a PNG
# of the means' difference from the finest against the wall time per run (packing included);
# docs/accuracy.md shows them. Not part of CI.
# DIAMETERS replaces the sizes, EXTRA_ARGS adds options to every run (strike_slip --scale-springs:
# the springs scaled with the grain size, the same soil continuum at every size).
#   SEEDS="1 2 3" [EXAMPLE=fault_types] [DIAMETERS="..."] [EXTRA_ARGS="..."] bash bench/diameter_sweep.sh [build dir, default build/release] [out dir, default out/diameter_sweep]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
out=${2:-out/diameter_sweep}
example=${EXAMPLE:-strike_slip}
case "$example" in
  strike_slip)
    scene=(--width 0.2 --height 0.14 --slip 0.02)
    diameters="0.02 0.0175 0.015 0.0125"
    keys='("ratio", "tension", "compression", "force_slope")'
    titles=("strike-slip scene" "tension / compression" "peak tension" "peak compression") ;;
  fault_types)
    scene=(--vtk-every 10)
    diameters="0.04 0.035 0.03 0.025"
    keys='("moment_foot", "moment_hanging", "axial")'
    titles=("reverse-fault scene" "peak moment, foot wall" "peak moment, hanging wall" "axial force") ;;
  *) echo "EXAMPLE: strike_slip or fault_types"; exit 2 ;;
esac
diameters=${DIAMETERS:-$diameters}  # DIAMETERS="0.02 0.01": other sizes
read -r -a extra <<< "${EXTRA_ARGS:-}"   # EXTRA_ARGS="--scale-springs": more options for every run
scene+=("${extra[@]}")
exe="$build/examples/$example/$example"
[ -x "$exe" ] || { echo "build $exe first (cmake --build $build --target $example)"; exit 2; }
mkdir -p "$out"
if [ -z "${REUSE_RUNS:-}" ]; then  # REUSE_RUNS=1: only tabulate and plot an earlier sweep's runs.txt
  for seed in ${SEEDS:-7}; do
    for d in $diameters; do
      run="d_${d}_seed_$seed"
      "$exe" "${scene[@]}" --grain-d "$d" --seed "$seed" --out "$out/$run" > "$out/$run.log" 2>&1
      key=$(grep '^key:' "$out/$run.log" | cut -d' ' -f2-)
      case "$key" in *grains=*) grains="" ;; *) grains="grains=$(grep -m1 ' grains, dt' "$out/$run.log" | cut -d' ' -f1)" ;; esac
      echo "$run grain_d=$d seed=$seed $grains $key"
    done
  done | tee "$out/runs.txt"
fi
python3 - "$out" "$keys" <<'PY'
import ast, sys
sys.path.insert(0, "bench")
from ensemble import write_ensembles
out = sys.argv[1]
runs = []
for line in open(out + "/runs.txt"):
    label, *fields = line.split()
    runs.append({k: float(v) for k, v in (f.split("=") for f in fields)})
write_ensembles(runs, "grain_d", ast.literal_eval(sys.argv[2]), out + "/diameter_sweep.csv",
                lambda r: {"grain_d_m": f"{r['grain_d']}", "runs": f"{r['runs']}", "grains": f"{r['grains']:.0f}",
                           "dt_s": f"{r['dt_s']:.4g}", "wall_s_per_run": f"{r['wall_s']:.1f}"},
                lambda r: f"d {1000*r['grain_d']:5.1f} mm  {r['runs']} runs  {r['grains']:6.0f} grains  {r['wall_s']:5.0f} s/run")
PY
cat > "$out/diameter_sweep.gp" <<GP
set terminal pngcairo size 800,560
set output 'diameter_sweep.png'
set datafile separator ','
set logscale xy
set format y '10^{%L}'
set grid
set key bottom left
set xlabel 'wall time per run, packing included [s]'
set ylabel '|ensemble mean - finest mean| / finest mean'
set title '${titles[0]}${EXTRA_ARGS:+ (${EXTRA_ARGS})}: key numbers against grain diameter'
set key title 'bars: standard error; labels: d in mm'
# columns: 5 wall per run; the first three keys 6-9, 10-13, 14-17 (value, se, difference, its se)
plot 'diameter_sweep.csv' every ::1 using 5:(abs(\$8) > 0 ? abs(\$8) : 1/0):9 with yerrorlines pt 7 title '${titles[1]}', \\
     '' every ::1 using 5:(abs(\$12) > 0 ? abs(\$12) : 1/0):13 with yerrorlines pt 5 title '${titles[2]}', \\
     '' every ::1 using 5:(abs(\$16) > 0 ? abs(\$16) : 1/0):17 with yerrorlines pt 9 title '${titles[3]}', \\
     '' every ::1 using 5:(abs(\$8) > 0 ? abs(\$8) : 1/0):(sprintf('%.1f', 1000*\$1)) with labels offset 1.5,0.5 notitle
GP
(cd "$out" && gnuplot diameter_sweep.gp) || echo "(gnuplot missing: $out/diameter_sweep.gp left for later)"
