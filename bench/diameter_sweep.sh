#!/usr/bin/env bash
# A coupled scene's key numbers against the grain diameter, with the finest grains as the reference:
# paper 001's strike-slip scene in the box of its ctest (0.8 x 0.2 x 0.14 m, 2 cm of slip), each
# diameter with its own packing (built by the run), everything else at its default (0.2 of the
# stable step, the automatic subcycling). Writes <out>/diameter_sweep.csv and a PNG of the
# difference from the finest run against wall time (packing included); docs/accuracy.md shows it.
# Not part of CI (about 15 minutes on 2 cores; the box height 0.14 m needs d < 2.25 cm to bury the pipe).
#   bash bench/diameter_sweep.sh [build dir, default build/release] [out dir, default out/diameter_sweep]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
out=${2:-out/diameter_sweep}
exe="$build/examples/strike_slip/strike_slip"
[ -x "$exe" ] || { echo "build $exe first (cmake --build $build --target strike_slip)"; exit 2; }
mkdir -p "$out"
scene=(--width 0.2 --height 0.14 --slip 0.02)
if [ -z "${REUSE_RUNS:-}" ]; then  # REUSE_RUNS=1: only tabulate and plot an earlier sweep's runs.txt
  for d in 0.02 0.0175 0.015 0.0125; do
    "$exe" "${scene[@]}" --grain-d "$d" --out "$out/run_$d" > "$out/d_$d.log" 2>&1
    grains=$(grep -m1 ' grains, dt' "$out/d_$d.log" | cut -d' ' -f1)
    echo "d_$d grain_d=$d grains=$grains $(grep '^key:' "$out/d_$d.log" | cut -d' ' -f2-)"
  done | tee "$out/runs.txt"
fi
python3 - "$out" <<'PY'
import sys
out = sys.argv[1]
rows = []
for line in open(out + "/runs.txt"):
    label, *fields = line.split()
    rows.append((label, {k: float(v) for k, v in (f.split("=") for f in fields)}))
ref = min(rows, key=lambda r: r[1]["grain_d"])[1]
with open(out + "/diameter_sweep.csv", "w") as f:
    f.write("run,grain_d_m,grains,dt_s,beam_every,ratio,tension,compression,force_slope,wall_s,ratio_error,tension_error,"
            "compression_error,force_slope_error\n")
    for label, d in rows:
        e = [abs(d[k] / ref[k] - 1) for k in ("ratio", "tension", "compression", "force_slope")]
        f.write(f"{label},{d['grain_d']},{int(d['grains'])},{d['dt_s']},{int(d['beam_every'])},{d['ratio']},{d['tension']},"
                f"{d['compression']},{d['force_slope']},{d['wall_s']},{e[0]},{e[1]},{e[2]},{e[3]}\n")
        print(f"d {1000*d['grain_d']:5.1f} mm  {int(d['grains']):6d} grains  dt {d['dt_s']:.3g} s  ratio {d['ratio']:.4f} ({100*e[0]:.1f} %)"
              f"  tension {d['tension']:.4e} ({100*e[1]:.1f} %)  compression {d['compression']:.4e} ({100*e[2]:.1f} %)"
              f"  force slope {d['force_slope']:.2f} N/m ({100*e[3]:.1f} %)  {d['wall_s']:.0f} s")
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
set ylabel 'relative difference from the finest grains'
set title 'strike-slip scene: key numbers against grain diameter (labels: d in mm)'
plot 'diameter_sweep.csv' every ::1 using 10:($11 > 0 ? $11 : 1/0) with linespoints pt 7 title 'tension / compression', \
     '' every ::1 using 10:($12 > 0 ? $12 : 1/0) with linespoints pt 5 title 'peak tension', \
     '' every ::1 using 10:($13 > 0 ? $13 : 1/0) with linespoints pt 9 title 'peak compression', \
     '' every ::1 using 10:($11 > 0 ? $11 : 1/0):(sprintf('%.1f', 1000*$2)) with labels offset 1.5,0.5 notitle
GP
(cd "$out" && gnuplot diameter_sweep.gp) || echo "(gnuplot missing: $out/diameter_sweep.gp left for later)"
