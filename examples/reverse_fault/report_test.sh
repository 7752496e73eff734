#!/usr/bin/env bash
# The full scale's way of working, at a tiny size: each dip runs as a process of its own into one
# --out (the second on the first's packing file), then --report reads their profiles back. Its
# table must equal, row for row, the rows each run printed of its own dip, and its --check (45 deg
# at least 10 % more compressive than 61 deg, on the foot wall) must pass.
#   report_test.sh <reverse_fault executable> <work dir> <scene options...>
set -euo pipefail
exe=$1 work=$2
shift 2
rm -rf "$work"
mkdir -p "$work"
"$exe" "$@" --dip 61 --out "$work" > "$work/dip61.log" 2>&1 || { tail -5 "$work/dip61.log"; echo "the dip 61 run failed"; exit 1; }
"$exe" "$@" --dip 45 --packing "$work/packing.txt" --out "$work" > "$work/dip45.log" 2>&1 ||
  { tail -5 "$work/dip45.log"; echo "the dip 45 run failed"; exit 1; }
"$exe" "$@" --dip both --report --check --out "$work" > "$work/report.log" 2>&1 || { cat "$work/report.log"; echo "the report failed"; exit 1; }
cat "$work/report.log"
for dip in 61 45; do
  ran=$(grep -E "^$dip +[0-9.]+ " "$work/dip$dip.log") || { echo "the dip $dip run printed no key numbers"; exit 1; }
  reported=$(grep -E "^$dip +[0-9.]+ " "$work/report.log") || { echo "the report printed no key numbers for dip $dip"; exit 1; }
  [ "$ran" = "$reported" ] || { printf 'dip %s: the run printed\n%s\nthe report\n%s\n' "$dip" "$ran" "$reported"; exit 1; }
done
if command -v gnuplot > /dev/null; then [ -s "$work/reverse_fault.png" ] || { echo "the report wrote no plot"; exit 1; }; fi
echo "the report of two separate runs equals their own key numbers"
