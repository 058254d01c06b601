# Sizes that multiply are refused up front (exit 2 within seconds, the key and the limit named,
# nothing written): frames, sweep points, figure runs, CSV rows.
source "$(dirname "$0")/lib.sh"
FIG35=$SRC/scenes/fig3_5_frequency_response.toml

# refused ARGS...: exit 2 in under 10 s, nothing written to out.*
refused() {
  local name=$1
  shift
  run "$name" 2 timeout 10 "$AMBIENT" "$@"
  absent "$name" out.mp4
  absent "$name" out.png
  absent "$name" out.csv
  no_temps "$name" .
}

# the mutation run's hang: minutes of sampling and growing memory before the limit
refused duration render "$SCENE" -o out.mp4 --set render.duration=999999
contains duration duration.err "--set render.duration=999999: 'duration' in [render] is 999999 s: 29999971 frames at 30 fps, more than the 100000 frames ambient renders"
# beyond that, the bound of every time
refused duration-bound render "$SCENE" -o out.mp4 --set render.duration=99999999999
contains duration-bound duration-bound.err "--set render.duration=99999999999: 'duration' in [render] must be at most 1e6 (got 1e+11)"
refused duration-still render "$SCENE" -o out.png --at 1 --set render.duration=999999
contains duration-still duration-still.err "more than the 100000 frames ambient renders"

# in a file, the message is located at the key
sed 's/^duration = .*/duration = 5000.0/' "$SCENE" > long.toml
refused duration-file render long.toml -o out.mp4
contains duration-file duration-file.err "long.toml:30:1: 'duration' in [render] is 5000 s: 150001 frames at 30 fps, more than the 100000 frames ambient renders"

# without a duration the video plays t_end: the message says to set one
refused t_end render "$SCENE" -o out.mp4 --set render.duration=0 --set simulate.t_end=1e6
contains t_end t_end.err "[simulate] t_end = 1000000 s plays as 30000001 frames at 30 fps, more than the 100000 frames ambient renders: set 'duration' in [render] (s of video)"

refused sweep-seconds render "$FIG35" --sweep -o out.mp4 --set render.sweep_seconds=999999
contains sweep-seconds sweep-seconds.err "--set render.sweep_seconds=999999: 'sweep_seconds' in [render] is 999999 s: 29999970 frames per sweep value at 30 fps, more than the 100000 frames ambient renders"

# render --sweep: values times sweep_seconds of frames each
refused sweep-frames render "$FIG35" --sweep -o out.mp4 --set render.sweep_seconds=3000
contains sweep-frames sweep-frames.err "--sweep: 71 sweep values of 90000 frames each ([render] sweep_seconds) make 6390000 frames, more than the 100000 frames ambient renders"

refused sweep-points sweep "$FIG35" --csv out.csv --set "sweep.linspace=[0.1, 2.0, 20000]"
contains sweep-points sweep-points.err "--set sweep.linspace=[0.1, 2.0, 20000]: 'linspace' in [sweep] has 20000 points, more than the 10000 a sweep may have (each is a whole run)"

values="[$(seq -s, 1 1001)]"
refused family render "$SRC/scenes/fig3_7_heading.toml" -o out.png --set "figure.panel.1.values=$values"
contains family family.err "'values' has 1001 entries, more than the 1000 runs a panel's family may have"

# vortices: every step costs their number squared
refused ejections render "$SRC/scenes/fig5_1_shedding.toml" -o out.mp4 --set ejection.count=100000
contains ejections ejections.err "--set ejection.count=100000: 'count' in [ejection] must be between 0 and 2000 (got 100000)"

refused rows simulate "$SCENE" --csv out.csv --every 1e-9
contains rows rows.err "--every 1e-09 over [simulate] t_end = 30 s gives 3e+10 rows, more than the 10000000 rows ambient writes: use a larger --every"
finish
