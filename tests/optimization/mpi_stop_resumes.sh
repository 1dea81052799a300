#!/usr/bin/env bash
# A stop request to a distributed optimization ends it cleanly and loses nothing: SIGTERM to mpiexec (which
# forwards it to every rank) while 2 MPI ranks optimize leaves a checkpoint at a complete generation ("interrupted",
# mpiexec's exit 1 or 130); `--resume` under MPI then finishes the run with the same CMA-ES state, history and best
# controller as one uninterrupted threaded run of as many generations. SIGTERM to rank 0 alone gives exit 130.
# Usage: mpi_stop_resumes.sh BIOLOCO_EXE MPIEXEC WORK_DIR
set -euo pipefail
exe=$1; mpiexec=$2; work=$3
scenario="$(cd "$(dirname "$0")" && pwd)/data/tiny_walk.yaml"
rm -rf "$work"; mkdir -p "$work"
root=(); [ "$(id -u)" -eq 0 ] && root=(--allow-run-as-root)
mpi() { OMPI_MCA_rmaps_base_oversubscribe=1 "$mpiexec" "${root[@]}" --oversubscribe -np 2 "$@"; }
generation() { awk '$1 == "generation" {print $2; exit}' "$1"; }  # the checkpoint's first (header) line of that name

# Starts an open-ended MPI run into $work/$1 (log $work/$1.log); mpiexec itself is the background job, so $! is its
# pid (a backgrounded function would be a subshell, and a signal to it would miss mpiexec).
start_run() {
  OMPI_MCA_rmaps_base_oversubscribe=1 "$mpiexec" "${root[@]}" --oversubscribe -np 2 \
    "$exe" optimize "$scenario" --out "$work/$1" --threads 1 --max-generations 100000 2> "$work/$1.log" &
  run_pid=$!
}
# Waits (at most 60 s) until run $1 has checkpointed generation $2 (a 0.3 s evaluation: a generation takes a
# fraction of a second).
wait_for_generation() {
  for _ in $(seq 1 600); do
    [ -f "$work/$1/checkpoint.txt" ] && [ "$(generation "$work/$1/checkpoint.txt")" -ge "$2" ] && return
    sleep 0.1
  done
}
# Sends SIGTERM to pid $2 and waits for run $1 (mpiexec pid $run_pid) to end; a stop that does not end it within
# 60 s fails the test instead of hanging it. Sets stop_rc to mpiexec's exit status; the log must say "interrupted".
stop_run() {
  kill -TERM "$2"
  for _ in $(seq 1 600); do kill -0 "$run_pid" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$run_pid" 2>/dev/null; then
    pkill -KILL -f -- "--out $work/$1 " || true; kill -KILL "$run_pid" 2>/dev/null || true
    echo "FAIL: the MPI run $1 did not stop within 60 s of SIGTERM"; tail -n 5 "$work/$1.log"; exit 1
  fi
  stop_rc=0; wait "$run_pid" || stop_rc=$?
  grep -q "interrupted" "$work/$1.log" || { echo "FAIL: no 'interrupted' in the log of MPI run $1"; cat "$work/$1.log"; exit 1; }
}

# SIGTERM to mpiexec once a few generations are checkpointed.
start_run mpi
wait_for_generation mpi 3
stop_run mpi "$run_pid"
rc=$stop_rc
# Open MPI 4.1's mpiexec exits 1 when it was signalled itself, whatever its ranks return (rank 0 returns 130).
[ "$rc" -eq 130 ] || [ "$rc" -eq 1 ] || { echo "FAIL: exit status $rc after SIGTERM (expected 130, or mpiexec's 1)"; cat "$work/mpi.log"; exit 1; }
done_gens=$(generation "$work/mpi/checkpoint.txt")
total=$((done_gens + 2))
echo "stopped after generation $done_gens (mpiexec's exit $rc); resuming to $total"
# SIGTERM to rank 0 itself: the workers are told to stop as at a normal end, and mpiexec passes on rank 0's 130.
start_run rank0
wait_for_generation rank0 2
rank0=""  # the process whose environment says OMPI_COMM_WORLD_RANK=0
for p in $(pgrep -f -- "optimize $scenario --out $work/rank0 "); do
  tr '\0' '\n' < "/proc/$p/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=0" && rank0=$p
done
[ -n "$rank0" ] || { echo "FAIL: no rank-0 process found"; pkill -KILL -f -- "--out $work/rank0 "; exit 1; }
stop_run rank0 "$rank0"
[ "$stop_rc" -eq 130 ] || { echo "FAIL: exit status $stop_rc after SIGTERM to rank 0 (expected 130)"; cat "$work/rank0.log"; exit 1; }

mpi "$exe" optimize "$scenario" --out "$work/mpi" --threads 1 --resume --max-generations "$total" 2> "$work/resume.log" ||
  { echo "FAIL: the resume did not finish"; cat "$work/resume.log"; exit 1; }
"$exe" optimize "$scenario" --out "$work/straight" --threads 2 --max-generations "$total" 2> "$work/straight.log"
# Wall times differ (a 'wall_time_s' line or key, and the last column of each history row), and with them the
# checkpoint's checksum line; all else must match.
strip() { grep -v -i -e "wall" -e "^checksum-" -e "resume" "$1" | sed -E 's/^(([0-9]+ ){2}([^ ]+ ){5})[^ ]+$/\1/; s/^(([^,]+,){7})[^,]+$/\1/'; }
for f in checkpoint.txt generations.csv best_controller.yaml; do
  if ! diff <(strip "$work/straight/$f") <(strip "$work/mpi/$f") > "$work/$f.diff"; then
    echo "FAIL: $f differs between the stopped-and-resumed MPI run and the straight run"; cat "$work/$f.diff"; exit 1
  fi
done
echo "mpi_stop_resumes: SIGTERM to mpiexec stopped at generation $done_gens (exit $rc), resumed to $total identical to a straight run; SIGTERM to rank 0: exit 130"
