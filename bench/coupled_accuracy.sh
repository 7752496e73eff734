#!/usr/bin/env bash
# A coupled scene's key numbers against its two resolutions, with the finest run as the reference:
# paper 001's strike-slip scene at the size of its ctest (3,379 grains, 2 cm of slip, one packing
# reused by every run), swept over the pipe's subcycling ratio (DEM steps per Newmark step) and the
# DEM step (as a fraction of the stable limit). Writes <out>/coupled_accuracy.csv and a PNG of the
# error against wall time; docs/accuracy.md shows it. Not part of CI (about 10 minutes on 2 cores).
#   bash bench/coupled_accuracy.sh [build dir, default build/release] [out dir, default out/coupled_accuracy]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
out=${2:-out/coupled_accuracy}
exe="$build/examples/strike_slip/strike_slip"
[ -x "$exe" ] || { echo "build $exe first (cmake --build $build --target strike_slip)"; exit 2; }
mkdir -p "$out"
scene=(--width 0.2 --height 0.14 --grain-d 0.02 --slip 0.02)
run() {  # run <label> <options...>: prints label and the key line's fields
  local label=$1; shift
  "$exe" "${scene[@]}" --packing "$out/packing/packing.txt" --out "$out/run_$label" "$@" > "$out/$label.log" 2>&1
  echo "$label $(grep '^key:' "$out/$label.log" | cut -d' ' -f2-)"
}
if [ -z "${REUSE_RUNS:-}" ]; then  # REUSE_RUNS=1: only tabulate and plot an earlier sweep's runs.txt
  "$exe" "${scene[@]}" --slip 1e-4 --out "$out/packing" > "$out/packing.log" 2>&1  # builds and saves the packing
  {
    for every in 0 100 30 10 3 1; do run "every_$every" --beam-every "$every"; done
    for fraction in 0.2 0.1 0.05; do run "dt_$fraction" --dt-fraction "$fraction" --beam-every 1; done
  } | tee "$out/runs.txt"
fi
# the finest run (smallest step, pipe every step) is the reference
python3 - "$out" <<'PY'
import sys, re
out = sys.argv[1]
rows = []
for line in open(out + "/runs.txt"):
    label, *fields = line.split()
    d = dict(f.split("=") for f in fields)
    rows.append((label, {k: float(v) for k, v in d.items()}))
ref = min(rows, key=lambda r: (r[1]["dt_s"], r[1]["beam_every"]))[1]
with open(out + "/coupled_accuracy.csv", "w") as f:
    f.write("run,dt_s,beam_every,ratio,tension,compression,force_slope,wall_s,ratio_error,tension_error,compression_error,"
            "force_slope_error\n")
    for label, d in rows:
        e = [abs(d[k] / ref[k] - 1) for k in ("ratio", "tension", "compression", "force_slope")]
        f.write(f"{label},{d['dt_s']},{int(d['beam_every'])},{d['ratio']},{d['tension']},{d['compression']},{d['force_slope']},"
                f"{d['wall_s']},{e[0]},{e[1]},{e[2]},{e[3]}\n")
        print(f"{label:10s} dt {d['dt_s']:.3g} s  pipe every {int(d['beam_every']):4d}  ratio {d['ratio']:.4f} "
              f"({100*e[0]:.3f} %)  tension {d['tension']:.4e} ({100*e[1]:.3f} %)  compression {d['compression']:.4e} "
              f"({100*e[2]:.3f} %)  force slope {d['force_slope']:.2f} N/m ({100*e[3]:.1f} %)  {d['wall_s']:.0f} s")
PY
cat > "$out/coupled_accuracy.gp" <<'GP'
set terminal pngcairo size 800,560
set output 'coupled_accuracy.png'
set datafile separator ','
set logscale xy
set format y '10^{%L}'
set grid
set key top right
set xlabel 'wall time per run [s]'
set ylabel 'relative difference from the finest run'
set title 'strike-slip scene (3,379 grains): key numbers against subcycling and step'
plot 'coupled_accuracy.csv' every ::1 using 8:($9 > 0 ? $9 : 1/0) with points pt 7 title 'tension / compression', \
     '' every ::1 using 8:($10 > 0 ? $10 : 1/0) with points pt 5 title 'peak tension', \
     '' every ::1 using 8:($11 > 0 ? $11 : 1/0) with points pt 9 title 'peak compression', \
     '' every ::1 using 8:($12 > 0 ? $12 : 1/0) with points pt 11 title 'force-slip slope'
GP
(cd "$out" && command -v gnuplot > /dev/null && gnuplot coupled_accuracy.gp) || true
echo "wrote $out/coupled_accuracy.csv"
