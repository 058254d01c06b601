# Messages that used to mislead (issue 14): each names what the user typed and what is wrong,
# exits 2 and writes nothing.
source "$(dirname "$0")/lib.sh"

# a reversed --frames range says it is reversed, not "outside the scene's frames"
run frames-reversed 2 "$AMBIENT" render "$SCENE" -o reversed/ --frames 60:10
contains frames-reversed frames-reversed.err "--frames 60:10 is reversed or empty: A:B renders frames A..B-1, so A must be less than B (e.g. --frames 10:60)"
absent frames-reversed reversed

# a render option's bad value names the option typed, not the --set it becomes
run width-zero 2 "$AMBIENT" render "$SCENE" -o zero.png --width 0
contains width-zero width-zero.err "ambient: --width 0: 'width' in [render] must be between 16 and 8192 (got 0)"
if grep -qF -- "--set" width-zero.err; then fail "width-zero: speaks of --set"; else pass "width-zero: no --set"; fi
run set-width 2 "$AMBIENT" render "$SCENE" -o zero.png --set render.width=0
contains set-width set-width.err "--set render.width=0:"
absent width-zero zero.png

# mistyped subcommands and options get a "did you mean"
run rendr 2 "$AMBIENT" rendr "$SCENE" -o rendr.png
contains rendr rendr.err "ambient: unknown command 'rendr' (did you mean 'render'?)"
run widht 2 "$AMBIENT" render "$SCENE" -o widht.png --widht 300
contains widht widht.err "ambient: unknown option '--widht' (did you mean '--width'?)"
absent suggest rendr.png
absent suggest widht.png

# a directory given as the scene
mkdir -p adir
run directory 2 "$AMBIENT" render adir -o dir.png
contains directory directory.err "ambient: adir: is a directory, not a scene file (give a .toml file)"
absent directory dir.png

# a single-bracket [figure.panel] is told the full [[figure.panel]]
printf '[scene]\n[[beanie]]\nm = 1\n[figure]\n[figure.panel]\nkind = "paths"\n' > panel.toml
run panel 2 "$AMBIENT" render panel.toml -o panel.png
contains panel panel.err "'panel' must be an array of tables ([[figure.panel]])"
absent panel panel.png

# a TOML syntax error: file:line:col, then the line with a caret under the column
printf '[scene]\n[[beanie]]\nm = = 1\n' > syntax.toml
run syntax 2 "$AMBIENT" render syntax.toml -o syntax.png
contains syntax syntax.err "syntax.toml:3:5:"
contains syntax syntax.err "  m = = 1"
contains syntax syntax.err "      ^"
absent syntax syntax.png
finish
