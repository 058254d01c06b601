# `ambient view` under Xvfb stops on the first SIGTERM or SIGINT within a second, with exit
# 143 / 130 and no temporary file: playing while its simulation is still running (the sim
# thread is inside the integrator when the stop comes), and paused with the run complete (the
# window loop idle, waiting for events).
source "$(dirname "$0")/lib.sh"
need xvfb-run
need xdotool

# 1 s is the promise; a sanitized build (several times slower) gets 5
LIMIT_MS=1000
if [ -n "${ASAN_OPTIONS:-}" ]; then
  LIMIT_MS=5000
  export ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0"  # X11/Mesa exit-time allocations, see view_window.sh
fi

cat >inner.sh <<'INNER'
set -u
AMBIENT=$1 SCENE=$2
# one case: NAME SIGNAL ARGS...; writes NAME.result as "exit RC after MS ms" (or what went wrong)
signalled() {
  local name=$1 sig=$2
  shift 2
  "$AMBIENT" view "$SCENE" --width 480 --height 270 --exit-after 60 "$@" >"$name.out" 2>"$name.err" &
  local pid=$!
  local id
  id=$(timeout 30 xdotool search --sync --onlyvisible --name "ambient view" | head -1)
  if [ -z "$id" ]; then
    echo "no window" >"$name.result"
    kill -KILL "$pid"
    wait "$pid"
    return
  fi
  sleep 1.5  # the session runs: frames shown, the simulation under way (or complete)
  local start stopped=0
  start=$(date +%s%N)
  kill "-$sig" "$pid"
  for _ in $(seq 300); do
    kill -0 "$pid" 2>/dev/null && ! grep -q '^[0-9]* ([^)]*) Z' "/proc/$pid/stat" 2>/dev/null || { stopped=1; break; }
    sleep 0.02
  done
  local ms=$(( ($(date +%s%N) - start) / 1000000 ))
  if [ "$stopped" -eq 0 ]; then
    kill -KILL "$pid"
    wait "$pid"
    echo "still running 6 s after SIG$sig" >"$name.result"
    return
  fi
  wait "$pid"
  echo "exit $? after $ms ms" >"$name.result"
}
# a run far longer than the test (a minute of simulating 1e6 s into 100 s of video)
LONG=(--set simulate.t_end=1e6 --set render.duration=100)
signalled term-playing TERM "${LONG[@]}"
signalled int-playing INT "${LONG[@]}"
signalled term-paused TERM --paused
signalled int-paused INT --paused
INNER
run xvfb 0 timeout 150 xvfb-run -a -s "-screen 0 1280x720x24" bash inner.sh "$AMBIENT" "$SCENE"

# result NAME CODE: exit CODE within LIMIT_MS
result() {
  local r
  r=$(cat "$1.result" 2>/dev/null)
  if [[ "$r" =~ ^exit\ ([0-9]+)\ after\ ([0-9]+)\ ms$ ]]; then
    local rc=${BASH_REMATCH[1]} ms=${BASH_REMATCH[2]}
    [ "$rc" -eq "$2" ] && pass "$1: exit $rc" || fail "$1: exit $rc, expected $2; stderr: $(head -c 600 "$1.err")"
    [ "$ms" -le "$LIMIT_MS" ] && pass "$1: stopped in $ms ms" || fail "$1: took $ms ms (more than $LIMIT_MS)"
  else
    fail "$1: ${r:-no result}; stderr: $(head -c 600 "$1.err" 2>/dev/null)"
  fi
}
result term-playing 143
result int-playing 130
result term-paused 143
result int-paused 130
no_temps view .
finish
