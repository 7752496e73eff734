#!/usr/bin/env bash
# A run that wrote checkpoints at an interval, resumed from its last one, ends in the same state bit
# for bit: the given output file of the resumed run equals the uninterrupted run's byte for byte.
# The checkpoint falls after the switches the example's observer throws once (friction on, bonds
# made), which the resumed run must throw again itself.
#   resume_test.sh <executable> <work dir> <checkpoint file name> <file compared> <scene options...>
set -euo pipefail
exe=$1 work=$2 checkpoint=$3 compared=$4
shift 4
rm -rf "$work"
mkdir -p "$work"
"$exe" "$@" --out "$work/whole" > "$work/whole.log" 2>&1 || { tail -5 "$work/whole.log"; echo "the uninterrupted run failed"; exit 1; }
[ -s "$work/whole/$checkpoint" ] || { echo "no checkpoint written at the interval"; exit 1; }
packing=()
[ -f "$work/whole/packing.txt" ] && packing=(--packing "$work/whole/packing.txt")
"$exe" "$@" "${packing[@]}" --resume "$work/whole/$checkpoint" --out "$work/resumed" > "$work/resumed.log" 2>&1 ||
  { tail -5 "$work/resumed.log"; echo "the resumed run failed"; exit 1; }
grep "^resumed from" "$work/resumed.log"
cmp "$work/whole/$compared" "$work/resumed/$compared" || { echo "the resumed run ended elsewhere ($compared differs)"; exit 1; }
echo "resumed to the uninterrupted end state ($compared identical)"
