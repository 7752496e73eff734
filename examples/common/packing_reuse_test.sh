#!/usr/bin/env bash
# A run given the packing file that another run built and saved (--packing) comes out as that run,
# byte for byte in each listed file: a scene's packing is built once and reused without changing
# its results (the building run goes on from the file as read back, not from its own copy).
#   packing_reuse_test.sh <executable> <work dir> <files compared, comma-separated> <scene options...>
set -euo pipefail
exe=$1 work=$2 compared=$3
shift 3
rm -rf "$work"
mkdir -p "$work"
"$exe" "$@" --out "$work/built" > "$work/built.log" 2>&1 || { tail -5 "$work/built.log"; echo "the run that builds the packing failed"; exit 1; }
[ -s "$work/built/packing.txt" ] || { echo "no packing.txt written"; exit 1; }
"$exe" "$@" --packing "$work/built/packing.txt" --out "$work/reused" > "$work/reused.log" 2>&1 ||
  { tail -5 "$work/reused.log"; echo "the run from the saved packing failed"; exit 1; }
for f in ${compared//,/ }; do
  cmp "$work/built/$f" "$work/reused/$f" || { echo "$f differs between the run that built the packing and the run that read it"; exit 1; }
done
echo "the run from the saved packing equals the run that built it ($compared identical)"
