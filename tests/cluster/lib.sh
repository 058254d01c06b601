# Helpers of the cluster tests (sourced after tests/cli/lib.sh): a one-node Slurm cluster of
# this machine for the test, stopped by pid when the script exits, and waiting for jobs.

# start_cluster: scripts/slurm-local in WORK/slurm, SLURM_CONF exported; stopped on exit. A
# cluster that does not start fails the test at once.
start_cluster() {
  slurm_dir=$WORK/slurm
  trap '"$SRC/scripts/slurm-local" stop "$slurm_dir"' EXIT
  if ! "$SRC/scripts/slurm-local" start "$slurm_dir" > slurm.env 2> slurm.err; then
    fail "the local Slurm cluster did not start: $(cat slurm.err)"
    finish
  fi
  source slurm.env
}

# wait_for IDS: until the jobs (comma-separated) leave the queue, two minutes at most
wait_for() {
  for _ in $(seq 240); do
    [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && return 0
    sleep 0.5
  done
  fail "jobs $1 still queued: $(squeue -j "$1")"
}

# submitted_ids FILE: the job ids `ambient cluster --submit` printed ("A,B")
submitted_ids() { sed -n 's/.*follow with: squeue -j \([0-9,]*\).*/\1/p' "$1"; }
