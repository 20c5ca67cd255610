#!/usr/bin/env bash
# Instruction counts (callgrind) of the bundled sweep, 1 rank x 1 thread vs 2 ranks x 1 thread, and
# the share spent in the MPI libraries (libmpi, open-pal, pmix, mca components): the CPU work MPI
# adds, independent of the load of a shared machine. An upper bound: valgrind slows the run ~50x
# while rank 0's coordinating thread and waiting ranks keep polling every 0.2 ms of wall time. The
# totals are not comparable as they stand: time-driven work also grows ~50x (the one-process writer
# re-encodes its partial chunk at every 1 s flush; MPI ranks write whole chunks only).
#   bench/callgrind_sweep_mpi.sh [THEO]
set -euo pipefail
source "$(dirname "$0")/lib.sh"
theo=${1:-build/theo}
study=studies/sweeps/bundled_payload_pitch.toml
total() { cat "$@" | awk '/^(summary|totals):/ { s += $2 } END { printf "%.0f\n", s }'; }
valgrind --tool=callgrind --callgrind-out-file="$out/one.%p" "$theo" sweep "$study" -o "$out/one.h5" \
  --threads 1 >/dev/null 2>&1
mpirun -np 2 --oversubscribe "${mpirun_root[@]}" valgrind --tool=callgrind --callgrind-out-file="$out/two.%p" \
  "$theo" sweep "$study" -o "$out/two.h5" --threads 1 >/dev/null 2>&1
one=$(total "$out"/one.[0-9]*); two=$(total "$out"/two.[0-9]*)
echo "instructions: 1 rank x 1 thread $one, 2 ranks x 1 thread $two (both ranks)"
for f in "$out"/two.[0-9]*; do
  echo "$(basename "$f"): $(total "$f") instructions, of which in libmpi/open-pal/pmix:" \
    "$(callgrind_annotate --inclusive=no "$f" 2>/dev/null | grep -E 'libmpi|libopen-pal|libpmix|mca_' | \
       awk '{ gsub(",", "", $1); s += $1 } END { printf "%.0f\n", s }')"
done
h5diff -q "$out/one.h5" "$out/two.h5" /cases /cases >/dev/null && echo "/cases identical"
