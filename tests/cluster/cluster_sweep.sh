# `ambient cluster sweep` on a real one-node Slurm cluster (scripts/slurm-local, started here
# and stopped by pid at the end): the array job's shards merged by the job after it are
# cmp-identical to `ambient sweep` on one machine; an array task cancelled with scancel makes
# merge name exactly its points (exit 2); running that task again completes the set.
source "$(dirname "$0")/../cli/lib.sh"
source "$(dirname "$0")/lib.sh"
[ "$(id -u)" -eq 0 ] || { echo "skipped: the local Slurm daemons run as root"; exit 77; }
TINY=$SRC/tests/cli/sweep_tiny.toml   # three points

run full 0 "$AMBIENT" sweep "$TINY" --csv full.csv -q

start_cluster

# the whole study: three shards, then the merge after them
run submit 0 "$AMBIENT" cluster sweep "$TINY" --tasks 3 --out job --submit
ids=$(submitted_ids submit.out)
[ -n "$ids" ] && pass "submitted jobs $ids" || fail "no job ids in: $(cat submit.out)"
wait_for "$ids"
cmp -s full.csv job/sweep.csv && pass "merged on the cluster = one machine" ||
  fail "job/sweep.csv differs from full.csv: $(cat job/sweep.csv job/logs/*.log 2>&1 | head -20)"

# a cancelled task: held, its second task cancelled, then released
run scripts 0 "$AMBIENT" cluster sweep "$TINY" --tasks 3 --out held
id=$(sbatch --parsable --hold held/tasks.sbatch)
scancel "${id}_1"
scontrol release "$id"
wait_for "$id"
run merge-missing 2 "$AMBIENT" merge held/part_0000.csv held/part_0001.csv held/part_0002.csv --csv held/sweep.csv
contains merge-missing merge-missing.err "1 of 3 points are missing: 1 "
# the cancelled task again completes the set
id2=$(sbatch --parsable --array=1 held/tasks.sbatch)
wait_for "$id2"
run merge-complete 0 "$AMBIENT" merge held/part_0000.csv held/part_0001.csv held/part_0002.csv --csv held/sweep.csv
cmp -s full.csv held/sweep.csv && pass "re-run task completes the set" || fail "held/sweep.csv differs from full.csv"
finish
