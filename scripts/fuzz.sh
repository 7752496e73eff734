#!/usr/bin/env bash
# Fuzz the three text readers (packing files, parameter files, pipe starts) with AFL++ for SECONDS each (default
# 60), from the seeds in tests/fuzz/corpus/<reader>/. Outside CI: needs the Debian package afl++.
# Afterwards the new inputs AFL++ kept (minimised with afl-cmin) join the corpus and any crashing
# input is copied to tests/fuzz/crashes/<reader>-*; test_io replays both in CI.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${SECONDS_PER_READER:-${1:-60}}
command -v afl-fuzz > /dev/null || apt-get install -y afl++
work=${FUZZ_WORK:-build/fuzz}
mkdir -p "$work"
flags="-std=c++20 -O2 -Iinclude -I/usr/include/eigen3"
for reader in packing parameters pipe_start; do
  # the GCC plugin (afl-g++-fast) of Debian 12's afl++ 4.04c refuses Debian's own g++ 12.2 ("incompatible
  # versions"); the classic assembler instrumentation (afl-g++) then does the job
  afl-g++-fast $flags -o "$work/fuzz_$reader" tests/fuzz/fuzz_$reader.cpp > /dev/null 2>&1 ||
    afl-g++ $flags -o "$work/fuzz_$reader" tests/fuzz/fuzz_$reader.cpp 2> "$work/$reader.build.log"
  rm -rf "$work/$reader"
  AFL_SKIP_CPUFREQ=1 AFL_NO_UI=1 AFL_I_DONT_CARE_ABOUT_MISSING_CRASHES=1 \
    timeout --preserve-status -s INT "$((seconds + 5))" \
    afl-fuzz -V "$seconds" -i tests/fuzz/corpus/$reader -o "$work/$reader" -- "$work/fuzz_$reader" > "$work/$reader.log" 2>&1 || true
  stats="$work/$reader/default/fuzzer_stats"
  grep -E '^(execs_done|execs_per_sec|corpus_count|saved_crashes|saved_hangs|bitmap_cvg) ' "$stats" | sed "s/^/$reader: /"
  rm -rf "$work/$reader.min"
  afl-cmin -i "$work/$reader/default/queue" -o "$work/$reader.min" -- "$work/fuzz_$reader" > /dev/null 2>&1 || true
  for f in "$work/$reader.min"/*; do
    [ -f "$f" ] || continue
    dest="tests/fuzz/corpus/$reader/$(sha1sum "$f" | cut -c1-12)"
    [ -e "$dest" ] || cp "$f" "$dest"  # named by content: AFL++ hard-links the seeds into its queue
  done
  for f in "$work/$reader/default/crashes"/id:*; do
    [ -f "$f" ] || continue
    dest="tests/fuzz/crashes/$reader-$(sha1sum "$f" | cut -c1-12)"
    [ -e "$dest" ] || cp "$f" "$dest"
  done
done
