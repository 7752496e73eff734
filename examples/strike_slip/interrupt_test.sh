#!/usr/bin/env bash
# A run sent SIGINT while its packing is poured exits with 130, leaves no packing file and writes the
# pour's checkpoint; resumed from it, the pour ends in the packing of a run never interrupted (the
# packing files byte for byte) and the run at its key numbers. A run
# sent SIGINT in the coupled run writes its outputs and a checkpoint and exits with 130; resumed from the
# checkpoint, it ends in the same state, bit for bit, as a run never interrupted (the key line's
# strains at the full slip are compared as printed, to 6 significant digits, and the final pipe
# profile and the series, which hold the first run's rows and then the resumed run's, byte for
# byte). So does a run resumed from the checkpoint an uninterrupted run wrote on its own
# (--checkpoint-every).
#   interrupt_test.sh <strike_slip executable> <work dir>
set -euo pipefail
exe=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
# 2 cm of slip: the coupled run lasts about 6 s on a fast day here, so the first progress line
# (after 2 s) comes well before its end (1 cm ended 0.9 s after it, and a fixed second's wait
# after the line missed the run)
scene=(--width 0.2 --height 0.14 --grain-d 0.02 --slip 0.02)
# SIGINT while the packing is poured: a clean exit with 130, the pour's checkpoint, no packing file
"$exe" "${scene[@]}" --out "$work/pour" > "$work/pour.log" 2>&1 &
pid=$!
for _ in $(seq 1 2400); do
  grep -q "settling:" "$work/pour.log" 2> /dev/null && break
  sleep 0.05
done
kill -INT "$pid"
rc=0
wait "$pid" || rc=$?
[ "$rc" -eq 130 ] || { echo "exit code $rc after SIGINT during the pour, expected 130"; exit 1; }
grep -q "stopped by signal 2 while the packing was built; wrote" "$work/pour.log" || { echo "no word of the stop during the pour"; exit 1; }
[ -s "$work/pour/pour_checkpoint.bin" ] || { echo "no checkpoint of the stopped pour"; exit 1; }
[ ! -e "$work/pour/packing.txt" ] && [ ! -e "$work/pour/checkpoint.bin" ] || { echo "a packing or a run's checkpoint left by a stopped pour"; exit 1; }
echo "stopped during the pour: exit 130, $(grep -o 'wrote [^ ]*' "$work/pour.log")"
"$exe" "${scene[@]}" --checkpoint-every 0.1 --out "$work/whole" > "$work/whole.log" 2>&1
[ -s "$work/whole/checkpoint.bin" ] || { echo "no checkpoint written at the interval"; exit 1; }
[ ! -e "$work/whole/pour_checkpoint.bin" ] || { echo "the pour's checkpoint outlived the packing"; exit 1; }
strains() { grep '^key:' "$1" | tr ' ' '\n' | grep -E '^(ratio|tension|compression)='; }
# the stopped pour resumed into its own directory: the uninterrupted packing, and the run's key numbers
"$exe" "${scene[@]}" --resume "$work/pour/pour_checkpoint.bin" --out "$work/pour" > "$work/pour_resumed.log" 2>&1
grep "^resumed the pour from" "$work/pour_resumed.log"
cmp "$work/whole/packing.txt" "$work/pour/packing.txt" || { echo "the resumed pour built another packing"; exit 1; }
diff <(strains "$work/whole.log") <(strains "$work/pour_resumed.log") || { echo "the run after the resumed pour ended elsewhere"; exit 1; }
[ ! -e "$work/pour/pour_checkpoint.bin" ] || { echo "the pour's checkpoint outlived the packing"; exit 1; }
echo "the resumed pour built the uninterrupted packing"
# built as the uninterrupted run was (a packing read back from its file renumbers the grains and
# sums their contacts in another order: the same run to 10 digits, not to the bit)
"$exe" "${scene[@]}" --out "$work/first" > "$work/first.log" 2>&1 &
pid=$!
# wait for the coupled run's progress line, then interrupt it part way
for _ in $(seq 1 2400); do  # the packing is built first
  grep -q "elapsed" "$work/first.log" 2> /dev/null && break  # the coupled run's progress line
  sleep 0.05
done
kill -INT "$pid" 2> /dev/null || { echo "the run ended before its first progress line could be answered: make the scene longer"; exit 1; }
rc=0
wait "$pid" || rc=$?
tail -2 "$work/first.log"
[ "$rc" -eq 130 ] || { echo "exit code $rc after SIGINT, expected 130"; exit 1; }
[ -s "$work/first/checkpoint.bin" ] || { echo "no checkpoint written"; exit 1; }
[ ! -e "$work/first/checkpoint.bin.tmp" ] || { echo "a half-written checkpoint was left"; exit 1; }
# the series written so far is whole: a header and complete rows of six columns
awk -F, 'NR > 1 && NF != 6 { bad = 1 } END { exit bad }' "$work/first/strike_slip.csv" || { echo "a broken row in the series"; exit 1; }
"$exe" "${scene[@]}" --packing "$work/whole/packing.txt" --resume "$work/first/checkpoint.bin" --out "$work/resumed" > "$work/resumed.log" 2>&1
grep "^resumed from" "$work/resumed.log"
diff <(strains "$work/whole.log") <(strains "$work/resumed.log") || { echo "the resumed run ended elsewhere"; exit 1; }
cmp "$work/whole/profile.csv" "$work/resumed/profile.csv" || { echo "the final pipe profiles differ"; exit 1; }
for f in strike_slip.csv node_force_displacement.csv; do  # the series: the first run's rows, then the resumed run's
  cmp "$work/whole/$f" "$work/resumed/$f" || { echo "the resumed run's $f differs from the uninterrupted run's"; exit 1; }
done
"$exe" "${scene[@]}" --packing "$work/whole/packing.txt" --resume "$work/whole/checkpoint.bin" --out "$work/resumed2" > "$work/resumed2.log" 2>&1
grep "^resumed from" "$work/resumed2.log"
cmp "$work/whole/profile.csv" "$work/resumed2/profile.csv" || { echo "resumed from the periodic checkpoint, the profile differs"; exit 1; }
echo "interrupted at $(grep -o 'step [0-9]*, t = [0-9.e-]* s' "$work/first.log" | tail -1), resumed to the uninterrupted end state"
