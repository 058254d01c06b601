# Every key of a beanie scene and of a vortex scene (the key table, `ambient scene-keys
# --markdown`) set to extreme and malformed values through `ambient render --set KEY=VALUE`:
# each run ends with exit 0 (drawn), 2 (refused, naming the key) or 3 (the simulation failed),
# never a signal, 4 (an internal error) or another code; a refused run writes no file.
source "$(dirname "$0")/lib.sh"

# A run costs a process start (~0.1 s of CPU: 147 shared libraries), so not every value goes
# with every key. Each number (or integer) takes the values around its bounds, each array of
# numbers those in a pair, each other key a wrong type and "x"; then key i takes ROTATING[i mod 7] too, which are read
# the same way for every key of a type. Keys shared by both systems run in one scene only:
# [scene], [simulate], [render], [view] and [sweep] in the beanie scene, [figure] in the
# vortex scene (it has one); [[event]] in both, each with the keys of its kinds.
NUMBER=(1e39 -1e39 0 -1)
NUMBERS=('[1, 1]' '[1e39, -1e39]' '[0, -1]' 1e39)
OTHER=('"x"' 1e39)
ROTATING=(2e38 nan inf 1e308 '[1, 1]' '"x"' '')
SHARED_BEANIE="scene simulate render view sweep"
SHARED_VORTEX="figure figure.panel"
EVENT_BEANIE=" kind t duration target beanie fx fy "
EVENT_VORTEX=" kind t x y gamma alpha "

# "PREFIX KEY TYPE" lines of the keys SYSTEM walks: [platform] -> "platform. M number",
# [[beanie]] -> "beanie.1. m number" (an [[array]]'s first entry); TYPE: number, numbers, other
keys_of() {
  local skip events
  if [ "$1" = beanie ]; then skip=$SHARED_VORTEX events=$EVENT_BEANIE; else skip=$SHARED_BEANIE events=$EVENT_VORTEX; fi
  awk -v want="$1" -v skip=" $skip " -v events="$events" '
    /^## `/ { heading = $2; gsub(/`/, "", heading); systems = ""; next }
    systems == "" && /scenes\.$/ {
      if (/All scenes\.$/ || /Beanie and vortex scenes\.$/) systems = "beanie vortex"
      else if (/Beanie scenes\.$/) systems = "beanie"
      else systems = "vortex"
      next
    }
    /^\| `/ && index(systems, want) {
      split($0, cell, " \\| ")
      key = $2; gsub(/`/, "", key)
      path = heading; array = path ~ /^\[\[/
      gsub(/[][]/, "", path)
      if (index(skip, " " path " ")) next
      if (path == "event" && !index(events, " " key " ")) next
      type = cell[2] ~ /^(number|integer)$/ ? "number" : cell[2] == "array of numbers" ? "numbers" : "other"
      print path "." (array ? "1." : "") " " key " " type
    }' markdown.out
}

# the scene and the options of each system's runs: a still at t = 0.5 of a 1 s run at 64 x 48 px;
# the vortex scene's [figure] (a snapshot at t = 0 and t = 10) drawn 64 px wide
scene_beanie=$SRC/scenes/beanie_passive.toml
args_beanie=(--width 64 --height 48 --set simulate.t_end=1 --set render.at=0.5)
scene_vortex=$SRC/scenes/fig5_3_ejection_flow.toml
args_vortex=(--width 64 --set simulate.t_end=10)

# every run, a line "SYSTEM<tab>KEY<tab>VALUE" each
list_runs() {
  local system prefix key type value i=0
  for system in beanie vortex; do
    while read -r prefix key type; do
      local -n values=${type^^}
      for value in "${values[@]}" "${ROTATING[i % ${#ROTATING[@]}]}"; do
        printf '%s\t%s\t%s\n' "$system" "$prefix$key" "$value"
      done
      i=$((i + 1))
    done < <(keys_of "$system")
  done
}

# check_runs N: the runs of runs.N in the directory N/ (so two workers never share a file);
# each run's exit code to codes.N, each failed check to failures.N
check_runs() {
  local system key value rc scene
  mkdir -p "$1"
  while IFS=$'\t' read -r system key value; do
    local -n args="args_$system"
    scene="scene_$system"
    rm -f "$1/out.png"
    "$AMBIENT" render "${!scene}" -o "$1/out.png" --quiet "${args[@]}" --set "$key=$value" >"$1/run.out" 2>"$1/run.err"
    rc=$?
    echo "$rc" >>"codes.$1"
    local what="$system --set $key=$value: exit $rc"
    case $rc in
      0) is_png "$1/out.png" || echo "$what without a PNG" ;;
      2 | 3)
        [ -e "$1/out.png" ] && echo "$what but out.png was written"
        grep -qF -- "$key" "$1/run.err" || echo "$what, the message does not name the key: $(head -c 300 "$1/run.err")" ;;
      *) echo "$what (0, 2 or 3 expected): $(head -c 300 "$1/run.err")" ;;
    esac >>"failures.$1"
  done <"runs.$1"
}

run markdown 0 "$AMBIENT" scene-keys --markdown
# two workers, each on half the runs (a run is mostly the start of a process)
list_runs >runs.all
split -n l/2 -d -a 1 runs.all runs.
rm -f codes.* failures.*
touch failures.0 failures.1
check_runs 0 &
check_runs 1
wait
while read -r line; do fail "$line"; done < <(cat failures.0 failures.1)
runs=$(cat codes.0 codes.1 | wc -l)
[ "$runs" -eq "$(wc -l <runs.all)" ] && [ "$runs" -gt 500 ] || fail "$runs runs of $(wc -l <runs.all)"
no_temps worker-0 0
no_temps worker-1 1
pass "$runs runs, exit codes:$(cat codes.0 codes.1 | sort | uniq -c | awk '{printf " %s×%s", $1, $2}')"
finish
