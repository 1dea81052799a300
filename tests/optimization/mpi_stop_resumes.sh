#!/usr/bin/env bash
# A stop request to a distributed optimization ends it cleanly and loses nothing: SIGTERM to mpiexec (which
# forwards it to every rank) while 2 MPI ranks optimize leaves a checkpoint at a complete generation and exit
# status 130; `--resume` under MPI then finishes the run with the same CMA-ES state, history and best controller as
# one uninterrupted threaded run of as many generations.
# Usage: mpi_stop_resumes.sh BIOLOCO_EXE MPIEXEC WORK_DIR
set -euo pipefail
exe=$1; mpiexec=$2; work=$3
scenario="$(cd "$(dirname "$0")" && pwd)/data/tiny_walk.yaml"
rm -rf "$work"; mkdir -p "$work"
root=(); [ "$(id -u)" -eq 0 ] && root=(--allow-run-as-root)
mpi() { OMPI_MCA_rmaps_base_oversubscribe=1 "$mpiexec" "${root[@]}" --oversubscribe -np 2 "$@"; }
generation() { awk '$1 == "generation" {print $2; exit}' "$1"; }  # the checkpoint's first (header) line of that name

# mpiexec itself in the background (not the function: $! would be a subshell, and the signal would miss mpiexec).
OMPI_MCA_rmaps_base_oversubscribe=1 "$mpiexec" "${root[@]}" --oversubscribe -np 2 \
  "$exe" optimize "$scenario" --out "$work/mpi" --threads 1 --max-generations 100000 2> "$work/mpi.log" &
pid=$!
# Stop it once a few generations are checkpointed (a 0.3 s evaluation: a generation takes a fraction of a second).
for _ in $(seq 1 600); do
  [ -f "$work/mpi/checkpoint.txt" ] && [ "$(generation "$work/mpi/checkpoint.txt")" -ge 3 ] && break
  sleep 0.1
done
kill -TERM "$pid"
# A stop that does not end the run within 60 s fails the test instead of hanging it.
for _ in $(seq 1 600); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$pid" 2>/dev/null; then
  kill -KILL "$pid"; pkill -KILL -f -- "--out $work/mpi " || true
  echo "FAIL: the MPI run did not stop within 60 s of SIGTERM"; tail -n 5 "$work/mpi.log"; exit 1
fi
rc=0; wait "$pid" || rc=$?
grep -q "interrupted" "$work/mpi.log" || { echo "FAIL: no 'interrupted' in the MPI run's log"; cat "$work/mpi.log"; exit 1; }
# Open MPI 4.1's mpiexec exits 1 when it was signalled itself, whatever its ranks return (rank 0 returns 130).
[ "$rc" -eq 130 ] || [ "$rc" -eq 1 ] || { echo "FAIL: exit status $rc after SIGTERM (expected 130, or mpiexec's 1)"; cat "$work/mpi.log"; exit 1; }
done_gens=$(generation "$work/mpi/checkpoint.txt")
total=$((done_gens + 2))
echo "stopped after generation $done_gens (mpiexec's exit $rc); resuming to $total"
# SIGTERM to rank 0 itself: the workers are told to stop as at a normal end, and mpiexec passes on rank 0's 130.
OMPI_MCA_rmaps_base_oversubscribe=1 "$mpiexec" "${root[@]}" --oversubscribe -np 2 \
  "$exe" optimize "$scenario" --out "$work/rank0" --threads 1 --max-generations 100000 2> "$work/rank0.log" &
pid0=$!
for _ in $(seq 1 600); do
  [ -f "$work/rank0/checkpoint.txt" ] && [ "$(generation "$work/rank0/checkpoint.txt")" -ge 2 ] && break
  sleep 0.1
done
rank0=""  # the process whose environment says OMPI_COMM_WORLD_RANK=0
for p in $(pgrep -f -- "optimize $scenario --out $work/rank0 "); do
  tr '\0' '\n' < "/proc/$p/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=0" && rank0=$p
done
[ -n "$rank0" ] || { echo "FAIL: no rank-0 process found"; pkill -KILL -f -- "--out $work/rank0 "; exit 1; }
kill -TERM "$rank0"
for _ in $(seq 1 600); do kill -0 "$pid0" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$pid0" 2>/dev/null; then
  pkill -KILL -f -- "--out $work/rank0 "; echo "FAIL: the MPI run did not stop within 60 s of SIGTERM to rank 0"; exit 1
fi
rc0=0; wait "$pid0" || rc0=$?
grep -q "interrupted" "$work/rank0.log" || { echo "FAIL: no 'interrupted' after SIGTERM to rank 0"; cat "$work/rank0.log"; exit 1; }
[ "$rc0" -eq 130 ] || { echo "FAIL: exit status $rc0 after SIGTERM to rank 0 (expected 130)"; cat "$work/rank0.log"; exit 1; }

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
