# Keys and options that used to be accepted and ignored (issue 14): each now acts or is
# refused with a message naming it (exit 2, nothing written).
source "$(dirname "$0")/lib.sh"
TINY=$SRC/tests/cli/sweep_tiny.toml

# two labelled beanies: the labels name the paths panel's series and the overlay's lines
two_beanies() {  # $1: label line of beanie 1, $2: of beanie 2
  printf '[scene]\n[platform]\nM = 1\n[[beanie]]\nm = 1\nphi = 1\n%s\n[[beanie]]\nm = 1\nphi = -1\ny = 3\n%s\n' "$1" "$2"
  printf '[simulate]\nt_end = 2\n[render]\nwidth = 320\nheight = 180\n[view]\nlayers = ["beanie", "overlay"]\n'
}
two_beanies 'label = "lead"' 'label = "wing"' > labelled.toml
two_beanies '' '' > unlabelled.toml
printf '[figure]\nwidth_in = 3\nheight_in = 2\ndpi = 80\n[[figure.panel]]\nkind = "paths"\n' > paths.toml
cat labelled.toml paths.toml > labelled_fig.toml
run label-data 0 "$AMBIENT" render labelled_fig.toml -o labelled_fig.png --data labelled.csv -q
contains label-data labelled.csv "lead"
contains label-data labelled.csv "wing"
if grep -qF "beanie 1" labelled.csv; then fail "label-data: still says 'beanie 1'"; else pass "label-data: no 'beanie 1'"; fi
run label-still 0 "$AMBIENT" render labelled.toml -o labelled.png --at 1 -q
run unlabel-still 0 "$AMBIENT" render unlabelled.toml -o unlabelled.png --at 1 -q
# the overlay is the only layer with text: the labels must change the picture
run label-overlay 1 "$AMBIENT" compare unlabelled.png labelled.png

# view.frame = "body" is not drawn for beanie scenes: refused, naming the frames it has
run body 2 "$AMBIENT" render "$SCENE" -o body.png --set view.frame=body
contains body body.err "--set view.frame=body: frame = \"body\" in [view] is not drawn for beanie scenes (their frames: world, platform)"
absent body body.png

# --data on a scene without [figure]
run data-nofig 2 "$AMBIENT" render "$SCENE" -o nofig.png --data nofig.csv
contains data-nofig data-nofig.err "--data writes the data of a [figure]: $SCENE has no [figure] section"
absent data-nofig nofig.png
absent data-nofig nofig.csv

# --width and --height together on a figure, whose aspect is fixed: refused unless they keep it
run fig-size 2 "$AMBIENT" render labelled_fig.toml -o size.png --width 640 --height 360
contains fig-size fig-size.err "--width 640 --height 360: a [figure] keeps the aspect of its width_in x height_in (3 x 2 in): give --width or --height alone, or both in that aspect"
absent fig-size size.png
run fig-size-svg 2 "$AMBIENT" render labelled_fig.toml -o size.svg --width 640 --height 360
contains fig-size-svg fig-size-svg.err "give --width or --height alone, or both in that aspect"
absent fig-size-svg size.svg
run fig-width 0 "$AMBIENT" render labelled_fig.toml -o width.png --width 300 -q
[ "$(png_size width.png)" = "300x200" ] && pass "fig-width: 300x200" || fail "fig-width: $(png_size width.png), expected 300x200"
run fig-both 0 "$AMBIENT" render labelled_fig.toml -o both.png --width 300 --height 200 -q
[ "$(png_size both.png)" = "300x200" ] && pass "fig-both: 300x200" || fail "fig-both: $(png_size both.png), expected 300x200"

# --at outside [0, t_end]
run at-negative 2 "$AMBIENT" render "$SCENE" -o neg.png --at -1
contains at-negative at-negative.err "--at -1: the simulated time must be >= 0 s"
run at-late 2 "$AMBIENT" render "$SCENE" -o late.png --at 100
contains at-late at-late.err "--at 100: after the scene's end, t_end = 30 s (simulate longer with --set simulate.t_end=100)"
absent at neg.png
absent at late.png

# --every 0 is refused like --every -1
run every-zero 2 "$AMBIENT" simulate "$SCENE" --csv every.csv --every 0
contains every-zero every-zero.err "--every must be > 0 (seconds between rows)"
absent every-zero every.csv

# a sweep whose parameter does not act (omega on a free platform) warns; a driven one does not
run sweep-free 0 "$AMBIENT" sweep "$TINY" --csv free.csv --set platform.drive=free -q
contains sweep-free sweep-free.err "warning: every value of platform.omega gives the same result: platform.omega has no effect on this scene"
run sweep-servo 0 "$AMBIENT" sweep "$TINY" --csv servo.csv -q
if grep -qF "warning" sweep-servo.err; then fail "sweep-servo: warns: $(cat sweep-servo.err)"; else pass "sweep-servo: no warning"; fi
finish
