# Colour names in scenes (issue 14): CSS/X11 names and matplotlib's tab10 draw exactly as their
# #rrggbb values; a near-miss name is refused with a "did you mean".
source "$(dirname "$0")/lib.sh"

still() {  # NAME BACKGROUND: a small still of the beanie alone (no plate) on that background
  run "$1" 0 "$AMBIENT" render "$SCENE" -o "$1.png" --at 1 --width 160 --height 90 -q \
    --set "view.background=\"$2\"" --set 'view.layers=["beanie"]' 
}
still red red
still red-hex '#ff0000'
still tab-blue tab:blue
still tab-blue-hex '#1f77b4'
still steelblue SteelBlue
still steelblue-hex '#4682b4'
run same-red 0 "$AMBIENT" compare red-hex.png red.png --max-abs 0
run same-tab 0 "$AMBIENT" compare tab-blue-hex.png tab-blue.png --max-abs 0
run same-steel 0 "$AMBIENT" compare steelblue-hex.png steelblue.png --max-abs 0
# the names matter: red is not tab:blue
run differ 1 "$AMBIENT" compare red.png tab-blue.png

run near-miss 2 "$AMBIENT" render "$SCENE" -o miss.png --set 'view.background="tab:blu"'
contains near-miss near-miss.err "'background' in [view]: unknown colour name 'tab:blu' (did you mean 'tab:blue'?)"
run not-colour 2 "$AMBIENT" render "$SCENE" -o miss.png --set 'view.background="zzzzzzzz"'
contains not-colour not-colour.err "must be a colour: a name (\"red\", \"tab:blue\"), \"#rrggbb\""
absent colours miss.png
finish
