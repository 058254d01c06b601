# What `ambient render` refuses for .pdf and .svg: a scene without [figure], and options that
# only make sense for raster pictures. Exit 2, the reason, nothing written.
source "$(dirname "$0")/lib.sh"
FIG=$SRC/scenes/fig4_3_mass_ratio.toml

for ext in pdf svg; do
  run "no-figure-$ext" 2 "$AMBIENT" render "$SCENE" -o "out/scene.$ext"
  contains "no-figure-$ext" "no-figure-$ext.err" \
    "has no [figure] section: .pdf and .svg are for figures; render this scene to a .png still or a .mp4 video"
  absent "no-figure-$ext" "out/scene.$ext"
done
run at 2 "$AMBIENT" render "$FIG" -o out/at.pdf --at 1
contains at at.err "--at does not apply to a .pdf or .svg figure (use a .png or .mp4)"
absent at out/at.pdf
run frames 2 "$AMBIENT" render "$FIG" -o out/frames.svg --frames 0:2
contains frames frames.err "--frames does not apply to a .pdf or .svg figure (use a .png or .mp4)"
absent frames out/frames.svg
run unknown 2 "$AMBIENT" render "$FIG" -o out/fig.eps
contains unknown unknown.err "a .png still, a .pdf or .svg figure, or a directory ending in '/'"
no_temps all .
[ -d out ] && no_temps out out
finish
