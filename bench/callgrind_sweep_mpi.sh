#!/usr/bin/env bash
# Instruction counts (callgrind) of the bundled sweep, 1 rank x 1 thread vs 2 ranks x 1 thread:
# the CPU work MPI adds (second study load, messages, rank 0's coordinating thread), independent of
# the load of a shared machine. Upper bound: valgrind slows the run ~50x while rank 0's coordinating
# thread and waiting ranks keep polling every 0.2 ms of wall time, so polling counts ~50x too often.
#   bench/callgrind_sweep_mpi.sh [THEO]
set -euo pipefail
cd "$(dirname "$0")/.."
theo=${1:-build/theo}
study=studies/sweeps/bundled_payload_pitch.toml
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
root=(); [ "$(id -u)" -eq 0 ] && root=(--allow-run-as-root)
total() { cat "$@" | awk '/^(summary|totals):/ { s += $2 } END { print s }'; }
valgrind --tool=callgrind --callgrind-out-file="$out/one.%p" "$theo" sweep "$study" -o "$out/one.h5" \
  --threads 1 >/dev/null 2>&1
mpirun -np 2 --oversubscribe "${root[@]}" valgrind --tool=callgrind --callgrind-out-file="$out/two.%p" \
  "$theo" sweep "$study" -o "$out/two.h5" --threads 1 >/dev/null 2>&1
one=$(total "$out"/one.*); two=$(total "$out"/two.*)
echo "instructions: 1 rank x 1 thread $one, 2 ranks x 1 thread $two (both ranks)"
awk -v a="$one" -v b="$two" 'BEGIN { printf "MPI adds %.2f%% instructions (upper bound, see the script)\n", 100 * (b / a - 1) }'
for f in "$out"/two.*; do
  echo "$(basename "$f"): $(total "$f") instructions, of which in libmpi/open-pal/pmix:" \
    "$(callgrind_annotate --inclusive=no "$f" 2>/dev/null | grep -E 'libmpi|libopen-pal|libpmix|mca_' | \
       awk '{ gsub(",", "", $1); s += $1 } END { print s + 0 }')"
done
h5diff -q "$out/one.h5" "$out/two.h5" /cases /cases >/dev/null && echo "/cases identical"
