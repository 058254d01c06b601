# `ambient snapshot check|update`: a manifest of small cases passes after `update`; a changed
# override fails with exit 1, the numbers, a diff image, a report and JUnit XML; a missing golden
# fails and says how to create it; a malformed manifest exits 2 at file:line; `update` tells
# new / changed / unchanged apart and writes only the cases named.
source "$(dirname "$0")/lib.sh"
need xmllint

mkdir -p suite
cat > suite/snapshots.toml <<TOML
[snapshot]
dir = "golden"
max_abs = 2
max_fraction = 0.0005

[[case]]
name = "passive_t2"
scene = "$SRC/scenes/beanie_passive.toml"
at = 2
width = 160
height = 90

[[case]]
name = "heavy_platform"
scene = "$SRC/scenes/beanie_passive.toml"
at = 5
width = 160
height = 90
set = ["platform.M=2"]

[[case]]
name = "mass_ratio_figure"
scene = "$SRC/scenes/fig4_3_mass_ratio.toml"
width = 200
max_abs = 3
reason = "antialiased text"
TOML

# before any golden: every case is missing, with the command that creates it
run missing 1 "$AMBIENT" snapshot check suite/snapshots.toml --out missing_out
contains missing missing.out "MISSING"
contains missing missing.out "ambient snapshot update suite/snapshots.toml --only passive_t2"
contains missing missing.out "0 passed, 0 failed, 3 missing"
is_png missing_out/passive_t2.actual.png && pass "missing: actual image written" || fail "missing: no actual image"

# update writes them all as new, then a second update changes nothing
run update 0 "$AMBIENT" snapshot update suite/snapshots.toml
contains update update.out "new"
contains update update.out "3 new, 0 changed, 0 unchanged"
for n in passive_t2 heavy_platform mass_ratio_figure; do
  is_png suite/golden/$n.png && pass "update: golden $n.png" || fail "update: no golden $n.png"
done
run update-again 0 "$AMBIENT" snapshot update suite/snapshots.toml
contains update-again update-again.out "0 new, 0 changed, 3 unchanged"
no_temps update suite/golden

# now everything passes, with JUnit counting three passing testcases
run pass 0 "$AMBIENT" snapshot check suite/snapshots.toml --junit pass.xml -j 2
contains pass pass.out "3 passed, 0 failed, 0 missing, 0 errors of 3 cases"
[ "$(grep -c '^pass ' pass.out)" = 3 ] && pass "pass: three pass lines" || fail "pass: $(cat pass.out)"
absent pass snapshot-out

# a changed override fails with exit 1, the numbers, the actual and diff images, a report
sed -i 's/platform.M=2/platform.M=3/' suite/snapshots.toml
run changed 1 "$AMBIENT" snapshot check suite/snapshots.toml --report report --junit changed.xml
contains changed changed.out "FAIL      heavy_platform"
contains changed changed.out "pixels"
contains changed changed.out "PSNR"
contains changed changed.out "2 passed, 1 failed, 0 missing, 0 errors of 3 cases"
is_png report/heavy_platform.actual.png && pass "changed: actual image" || fail "changed: no actual image"
is_png report/heavy_platform.diff.png && pass "changed: diff image" || fail "changed: no diff image"
[ "$(png_size report/heavy_platform.diff.png)" = 160x90 ] && pass "changed: diff 160x90" || fail "changed: diff $(png_size report/heavy_platform.diff.png)"
absent changed report/passive_t2.actual.png
contains report report/index.html 'data-status="FAIL"'
contains report report/index.html "platform.M=3"
contains report report/index.html "data:image/png;base64,"
[ "$(grep -o 'class="expected"' report/index.html | wc -l)" -ge 1 ] && pass "report: expected image" || fail "report: no expected image"
no_temps changed report

# the JUnit XML: schema-valid, three testcases, one failure carrying the numbers
junit_ok() {
  if xmllint --noout --schema "$SRC/tests/cli/junit.xsd" "$2" 2>"$1.xmllint"; then pass "$1: $2 valid"; else fail "$1: $(cat "$1.xmllint")"; fi
}
junit_ok pass pass.xml
junit_ok changed changed.xml
count() { xmllint --xpath "$1" "$2" 2>/dev/null; }
[ "$(count 'count(//testsuite/testcase)' changed.xml)" = 3 ] && pass "junit: 3 testcases" || fail "junit: testcases $(count 'count(//testcase)' changed.xml)"
[ "$(count 'count(//testcase/failure)' changed.xml)" = 1 ] && pass "junit: 1 failure" || fail "junit: failures"
[ "$(count 'string(//testsuite/@failures)' changed.xml)" = 1 ] && pass "junit: failures=1" || fail "junit: failures attribute"
[ "$(count 'string(//testsuite/@tests)' changed.xml)" = 3 ] && pass "junit: tests=3" || fail "junit: tests attribute"
[ "$(count 'count(//failure)' pass.xml)" = 0 ] && pass "junit: no failure when passing" || fail "junit: failure in pass.xml"
count 'string(//testcase[@name="heavy_platform"]/failure/@message)' changed.xml | grep -q "PSNR" &&
  pass "junit: failure message has the numbers" || fail "junit: failure message"

