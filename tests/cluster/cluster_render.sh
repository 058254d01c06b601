# `ambient cluster render` on a real one-node Slurm cluster (scripts/slurm-local, started here
# and stopped by pid at the end): the array job renders three frame ranges, the concat job runs
# after them (afterok) and joins them; the video has the one-machine render's frame count,
# plays, and every frame matches it to PSNR >= 40 dB. Also: the scripts alone (no --submit),
# and --submit without sbatch. Run as: bash cluster_render.sh AMBIENT SOURCE_DIR WORK_DIR
source "$(dirname "$0")/../cli/lib.sh"
source "$(dirname "$0")/lib.sh"
need ffprobe
need ffmpeg
[ "$(id -u)" -eq 0 ] || { echo "skipped: the local Slurm daemons run as root"; exit 77; }

expect_eq() {
  if [ "$2" = "$3" ]; then pass "$1: $2"; else fail "$1: got '$2', expected '$3'"; fi
}
opts=(--set render.width=320 --set render.height=180 --set render.duration=3)   # 91 frames

# the scripts alone: an array of three ranges covering 0..91, and the join after it
run scripts 0 "$AMBIENT" cluster render "$SCENE" --tasks 3 --out plan -o plan.mp4 "${opts[@]}"
contains scripts plan/tasks.sbatch "#SBATCH --array=0-2"
contains scripts plan/tasks.sbatch "ranges=(0:30 30:60 60:91)"
contains scripts plan/join.sbatch "concat"
contains scripts scripts.out "--dependency=afterok"
run no-sbatch 2 env PATH=/nonexistent "$AMBIENT" cluster render "$SCENE" --tasks 2 --out nosb -o nosb.mp4 --submit "${opts[@]}"
contains no-sbatch no-sbatch.err "sbatch is not installed"
run too-many-tasks 2 "$AMBIENT" cluster render "$SCENE" --tasks 500 --out many -o many.mp4 "${opts[@]}"

# the cluster: started now, stopped by pid whatever happens
start_cluster

run submit 0 "$AMBIENT" cluster render "$SCENE" --tasks 3 --out job -o joined.mp4 --submit "${opts[@]}"
ids=$(submitted_ids submit.out)
[ -n "$ids" ] && pass "submitted jobs $ids" || fail "no job ids in: $(cat submit.out)"
wait_for "$ids"
[ -z "$(squeue -h -j "$ids" 2>/dev/null)" ] && pass "jobs finished" || fail "jobs still queued: $(squeue -j "$ids")"
[ -f joined.mp4 ] || fail "no joined.mp4; logs: $(tail -n 5 job/logs/*.log)"

# the one-machine render, and the joined video against it
run full 0 "$AMBIENT" render "$SCENE" -o full.mp4 "${opts[@]}" -q
expect_eq frames "$(frames_of joined.mp4)" "$(frames_of full.mp4)"
decodes_cleanly joined.mp4 && pass "joined: decodes cleanly" || fail "joined: decoding errors"
ffmpeg -nostdin -v error -i full.mp4 -i joined.mp4 -lavfi "psnr=stats_file=psnr.log" -f null -
worst=$(sed -n 's/.*psnr_avg:\([0-9.inf]*\).*/\1/p' psnr.log | sort -g | head -1)
awk -v w="$worst" 'BEGIN { exit !(w == "inf" || w >= 40) }' && pass "worst frame PSNR $worst dB" || fail "worst frame PSNR $worst dB < 40"
finish
