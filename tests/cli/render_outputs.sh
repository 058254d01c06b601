# `ambient render` into each kind of output: a PNG still, a PNG sequence and an MP4, with the
# size, time, frame-range, rate and encoder options the user asked for.
source "$(dirname "$0")/lib.sh"
need ffprobe
need ffmpeg

expect_eq() {
  if [ "$2" = "$3" ]; then pass "$1: $2"; else fail "$1: got '$2', expected '$3'"; fi
}
small=(--width 160 --height 90 -q)

# x264_has FILE SETTING: the encoder settings x264 writes into the stream include SETTING
x264_has() {
  if strings "$1" | grep -o 'x264 - core.*' | tr ' ' '\n' | grep -qx -- "$2"; then
    pass "$1: x264 $2"
  else
    fail "$1: x264 settings lack $2"
  fi
}

# a still is a PNG of the requested size, identical when rendered twice, different at another time
run still 0 "$AMBIENT" render "$SCENE" -o still.png --at 3 "${small[@]}"
is_png still.png && pass "still: PNG signature" || fail "still: still.png is not a PNG"
expect_eq still-size "$(png_size still.png)" 160x90
run still-again 0 "$AMBIENT" render "$SCENE" -o again.png --at 3 "${small[@]}"
run still-same 0 "$AMBIENT" compare still.png again.png --max-abs 0
run still-later 0 "$AMBIENT" render "$SCENE" -o later.png --at 25 "${small[@]}"
run still-differs 1 "$AMBIENT" compare still.png later.png

# [render] at is the default time of a still; --at overrides it
run still-at-key 0 "$AMBIENT" render "$SCENE" -o at_key.png --set render.at=25 "${small[@]}"
run still-at-key-same 0 "$AMBIENT" compare later.png at_key.png --max-abs 0

# --frames A:B into a directory writes frames A..B-1, named by their index in the whole video
run seq 0 "$AMBIENT" render "$SCENE" -o seq/ --frames 0:3 "${small[@]}" --set render.duration=1
expect_eq seq-files "$(ls -A seq | tr '\n' ' ')" "frame_00000.png frame_00001.png frame_00002.png "
for f in seq/frame_0000{0,1,2}.png; do
  is_png "$f" && pass "seq: $f is a PNG" || fail "seq: $f is not a PNG"
done
run seq-mid 0 "$AMBIENT" render "$SCENE" -o mid/ --frames 4:6 "${small[@]}" --set render.duration=1
expect_eq seq-mid-files "$(ls -A mid | tr '\n' ' ')" "frame_00004.png frame_00005.png "

# frame 0 of a sequence is the still at t = 0 (same timeline: the fit camera depends on it)
run still-zero 0 "$AMBIENT" render "$SCENE" -o zero.png --at 0 "${small[@]}" --set render.duration=1
run seq-is-still 0 "$AMBIENT" compare zero.png seq/frame_00000.png --max-abs 0

# an odd width is rounded up to even for H.264, with a note; yuv420p, High-profile h264
run odd 0 "$AMBIENT" render "$SCENE" -o odd.mp4 --width 321 --height 90 \
  --set render.duration=0.5 --set simulate.t_end=2
contains odd odd.err "322x90"
expect_eq odd-codec "$(probe odd.mp4 codec_name)" h264
expect_eq odd-pix-fmt "$(probe odd.mp4 pix_fmt)" yuv420p
expect_eq odd-width "$(probe odd.mp4 width)" 322
expect_eq odd-height "$(probe odd.mp4 height)" 90
decodes_cleanly odd.mp4 && pass "odd: decodes cleanly" || fail "odd: decoding errors"

# --fps and [render] duration give duration·fps + 1 frames (both ends of the run)
run fps 0 "$AMBIENT" render "$SCENE" -o fps.mp4 --fps 10 "${small[@]}" --set render.duration=0.5
expect_eq fps-rate "$(probe fps.mp4 r_frame_rate)" 10/1
expect_eq fps-frames "$(frames_of fps.mp4)" 6

# --frames on a video: B - A frames
run video-frames 0 "$AMBIENT" render "$SCENE" -o part.mp4 --frames 2:5 "${small[@]}" \
  --set render.duration=1
expect_eq video-frames-count "$(frames_of part.mp4)" 3

# --crf and --preset reach x264 (it records its settings in the stream)
run x264 0 "$AMBIENT" render "$SCENE" -o x264.mp4 --crf 33 --preset medium "${small[@]}" \
  --set render.duration=0.2
x264_has x264.mp4 crf=33.0
x264_has x264.mp4 subme=7   # medium; veryfast is subme=2
run x264-default 0 "$AMBIENT" render "$SCENE" -o x264d.mp4 "${small[@]}" --set render.duration=0.2
x264_has x264d.mp4 crf=20.0
x264_has x264d.mp4 subme=2

# an existing output is replaced, and nothing temporary stays behind
run replace 0 "$AMBIENT" render "$SCENE" -o fps.mp4 --fps 10 "${small[@]}" --set render.duration=0.3
expect_eq replace-frames "$(frames_of fps.mp4)" 4
no_temps all .
no_temps seq seq
finish
