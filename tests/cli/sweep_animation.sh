# `ambient render SCENE --sweep`: one stretch of video per sweep value ([render] sweep_seconds
# at fps, rounded to whole frames, at least 2), as MP4, PNG sequence or a still of the last frame.
source "$(dirname "$0")/lib.sh"
need ffprobe
need ffmpeg

expect_eq() {
  if [ "$2" = "$3" ]; then pass "$1: $2"; else fail "$1: got '$2', expected '$3'"; fi
}
TINY=$SRC/tests/cli/sweep_tiny.toml   # 3 values, 160x90, fps 10, sweep_seconds 0.5

# 3 values × 0.5 s × 10 fps = 15 frames of 160x90 H.264
run mp4 0 "$AMBIENT" render "$TINY" --sweep -o sweep.mp4 -q
expect_eq mp4-frames "$(frames_of sweep.mp4)" 15
expect_eq mp4-codec "$(probe sweep.mp4 codec_name)" h264
expect_eq mp4-size "$(probe sweep.mp4 width)x$(probe sweep.mp4 height)" 160x90
expect_eq mp4-rate "$(probe sweep.mp4 r_frame_rate)" 10/1
decodes_cleanly sweep.mp4 && pass "mp4: decodes cleanly" || fail "mp4: decoding errors"

# sweep_seconds is honoured and rounded per value: 0.8 s -> 8 frames, 0.25 s -> round(2.5) = 3
run longer 0 "$AMBIENT" render "$TINY" --sweep -o longer.mp4 -q --set render.sweep_seconds=0.8
expect_eq longer-frames "$(frames_of longer.mp4)" 24
run rounded 0 "$AMBIENT" render "$TINY" --sweep -o rounded.mp4 -q --set render.sweep_seconds=0.25
expect_eq rounded-frames "$(frames_of rounded.mp4)" 9
run bad-seconds 2 "$AMBIENT" render "$TINY" --sweep -o bad.mp4 -q --set render.sweep_seconds=0
contains bad-seconds bad-seconds.err "sweep_seconds"
absent bad-seconds bad.mp4

# a PNG sequence holds the same 15 frames; frames of different values differ
run seq 0 "$AMBIENT" render "$TINY" --sweep -o seq/ -q --width 320 --height 180
expect_eq seq-count "$(ls -A seq | wc -l | tr -d ' ')" 15
run values-differ 1 "$AMBIENT" compare seq/frame_00004.png seq/frame_00009.png
run value-start-differs 1 "$AMBIENT" compare seq/frame_00004.png seq/frame_00005.png

# --frames starts at a later value without simulating the earlier ones: the same pictures
run part 0 "$AMBIENT" render "$TINY" --sweep -o part/ -q --width 320 --height 180 --frames 7:10
expect_eq part-files "$(ls -A part | tr '\n' ' ')" "frame_00007.png frame_00008.png frame_00009.png "
for i in 7 8 9; do
  run "part-same-$i" 0 "$AMBIENT" compare "seq/frame_0000$i.png" "part/frame_0000$i.png" --max-abs 0
done

# a .png still is the last frame: the last value's run at t_end beside the whole curve
run still 0 "$AMBIENT" render "$TINY" --sweep -o still.png -q --width 320 --height 180
is_png still.png && pass "still: PNG signature" || fail "still: still.png is not a PNG"
run still-is-last 0 "$AMBIENT" compare seq/frame_00014.png still.png --max-abs 0

# no [sweep], or options that make no sense with it: bad input, nothing written
run no-sweep 2 "$AMBIENT" render "$SCENE" --sweep -o none.mp4 -q
contains no-sweep no-sweep.err "no [sweep]"
absent no-sweep none.mp4
run sweep-at 2 "$AMBIENT" render "$TINY" --sweep -o at.png --at 1 -q
absent sweep-at at.png
no_temps all .
finish
