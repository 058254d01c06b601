# `ambient sweep --shard K/N` and `ambient merge`: three shards merged are byte-identical to the
# sweep on one machine; a Slurm array task takes its share from SLURM_ARRAY_TASK_*; merge names
# missing and duplicated points (exit 2) and --partial writes what there is; parts of another
# scene are refused; a shard resumes from its journal (PART.resume) instead of redoing points.
source "$(dirname "$0")/lib.sh"
TINY=$SRC/tests/cli/sweep_tiny.toml   # three points

run full 0 "$AMBIENT" sweep "$TINY" --csv full.csv -q
for k in 1 2 3; do run "shard$k" 0 "$AMBIENT" sweep "$TINY" --shard "$k/3" --csv "part$k.csv" -q; done
contains shard1 part1.csv "# ambient sweep part: scene "
contains shard1 part1.csv "points 3 shard 1/3"
run merge 0 "$AMBIENT" merge part1.csv part2.csv part3.csv --csv merged.csv
cmp -s full.csv merged.csv && pass "merged is byte-identical to one machine" || fail "merged differs: $(diff full.csv merged.csv)"
run merge-any-order 0 "$AMBIENT" merge part3.csv part1.csv part2.csv --csv merged2.csv
cmp -s full.csv merged2.csv && pass "any order of parts" || fail "order of parts changes the table"

# a Slurm array task (ids 4..6 here) takes the same share as --shard
SLURM_ARRAY_TASK_ID=5 SLURM_ARRAY_TASK_MIN=4 SLURM_ARRAY_TASK_COUNT=3 run slurm 0 "$AMBIENT" sweep "$TINY" --csv slurm2.csv -q
cmp -s part2.csv slurm2.csv && pass "SLURM_ARRAY_TASK_* = --shard 2/3" || fail "the Slurm share differs from --shard 2/3"
SLURM_ARRAY_TASK_ID=9 SLURM_ARRAY_TASK_COUNT=3 run slurm-bad 2 "$AMBIENT" sweep "$TINY" --csv bad.csv -q

# missing, duplicated, partial, another scene
run missing 2 "$AMBIENT" merge part1.csv part3.csv --csv m.csv
contains missing missing.err "1 of 3 points are missing: 1"
run absent 2 "$AMBIENT" merge part1.csv part2.csv nowhere.csv --csv m.csv
contains absent absent.err "nowhere.csv does not exist"
contains absent absent.err "missing: 2"
run duplicated 2 "$AMBIENT" merge part1.csv part1.csv part2.csv part3.csv --csv m.csv
contains duplicated duplicated.err "point 0 is in more than one part"
[ -e m.csv ] && fail "m.csv was written" || pass "nothing written for an incomplete merge"
run partial 0 "$AMBIENT" merge part1.csv part3.csv --csv partial.csv --partial
[ "$(wc -l < partial.csv)" -eq 3 ] && pass "partial: header and 2 points" || fail "partial: $(cat partial.csv)"
run other 0 "$AMBIENT" sweep "$TINY" --shard 2/3 --csv other2.csv --set beanie.1.k=2 -q
run other-merge 2 "$AMBIENT" merge part1.csv other2.csv part3.csv --csv m.csv
contains other-merge other-merge.err "another sweep"
run not-a-part 2 "$AMBIENT" merge full.csv --csv m.csv
run bad-shard 2 "$AMBIENT" sweep "$TINY" --shard 4/3 --csv bad.csv -q

# a journal of an interrupted shard: its points are taken as done (a marker value shows it)
head -1 part1.csv > part1b.csv.resume
echo "0,0.8,12345,20" >> part1b.csv.resume
run resume 0 "$AMBIENT" sweep "$TINY" --shard 1/3 --csv part1b.csv
contains resume resume.err "resuming: 1 points done"
contains resume part1b.csv "0,0.8,12345,20"
[ -e part1b.csv.resume ] && fail "the journal is left after the shard finished" || pass "journal removed"
# a journal of another shard is not taken
head -1 part2.csv > part1c.csv.resume
echo "1,1.2,12345,20" >> part1c.csv.resume
run resume-other 0 "$AMBIENT" sweep "$TINY" --shard 1/3 --csv part1c.csv -q
cmp -s part1.csv part1c.csv && pass "another shard's journal is ignored" || fail "another shard's journal was used"
finish
