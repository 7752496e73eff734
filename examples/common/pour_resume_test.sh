#!/usr/bin/env bash
# A run sent SIGINT while its packing is built exits with 130, writes the pour's checkpoint and no
# packing file; resumed from that checkpoint, it builds the packing of a run never interrupted (the
# packing files byte for byte) and ends at the same key line. Once per phase: the run is
# interrupted as soon as its log shows the phase's pattern.
#   pour_resume_test.sh <executable> <work dir> <patterns, '|'-separated> <scene options...>
set -euo pipefail
exe=$1 work=$2 patterns=$3
shift 3
rm -rf "$work"
mkdir -p "$work"
"$exe" "$@" --out "$work/whole" > "$work/whole.log" 2>&1 || { tail -5 "$work/whole.log"; echo "the uninterrupted run failed"; exit 1; }
[ ! -e "$work/whole/pour_checkpoint.bin" ] || { echo "the pour's checkpoint outlived the packing"; exit 1; }
key() { grep '^key:' "$1" | tr ' ' '\n' | grep -v '^wall_s='; }
IFS='|' read -r -a phases <<< "$patterns"
for k in "${!phases[@]}"; do
  pattern=${phases[$k]} out="$work/cut$k"
  "$exe" "$@" --out "$out" > "$out.log" 2>&1 &
  pid=$!
  for _ in $(seq 1 2400); do
    grep -q -- "$pattern" "$out.log" 2> /dev/null && break
    sleep 0.02
  done
  kill -INT "$pid"
  rc=0
  wait "$pid" || rc=$?
  [ "$rc" -eq 130 ] || { tail -3 "$out.log"; echo "exit code $rc after SIGINT at '$pattern', expected 130"; exit 1; }
  grep -q "while .*; wrote .*pour_checkpoint.bin" "$out.log" || { tail -3 "$out.log"; echo "no pour checkpoint after SIGINT at '$pattern'"; exit 1; }
  [ ! -e "$out/packing.txt" ] || { echo "a packing file left by a stopped pour"; exit 1; }
  "$exe" "$@" --resume "$out/pour_checkpoint.bin" --out "$out" > "$out.resumed.log" 2>&1 ||
    { tail -5 "$out.resumed.log"; echo "the run resumed after '$pattern' failed"; exit 1; }
  cmp "$work/whole/packing.txt" "$out/packing.txt" || { echo "resumed after '$pattern', the pour built another packing"; exit 1; }
  diff <(key "$work/whole.log") <(key "$out.resumed.log") || { echo "resumed after '$pattern', the run ended elsewhere"; exit 1; }
  echo "stopped at '$pattern' ($(grep -o 'stopped by signal 2 while [^;]*' "$out.log")), $(grep -o 'resumed the pour [^ ]* [^ ]* at t = [^ ]* s' "$out.resumed.log"): the uninterrupted packing"
done
