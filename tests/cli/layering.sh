# The layers of src/ include only the layers below them, and nothing includes in a circle.
# Every folder of src/ is a layer with a rank (the order of the architecture, lowest first);
# a file may include its own layer's files and those of a lower rank, never a higher or an
# equal one (siblings such as window/ and web/ share nothing). src/systems/ (one folder a
# system) may include sim, scene, viz and study only. A folder with no rank fails: a new layer
# is placed in the order here. Then no two headers may include each other, directly or
# through others (tsort finds the loop). The checker is first run on two planted trees, one
# with an upward include and one with a loop, so it is shown to fail where it must.
source "$(dirname "$0")/lib.sh"

# the order: sim -> scene -> image/font -> viz -> render -> vector -> output -> study
# (-> systems) -> pipeline -> viewer -> frontend -> window/web -> bench -> app
declare -A RANK=([sim]=10 [scene]=20 [image]=30 [font]=30 [viz]=40 [render]=50 [vector]=60 [output]=70
                 [study]=80 [systems]=85 [pipeline]=90 [viewer]=100 [frontend]=110 [window]=120 [web]=120
                 [bench]=130 [app]=140)
declare -A ONLY=([systems]="sim scene viz study")

# the quoted includes of every source file below DIR, as "FILE INCLUDED" (paths below DIR)
includes() {
  local dir=$1
  (cd "$dir" && grep -rHoE '^[[:space:]]*#[[:space:]]*include[[:space:]]+"[^"]+"' --include='*.h' --include='*.cpp' . |
    sed -E 's|^\./||; s|:[[:space:]]*#[[:space:]]*include[[:space:]]+"| |; s|"$||')
}

# check_tree DIR: prints one line per include across layers that breaks the order, per
# folder without a rank and per include loop of headers; prints nothing for a sound tree
check_tree() {
  local dir=$1 file inc from to
  for from in $(cd "$dir" && ls -d */ | tr -d /); do
    [ -n "${RANK[$from]:-}" ] || echo "src/$from/ is no known layer: give it a place in the order (tests/cli/layering.sh)"
  done
  while read -r file inc; do
    from=${file%%/*}
    to=${inc%%/*}
    # an include of the layer's own files, or of no layer (a system or library header)
    [ "$to" = "$inc" ] && continue
    [ "$from" = "$to" ] && continue
    [ -d "$dir/$to" ] || continue
    [ -n "${RANK[$from]:-}" ] && [ -n "${RANK[$to]:-}" ] || continue
    if [ -n "${ONLY[$from]:-}" ]; then
      [[ " ${ONLY[$from]} " == *" $to "* ]] || echo "$file includes $inc: $from/ may include only ${ONLY[$from]}"
    elif [ "${RANK[$to]}" -ge "${RANK[$from]}" ]; then
      echo "$file includes $inc: $to/ is not below $from/"
    fi
  done < <(includes "$dir")
  # header loops: tsort names the headers of each loop on stderr
  includes "$dir" | awk '$1 ~ /\.h$/ { print $1, $2 }' | tsort 2>&1 >/dev/null | grep -v '^tsort: -: input contains a loop:' |
    sed -E 's|^tsort: ||; s|^|include loop through |'
}

# plant FILE TEXT: one file of a planted tree
plant() {
  mkdir -p "$(dirname "$1")"
  printf '%s\n' "$2" > "$1"
}

# an upward include, a system that includes render/, an unknown folder (and sound includes
# beside them); then a loop of three headers
plant up/sim/a.h '#include "viewer/b.h"'
plant up/viewer/b.h '#include "sim/c.h"'
plant up/sim/c.h '#include <vector>'
plant up/systems/spring/d.h '#include "render/e.h"'
plant up/render/e.h '#include "viz/f.h"'
plant up/viz/f.h ''
plant up/gadgets/g.h ''
plant loop/scene/x.h '#include "scene/y.h"'
plant loop/scene/y.h '#include "scene/z.h"'
plant loop/scene/z.h '#include "scene/x.h"'
up=$(check_tree up)
echo "$up" | grep -q '^sim/a.h includes viewer/b.h' && pass "a planted upward include is found" ||
  fail "the planted sim/a.h -> viewer/b.h is not found: $up"
echo "$up" | grep -q '^systems/spring/d.h includes render/e.h' && pass "a planted system that includes render/ is found" ||
  fail "the planted systems/spring/d.h -> render/e.h is not found: $up"
echo "$up" | grep -q 'src/gadgets/ is no known layer' && pass "a folder with no place in the order is found" ||
  fail "the planted gadgets/ is not found: $up"
[ "$(echo "$up" | grep -c .)" = 3 ] && pass "the planted tree has its three faults and no other (render/ -> viz/ is sound)" ||
  fail "the planted tree gave other faults than its three: $up"
loop=$(check_tree loop)
echo "$loop" | grep -q 'include loop through scene/' && pass "a planted loop of three headers is found" ||
  fail "the planted loop scene/x.h -> y.h -> z.h -> x.h is not found: $loop"

# the real tree
real=$(check_tree "$SRC/src")
if [ -z "$real" ]; then
  pass "src/: $(cd "$SRC/src" && ls -d */ | wc -l) layers, $(includes "$SRC/src" | wc -l) includes, none upward, no loop"
else
  fail "src/ breaks the layering:"
  echo "$real" >&2
fi
finish
