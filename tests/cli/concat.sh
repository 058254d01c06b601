# `ambient concat`: a video rendered in three frame ranges and joined by stream copy has the
# one-machine render's frame count, rate and duration, plays cleanly, starts with its index
# (faststart), and every frame matches the one-machine render (PSNR >= 40 dB); parts that do not
# fit together are refused with exit 2 and nothing written.
source "$(dirname "$0")/lib.sh"
need ffprobe
need ffmpeg

expect_eq() {
  if [ "$2" = "$3" ]; then pass "$1: $2"; else fail "$1: got '$2', expected '$3'"; fi
}
opts=(--width 320 --height 180 --set render.duration=3 -q)   # 91 frames
run full 0 "$AMBIENT" render "$SCENE" -o full.mp4 "${opts[@]}"
run part0 0 "$AMBIENT" render "$SCENE" -o p0.mp4 --frames 0:30 "${opts[@]}"
run part1 0 "$AMBIENT" render "$SCENE" -o p1.mp4 --frames 30:61 "${opts[@]}"
run part2 0 "$AMBIENT" render "$SCENE" -o p2.mp4 --frames 61:91 "${opts[@]}"
run concat 0 "$AMBIENT" concat p0.mp4 p1.mp4 p2.mp4 -o out/joined.mp4
contains concat concat.err "91 frames from 3 parts"
expect_eq frames "$(frames_of out/joined.mp4)" "$(frames_of full.mp4)"
expect_eq rate "$(probe out/joined.mp4 r_frame_rate)" 30/1
expect_eq duration "$(probe out/joined.mp4 duration)" "$(probe full.mp4 duration)"
expect_eq codec "$(probe out/joined.mp4 codec_name)/$(probe out/joined.mp4 pix_fmt)" h264/yuv420p
decodes_cleanly out/joined.mp4 && pass "joined: decodes cleanly" || fail "joined: decoding errors"
# faststart: moov before mdat
first=$(grep -obUaP 'moov|mdat' out/joined.mp4 | head -1 | cut -d: -f2)
expect_eq faststart "$first" moov
# every frame against the one-machine render
ffmpeg -nostdin -v error -i full.mp4 -i out/joined.mp4 -lavfi "psnr=stats_file=psnr.log" -f null - 
worst=$(sed -n 's/.*psnr_avg:\([0-9.inf]*\).*/\1/p' psnr.log | sort -g | head -1)
expect_eq psnr-lines "$(wc -l < psnr.log)" 91
awk -v w="$worst" 'BEGIN { exit !(w == "inf" || w >= 40) }' && pass "worst frame PSNR $worst dB" || fail "worst frame PSNR $worst dB < 40"

# parts that do not fit: another size, a missing part, the output among the parts, not an mp4
run small 0 "$AMBIENT" render "$SCENE" -o small.mp4 --frames 0:10 --width 160 --height 90 --set render.duration=3 -q
run mismatch 2 "$AMBIENT" concat p0.mp4 small.mp4 -o bad.mp4
contains mismatch mismatch.err "size is 160x90"
run missing 2 "$AMBIENT" concat p0.mp4 nowhere.mp4 -o bad.mp4
contains missing missing.err "nowhere.mp4"
run self 2 "$AMBIENT" concat p0.mp4 p1.mp4 -o p1.mp4
run not-mp4 2 "$AMBIENT" concat p0.mp4 p1.mp4 -o joined.webm
run not-video 2 "$AMBIENT" concat p0.mp4 "$SCENE" -o bad.mp4
[ -e bad.mp4 ] && fail "bad.mp4 was written" || pass "nothing written for refused parts"
ls -A . out | grep -q '\.tmp-' && fail "a temporary file is left" || pass "no temporary file left"
finish
