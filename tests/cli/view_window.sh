# `ambient view` in a real window under Xvfb: it opens, takes a resize, keys and the mouse
# (xdotool, through the X server like a user's), and shows the session's image: a screenshot of
# the window (ImageMagick's import) matches the image the session last gave the window, and that
# image matches the golden. Without a display it exits 2 and points to `ambient render`.
source "$(dirname "$0")/lib.sh"
need xvfb-run
need xdotool
need import

GOLDEN=$SRC/tests/golden/view_window.png

# no display: exit 2 and the way out
run no_display 2 env -u DISPLAY -u WAYLAND_DISPLAY "$AMBIENT" view "$SCENE"
contains no_display no_display.err "ambient render"
contains no_display no_display.err "ambient serve"

# a bad scene is a bad scene, display or not
run bad_scene 2 env -u DISPLAY -u WAYLAND_DISPLAY "$AMBIENT" view missing.toml
contains bad_scene bad_scene.err "missing.toml"

# the session inside Xvfb (xvfb-run starts and stops its server by pid)
cat >inner.sh <<'INNER'
set -u
AMBIENT=$1 SCENE=$2
"$AMBIENT" view "$SCENE" --paused --width 960 --height 540 --exit-after 60 --screenshot shown.png \
  >view.out 2>view.err &
pid=$!
id=$(timeout 30 xdotool search --sync --onlyvisible --name "ambient view" | head -1)
[ -n "$id" ] || { echo "no window" >&2; kill "$pid"; exit 1; }
# a resize (the session renders at the new framebuffer size), then the run is simulated
xdotool windowsize --sync "$id" 1280 720
sleep 4
# input as a user gives it: focus, the pointer over the picture, three steps, the help panel,
# a zoom
xdotool windowfocus --sync "$id"
xdotool mousemove --window "$id" 640 480
sleep 0.5
for k in Right Right Right h; do xdotool key "$k"; sleep 0.3; done
# the wheel over the picture zooms about the cursor (two notches)
xdotool click 4
sleep 0.3
xdotool click 4
sleep 1.5
import -window "$id" window.png
xdotool key Escape
wait "$pid"
echo "view exit $?" >view.rc
INNER
# Under `scripts/test --sanitize` the window process has LeakSanitizer off: it loads X11, GLX and
# Mesa's DRI driver, which are built without frame pointers, so the leak checker cannot name
# their exit-time allocations (240 bytes in 3 objects, reported against addresses it attributes
# to the sanitizer's own runtime) and no suppression can match them. AddressSanitizer and UBSan
# stay on here, and the session's own leaks are checked by the session tests (label viewer),
# which run the same session without a window.
if [ -n "${ASAN_OPTIONS:-}" ]; then export ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0"; fi
run xvfb 0 timeout 120 xvfb-run -a -s "-screen 0 1600x900x24" bash inner.sh "$AMBIENT" "$SCENE"
contains exit view.rc "view exit 0"
if is_png shown.png && is_png window.png; then
  pass "screenshots written"
  size=$(identify -format '%wx%h' shown.png 2>/dev/null)
  [ "$size" = "1280x720" ] && pass "resized to $size" || fail "the session's image is $size, not 1280x720"
  run window_shows_session 0 "$AMBIENT" compare shown.png window.png --diff window_diff.png
  if [ "${AMBIENT_UPDATE_GOLDEN:-0}" = 1 ]; then cp shown.png "$GOLDEN" && pass "golden updated"; fi
  if [ -f "$GOLDEN" ]; then
    run golden 0 "$AMBIENT" compare "$GOLDEN" shown.png --diff golden_diff.png
  else
    fail "no golden $GOLDEN (AMBIENT_UPDATE_GOLDEN=1 writes it)"
  fi
else
  fail "no screenshots: $(cat view.err 2>/dev/null | head -c 600)"
fi
finish
