# --version prints the project's version; --help of every subcommand exits 0 and lists its
# options; a missing or unknown subcommand or option is exit 2.
source "$(dirname "$0")/lib.sh"

# the version is the one in the top-level CMakeLists.txt
want=$(sed -n 's/^project(ambient VERSION \([0-9.]*\).*/\1/p' "$SRC/CMakeLists.txt")
run version 0 "$AMBIENT" --version
if [ -n "$want" ] && [ "$(cat version.out)" = "ambient $want" ]; then
  pass "version: ambient $want"
else
  fail "version: printed '$(cat version.out)', expected 'ambient $want'"
fi

run help 0 "$AMBIENT" --help
for sub in render simulate sweep view serve compare bench scene-keys; do
  contains help help.out "$sub"
done

# each subcommand's help names its own options
check_help() {
  local sub=$1
  shift
  run "help-$sub" 0 "$AMBIENT" "$sub" --help
  for option in "$@"; do contains "help-$sub" "help-$sub.out" "$option"; done
}
check_help render --output --at --width --height --fps --frames --crf --preset --set
check_help simulate --csv --every --set
check_help sweep --csv --jobs --set
check_help view --set --paused --exit-after --screenshot Space F1 Tab wheel
check_help serve --set --port --bind --token --out --paused "ssh -L 8080:localhost:8080" Space
check_help compare --diff --max-abs --max-fraction
check_help bench --frames --width --scene
check_help scene-keys --markdown

# what is not a command
run no-subcommand 2 "$AMBIENT"
run unknown-subcommand 2 "$AMBIENT" rendr "$SCENE"
run unknown-option 2 "$AMBIENT" render "$SCENE" -o x.png --widht 10
run missing-output 2 "$AMBIENT" render "$SCENE"
absent unknown-option x.png
finish
