# A signal in each long phase of each command: bash stop.sh AMBIENT SRC WORK SIGNAL CASE
# (SIGNAL INT|TERM). The command must end within a few seconds with exit 128 + the signal,
# say so on stderr, and leave neither its output nor a hidden temporary file. CASE is the phase:
#   simulate     integrating a long run while writing the CSV rows
#   sweep        `ambient sweep`, its points running in parallel
#   figure       building a [figure] (fig3_6: 2 x 59 sweep runs)
#   still        sampling a long run up to a still's time
#   sweep-video  render --sweep, while it evaluates every value's metric
# The render of frames and encoding phase is interrupt.sh's.
source "$(dirname "$0")/lib.sh"
SIGNAL=$1
CASE=$2
case "$SIGNAL" in INT) CODE=130 ;; TERM) CODE=143 ;; *) echo "bad signal $SIGNAL" >&2; exit 2 ;; esac
LONG="--set simulate.t_end=50000"  # far longer than the test waits, within every limit

case "$CASE" in
  simulate) OUT=out.csv; cmd=(simulate "$SCENE" --csv "$OUT" --every 0.01 $LONG) ;;
  sweep) OUT=out.csv; cmd=(sweep "$SRC/scenes/fig3_5_frequency_response.toml" --csv "$OUT" --set sweep.T=100000) ;;
  figure) OUT=fig.png; cmd=(render "$SRC/scenes/fig3_6_frequency_response_params.toml" -o "$OUT" -q) ;;
  # a driven platform: the integrator cannot take long steps (the default scene at rest can,
  # and reaches 1e6 s within the second the test waits on an idle machine)
  still) OUT=still.png; cmd=(render "$SRC/scenes/fig3_8_trajectories.toml" -o "$OUT" --at 40000 --set simulate.t_end=40000 --set render.duration=100 -q) ;;
  sweep-video) OUT=sweep.mp4; cmd=(render "$SRC/scenes/fig3_5_frequency_response.toml" --sweep -o "$OUT" -q --set sweep.T=100000) ;;
  *) echo "unknown case $CASE" >&2; exit 2 ;;
esac

"$AMBIENT" "${cmd[@]}" >cmd.out 2>cmd.err &
pid=$!
running() { kill -0 "$pid" 2>/dev/null && ! grep -q '^[0-9]* ([^)]*) Z' "/proc/$pid/stat" 2>/dev/null; }

# in the phase: the simulate temp CSV exists, or the others have run for a second
if [ "$CASE" = simulate ]; then
  for _ in $(seq 300); do
    [ -n "$(find . -maxdepth 1 -name '.out.csv.tmp-*' -size +0 2>/dev/null)" ] && break
    running || break
    sleep 0.1
  done
else
  sleep 1
fi
if ! running; then
  fail "$CASE: ended before the signal (too short to test); stderr: $(head -c 600 cmd.err)"
  finish
fi

# the signal, then the time until the process is gone (ms)
start=$(date +%s%N)
kill "-$SIGNAL" "$pid"
stopped=0
for _ in $(seq 300); do
  running || { stopped=1; break; }
  sleep 0.02
done
stopped_ms=$(( ($(date +%s%N) - start) / 1000000 ))
if [ "$stopped" -eq 0 ]; then
  kill -KILL "$pid" 2>/dev/null
  fail "$CASE: still running 6 s after SIG$SIGNAL"
fi
wait "$pid"
rc=$?
echo "stopped ${stopped_ms} ms after SIG$SIGNAL"

# 1 s is the promise; the check allows for a loaded (or sanitized) test machine
[ "$stopped_ms" -le 5000 ] && pass "$CASE: stopped in ${stopped_ms} ms" || fail "$CASE: took ${stopped_ms} ms"
[ "$rc" -eq "$CODE" ] && pass "$CASE: exit $rc" || fail "$CASE: exit $rc, expected $CODE; stderr: $(head -c 600 cmd.err)"
contains "$CASE" cmd.err "ambient: stopped by SIG$SIGNAL before the output was complete; nothing written"
absent "$CASE" "$OUT"
no_temps "$CASE" .
finish
