# A long run (t_end = 8000 s, an entrainment study) with no [render] duration plays as more
# frames than ambient renders: `simulate` and `sweep` write their tables (they make no frames),
# while `render` and `view`, which make a frame every 1/fps s, refuse it with the limit's
# message and write nothing.
source "$(dirname "$0")/lib.sh"
SWEEP=$SRC/tests/cli/sweep_tiny.toml
# 8000 s at 30 fps: 240001 frames, beyond the 100000 of scene/limits.h
LONG=(--set simulate.t_end=8000 --set render.duration=0 --set render.fps=30)
LIMIT="[simulate] t_end = 8000 s plays as 240001 frames at 30 fps, more than the 100000 frames ambient renders: set 'duration' in [render] (s of video)"

# simulate: a row every 100 s from 0 to t_end inclusive
run simulate 0 timeout 120 "$AMBIENT" simulate "$SCENE" --csv long.csv --every 100 "${LONG[@]}"
rows=$(tail -n +2 long.csv | wc -l)
last=$(tail -n 1 long.csv | cut -d, -f1)
[ "$rows" -eq 81 ] && pass "simulate: $rows rows" || fail "simulate: $rows rows, expected 81 (t = 0, 100, ..., 8000)"
[ "$last" = 8000 ] && pass "simulate: the last row at t = $last" || fail "simulate: the last row at t = '$last', expected 8000"

# sweep: one row per value (the metric's own T sets the runs' length)
run sweep 0 timeout 120 "$AMBIENT" sweep "$SWEEP" --csv sweep.csv -q "${LONG[@]}"
rows=$(tail -n +2 sweep.csv | wc -l)
[ "$rows" -eq 3 ] && pass "sweep: $rows rows" || fail "sweep: $rows rows, expected 3"
# --metric of one point, as the sweep computes it
run metric 0 timeout 120 "$AMBIENT" simulate "$SWEEP" --metric --csv metric.csv "${LONG[@]}"

# render: refused up front with the limit, nothing written
run render 2 timeout 10 "$AMBIENT" render "$SCENE" -o out.mp4 "${LONG[@]}"
contains render render.err "--set render.duration=0: $LIMIT"
absent render out.mp4
no_temps render .
run render-sweep 2 timeout 10 "$AMBIENT" render "$SWEEP" --sweep -o sweep.mp4 "${LONG[@]}"
contains render-sweep render-sweep.err "$LIMIT"
absent render-sweep sweep.mp4
no_temps render-sweep .

# view (its history keeps samples per frame): refused the same way, display or not
run view 2 timeout 10 env -u DISPLAY -u WAYLAND_DISPLAY "$AMBIENT" view "$SCENE" "${LONG[@]}"
contains view view.err "$LIMIT"
finish