# update --only NAME writes that golden alone, and says it changed
cp suite/golden/passive_t2.png before_t2.png
run update-only 0 "$AMBIENT" snapshot update suite/snapshots.toml --only heavy_platform
contains update-only update-only.out "changed   heavy_platform"
contains update-only update-only.out "0 new, 1 changed, 0 unchanged"
cmp -s before_t2.png suite/golden/passive_t2.png && pass "update-only: other goldens untouched" || fail "update-only: passive_t2 rewritten"
run after-update 0 "$AMBIENT" snapshot check suite/snapshots.toml
run only-typo 2 "$AMBIENT" snapshot update suite/snapshots.toml --only heavy_platfrom
contains only-typo only-typo.err "did you mean 'heavy_platform'"

# a deleted golden: missing, with the way to create it
rm suite/golden/passive_t2.png
run deleted 1 "$AMBIENT" snapshot check suite/snapshots.toml --only passive_t2 --out deleted_out
contains deleted deleted.out "no golden suite/golden/passive_t2.png; create it with: ambient snapshot update suite/snapshots.toml --only passive_t2"

# a case whose override the scene refuses: an error line, exit 2 (bad input)
cat > bad_set.toml <<TOML
[[case]]
name = "bad"
scene = "$SRC/scenes/beanie_passive.toml"
width = 160
height = 90
set = ["platform.mass=2"]
TOML
run bad-set 2 "$AMBIENT" snapshot check bad_set.toml --out bad_out
contains bad-set bad-set.out "ERROR"
contains bad-set bad-set.out "did you mean"

# malformed manifests: exit 2, file:line:col, nothing written
bad() {
  local name=$1 want=$2
  printf '%b' "$3" > "$name.toml"
  run "$name" 2 "$AMBIENT" snapshot check "$name.toml" --report "${name}_report" --junit "$name.xml"
  contains "$name" "$name.err" "$want"
  absent "$name" "${name}_report"
  absent "$name" "$name.xml"
}
bad syntax "syntax.toml:2:" '[[case]]\nname = = "x"\n'
bad unknown-key "unknown-key.toml:3:1: unknown key 'scen' in [[case]] 1 (did you mean 'scene'?)" \
  "[[case]]\nname = \"x\"\nscen = \"a.toml\"\n"
bad unknown-section "unknown-section.toml:1:2: unknown section or key 'snapshots' (did you mean 'snapshot'?)" \
  "[snapshots]\ndir = \"g\"\n[[case]]\nname = \"x\"\nscene = \"$SRC/scenes/beanie_passive.toml\"\n"
bad no-scene-file "no-scene-file.toml:3:9: case 'x': scene file 'nowhere.toml' not found" \
  "[[case]]\nname = \"x\"\nscene = \"nowhere.toml\"\n"
bad wrong-type "wrong-type.toml:4:9: 'width' in [[case]] 1 must be a whole number" \
  "[[case]]\nname = \"x\"\nscene = \"$SRC/scenes/beanie_passive.toml\"\nwidth = \"wide\"\n"
bad range "range.toml:2:11: 'max_abs' in [snapshot] is 300, outside 0..255" \
  "[snapshot]\nmax_abs = 300\n[[case]]\nname = \"x\"\nscene = \"$SRC/scenes/beanie_passive.toml\"\n"
bad duplicate "duplicate.toml:5:8: case name 'x' is used twice" \
  "[[case]]\nname = \"x\"\nscene = \"$SRC/scenes/beanie_passive.toml\"\n[[case]]\nname = \"x\"\nscene = \"$SRC/scenes/beanie_passive.toml\"\n"
bad no-reason "no-reason.toml:1:1: case 'x' sets its own max_abs/max_fraction: say why with reason" \
  "[[case]]\nname = \"x\"\nscene = \"$SRC/scenes/beanie_passive.toml\"\nmax_fraction = 0.01\n"
bad no-cases "no-cases.toml:1:1: the manifest has no [[case]]" "[snapshot]\ndir = \"g\"\n"
run no-manifest 2 "$AMBIENT" snapshot check nowhere.toml
contains no-manifest no-manifest.err "nowhere.toml: manifest not found"
run no-subcommand 2 "$AMBIENT" snapshot suite/snapshots.toml

# SIGTERM during a check: the workers are stopped, exit 143 within seconds, no temporary file
# left (renders go to $TMPDIR, images of failures to --out)
mkdir -p slow/tmp
for i in 1 2 3 4 5 6; do
  printf '[[case]]\nname = "sweep%d"\nscene = "%s"\n' "$i" "$SRC/scenes/fig3_5_frequency_response.toml"
done > slow/slow.toml
TMPDIR=$PWD/slow/tmp "$AMBIENT" snapshot check slow/slow.toml --out slow/out --report slow/report >slow/check.out 2>slow/check.err &
pid=$!
sleep 1
t0=$(date +%s%N)
kill -TERM "$pid"
wait "$pid"
rc=$?
ms=$((($(date +%s%N) - t0) / 1000000))
[ "$rc" = 143 ] && pass "sigterm: exit 143" || fail "sigterm: exit $rc: $(cat slow/check.err)"
[ "$ms" -lt 5000 ] && pass "sigterm: stopped in $ms ms" || fail "sigterm: took $ms ms"
left=$(find slow/tmp slow/out slow/report -type f 2>/dev/null)
[ -z "$left" ] && pass "sigterm: nothing left behind" || fail "sigterm: left $left"
pgrep -f "slow/tmp/.ambient-snapshot" >/dev/null && fail "sigterm: workers still running" || pass "sigterm: no worker left"

finish
