# The Debian package as a group installs it: `cpack -G DEB` from this build, its Depends as
# `dpkg-deb -I` lists them, unpacked with `dpkg -x` into a fresh root outside the repository;
# there the unpacked ambient (clean environment, working directory in /tmp) renders an installed
# scene and runs `snapshot update` and `check`; the man page and bash completion are installed.
source "$(dirname "$0")/lib.sh"
need cpack
need dpkg-deb
need readelf

BUILD=$(cd "$(dirname "$AMBIENT")" && pwd)
run cpack 0 cpack -G DEB -B "$WORK/pkg" --config "$BUILD/CPackConfig.cmake"
DEB=$(ls "$WORK"/pkg/ambient_*.deb 2>/dev/null | head -1)
[ -n "$DEB" ] && pass "cpack: $DEB" || { fail "cpack: no .deb in $WORK/pkg: $(tail -5 cpack.out)"; finish; }

# the control file: the package, and the Debian runtime libraries ambient links
dpkg-deb -I "$DEB" > info.txt
contains info info.txt "Package: ambient"
# the package names of the Depends line, one a line
grep '^ Depends:' info.txt | sed 's/^ Depends://' | tr ',' '\n' | sed 's/^ *//; s/[ (].*//' > depends.txt
for dep in libosmesa6 libavcodec59 libavformat59 libavutil57 libpng16-16 libcairo2 libtomlplusplus3 libstb0 \
           libglfw3 libturbojpeg0 libstdc++6 libc6; do
  grep -qxF "$dep" depends.txt && pass "depends: $dep" || fail "depends: no $dep in $(grep Depends info.txt)"
done

# a fresh root and a working directory, both outside the repository and the build tree
OUTSIDE=$(mktemp -d /tmp/ambient-package.XXXXXX)
trap 'rm -rf "$OUTSIDE"' EXIT
ROOT=$OUTSIDE/root
dpkg -x "$DEB" "$ROOT"
BIN=$ROOT/usr/bin/ambient
SHARE=$ROOT/usr/share
for f in "$BIN" "$SHARE/ambient/scenes/beanie_passive.toml" "$SHARE/ambient/scenes/fig4_3_mass_ratio.toml" \
         "$SHARE/man/man1/ambient.1" "$SHARE/bash-completion/completions/ambient" \
         "$SHARE/doc/ambient/README.md" "$SHARE/doc/ambient/testing.md"; do
  [ -e "$f" ] && pass "installed: ${f#"$ROOT"}" || fail "not installed: ${f#"$ROOT"}"
done
readelf -d "$BIN" | grep -qiE 'rpath|runpath' && fail "the binary has an RPATH: $(readelf -d "$BIN" | grep -iE 'rpath|runpath')" || pass "no RPATH"

# the unpacked binary, with nothing of this machine's build in reach
# (a sanitized build keeps its sanitizer options: its leak suppressions for Mesa among them)
keep=()
for v in ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS; do [ -n "${!v:-}" ] && keep+=("$v=${!v}"); done
clean() { (cd "$OUTSIDE/work" && env -i PATH=/usr/bin:/bin HOME="$OUTSIDE" LANG=C.UTF-8 "${keep[@]}" "$@"); }
mkdir -p "$OUTSIDE/work"
run version 0 clean "$BIN" --version
run installed-render 0 clean "$BIN" render "$SHARE/ambient/scenes/beanie_passive.toml" -o still.png --at 2 --width 160 --height 90 -q
is_png "$OUTSIDE/work/still.png" && pass "render: still.png" || fail "render: no still.png"
cat > "$OUTSIDE/work/snapshots.toml" <<TOML
[[case]]
name = "passive"
scene = "$SHARE/ambient/scenes/beanie_passive.toml"
at = 3
width = 160
height = 90
[[case]]
name = "figure"
scene = "$SHARE/ambient/scenes/fig4_3_mass_ratio.toml"
width = 200
TOML
run installed-update 0 clean "$BIN" snapshot update snapshots.toml
contains installed-update installed-update.out "2 new, 0 changed, 0 unchanged"
run installed-check 0 clean "$BIN" snapshot check snapshots.toml --report report --junit junit.xml
contains installed-check installed-check.out "2 passed, 0 failed, 0 missing, 0 errors of 2 cases"
[ -f "$OUTSIDE/work/report/index.html" ] && pass "report written" || fail "no report"

# the man page (made from --help) and the completion
grep -q '^\.TH AMBIENT 1' "$SHARE/man/man1/ambient.1" && pass "man page header" || fail "man page: no .TH"
contains man "$SHARE/man/man1/ambient.1" ".SS snapshot check"
if command -v man >/dev/null 2>&1; then
  man -l "$SHARE/man/man1/ambient.1" 2>/dev/null | grep -q "snapshot" && pass "man -l renders it" || fail "man -l fails"
fi
words=$(PATH=$ROOT/usr/bin:$PATH bash -c 'source "$1"; COMP_WORDS=(ambient sn); COMP_CWORD=1; _ambient; echo "${COMPREPLY[*]}"' _ "$SHARE/bash-completion/completions/ambient")
[ "$words" = snapshot ] && pass "completion: sn -> snapshot" || fail "completion: sn -> '$words'"
words=$(PATH=$ROOT/usr/bin:$PATH bash -c 'source "$1"; COMP_WORDS=(ambient snapshot check --rep); COMP_CWORD=3; _ambient; echo "${COMPREPLY[*]}"' _ "$SHARE/bash-completion/completions/ambient")
[ "$words" = --report ] && pass "completion: --rep -> --report" || fail "completion: --rep -> '$words'"

finish
