#!/usr/bin/env bash
# A run that wrote checkpoints at an interval, resumed from its last one, ends in the same state bit
# for bit and writes the same outputs: each listed file of the resumed run equals the uninterrupted
# run's byte for byte, both for a resumed run given a new output directory and for one resumed into
# (a copy of) the first run's directory, where its frames must number on from the first run's.
# The checkpoint falls after the switches the example's observer throws once (friction on, bonds
# made), which the resumed run must throw again itself or carry in the checkpoint.
#   resume_test.sh <executable> <work dir> <checkpoint file name> <files compared, comma-separated> <scene options...>
set -euo pipefail
exe=$1 work=$2 checkpoint=$3 compared=$4
shift 4
rm -rf "$work"
mkdir -p "$work"
"$exe" "$@" --out "$work/whole" > "$work/whole.log" 2>&1 || { tail -5 "$work/whole.log"; echo "the uninterrupted run failed"; exit 1; }
[ -s "$work/whole/$checkpoint" ] || { echo "no checkpoint written at the interval"; exit 1; }
packing=()
[ -f "$work/whole/packing.txt" ] && packing=(--packing "$work/whole/packing.txt")
cp "$work/whole/$checkpoint" "$work/last_checkpoint.bin"
cp -r "$work/whole" "$work/same"
for out in resumed same; do
  "$exe" "$@" "${packing[@]}" --resume "$work/last_checkpoint.bin" --out "$work/$out" > "$work/$out.log" 2>&1 ||
    { tail -5 "$work/$out.log"; echo "the run resumed into $out failed"; exit 1; }
  grep "^resumed from" "$work/$out.log"
  for f in ${compared//,/ }; do
    [ "$out" = same ] || [ "${f##*.}" != pvd ] || continue  # a new directory lists only its own frames
    cmp "$work/whole/$f" "$work/$out/$f" || { echo "resumed into $out, $f differs from the uninterrupted run's"; exit 1; }
  done
done
echo "resumed to the uninterrupted end state and outputs ($compared identical)"
