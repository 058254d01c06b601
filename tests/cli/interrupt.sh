# A signal during a long render: bash interrupt.sh AMBIENT SRC WORK SIGNAL COUNT KIND
# (SIGNAL INT|TERM, COUNT 1|2 signals in a row, KIND mp4|png). Afterwards the video is either
# absent or a valid, playable shorter one; a PNG sequence keeps its finished frames; no
# temporary file remains. If the render finished before the signal, it must be complete.
# Nothing depends on timing: the script waits (with a timeout) for the render to start writing,
# and accepts either outcome of the race between the signal and the end of the render.
source "$(dirname "$0")/lib.sh"
SIGNAL=$1
COUNT=$2
KIND=$3
need ffprobe
need ffmpeg

# 120 s of video at 30 fps: far longer than the test waits
TOTAL=3601
if [ "$KIND" = mp4 ]; then OUT=long.mp4; else OUT=frames/; fi
"$AMBIENT" render "$SCENE" -o "$OUT" --width 160 --height 90 --set render.duration=120 -q \
  >render.out 2>render.err &
pid=$!

# running: the process exists and is not a zombie
running() {
  kill -0 "$pid" 2>/dev/null && ! grep -q '^[0-9]* ([^)]*) Z' "/proc/$pid/stat" 2>/dev/null
}

# started: the render is writing (the hidden temp video, or a finished first frame)
started() {
  if [ "$KIND" = mp4 ]; then
    [ -n "$(find . -maxdepth 1 -name '.long.mp4.tmp-*' -size +0 2>/dev/null)" ]
  else
    [ -f frames/frame_00000.png ]
  fi
}

# wait up to 60 s for the render to start writing (or to end)
for _ in $(seq 600); do
  started && break
  running || break
  sleep 0.1
done
if running && kill "-$SIGNAL" "$pid" 2>/dev/null; then
  # the second one after a moment, so it is not merged with the first while pending
  if [ "$COUNT" -ge 2 ]; then
    sleep 0.05
    kill "-$SIGNAL" "$pid" 2>/dev/null
  fi
  pass "signalled $COUNT x SIG$SIGNAL"
else
  echo "note: the render ended before the signal"
fi

# it must stop soon after the signal; a hang is a failure (decided by the loop alone: a
# process seen gone once is gone, whatever a later look at /proc shows while it exits)
stopped=0
for _ in $(seq 600); do
  running || { stopped=1; break; }
  sleep 0.1
done
if [ "$stopped" -eq 0 ]; then
  kill -KILL "$pid" 2>/dev/null
  fail "the render did not stop within 60 s of SIG$SIGNAL"
fi
wait "$pid"
rc=$?

# exit code: 130 for an interrupt (128 + the signal for a second one), 0 if it had finished
case "$SIGNAL:$rc" in
  INT:130 | TERM:130 | TERM:143 | *:0) pass "exit code $rc" ;;
  *) fail "exit code $rc after SIG$SIGNAL; stderr: $(head -c 600 render.err)" ;;
esac
no_temps temps .

if [ "$KIND" = mp4 ]; then
  # either no video at all, or a complete container that decodes without errors
  if [ -e long.mp4 ]; then
    frames=$(frames_of long.mp4)
    [ "$(probe long.mp4 codec_name)" = h264 ] && pass "video is h264" || fail "video is not h264"
    decodes_cleanly long.mp4 && pass "video decodes cleanly" || fail "video has decoding errors"
    if [ "$rc" -eq 0 ]; then
      [ "$frames" = "$TOTAL" ] && pass "complete: $frames frames" || fail "exit 0 with $frames of $TOTAL frames"
    elif [ -n "$frames" ] && [ "$frames" -ge 1 ] && [ "$frames" -lt "$TOTAL" ]; then
      pass "interrupted: a shorter video of $frames frames"
      # a second signal may end the process between the rename and the note
      [ "$COUNT" -eq 1 ] && contains interrupted render.err "interrupted"
    else
      fail "interrupted video has '$frames' frames"
    fi
  elif [ "$rc" -eq 0 ]; then
    fail "exit 0 but no long.mp4"
  else
    pass "interrupted: no video left"
  fi
else
  # the finished frames stay, numbered from 0 without gaps, each a PNG
  n=$(find frames -maxdepth 1 -name 'frame_*.png' | wc -l)
  [ "$rc" -ne 0 ] && [ "$COUNT" -eq 1 ] && [ "$n" -lt 1 ] && fail "no finished frame kept"
  [ "$rc" -eq 0 ] && [ "$n" -ne "$TOTAL" ] && fail "exit 0 with $n of $TOTAL frames"
  bad=0
  for ((i = 0; i < n; ++i)); do
    f=$(printf 'frames/frame_%05d.png' "$i")
    is_png "$f" || { fail "$f missing or not a PNG"; bad=1; break; }
  done
  [ "$bad" -eq 0 ] && pass "$n frames kept, contiguous, all PNGs"
  if [ "$n" -gt 0 ]; then
    last=$(printf 'frames/frame_%05d.png' $((n - 1)))
    run last-frame 0 "$AMBIENT" compare "$last" "$last"
  fi
  no_temps frame-temps frames
fi
finish
