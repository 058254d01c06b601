# `ambient simulate --csv`: the documented header, one row per --every seconds from 0 to
# t_end inclusive, finite numbers, and per-beanie columns for every beanie.
source "$(dirname "$0")/lib.sh"

# header_of FILE: the first line; rows_of FILE: data lines; column FILE N: the N-th column
header_of() { head -n 1 "$1"; }
rows_of() { tail -n +2 "$1" | wc -l | tr -d ' '; }
column() { tail -n +2 "$1" | cut -d, -f"$2" | tr '\n' ' ' | sed 's/ $//'; }
# all_finite FILE: every data cell parses as a finite number
all_finite() {
  tail -n +2 "$1" | awk -F, '{ for (i = 1; i <= NF; ++i) if ($i !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/) bad = 1 }
                             END { exit bad }'
}
expect_eq() {
  if [ "$2" = "$3" ]; then pass "$1: $2"; else fail "$1: got '$2', expected '$3'"; fi
}

one="t,xp,yp,x1,y1,theta1,phi1,xi1,J_LT1,J_RW1,J_X,J_Y,energy,constraint_residual,xw1,yw1"

# --every 0.5 over 3 s: t = 0, 0.5, ..., 3
run every 0 "$AMBIENT" simulate "$SCENE" --csv every.csv --every 0.5 --set simulate.t_end=3
expect_eq every-header "$(header_of every.csv)" "$one"
expect_eq every-rows "$(rows_of every.csv)" 7
expect_eq every-t "$(column every.csv 1)" "0 0.5 1 1.5 2 2.5 3"
all_finite every.csv && pass "every: finite numbers" || fail "every: a cell is not a finite number"
# the scene's initial state is the first row: rotor angle phi = 1 rad, at rest
expect_eq every-phi0 "$(sed -n 2p every.csv | cut -d, -f7)" 1
expect_eq every-xi0 "$(sed -n 2p every.csv | cut -d, -f8)" 0

# a step that does not divide t_end: the last row is the last whole step
run uneven 0 "$AMBIENT" simulate "$SCENE" --csv uneven.csv --every 0.7 --set simulate.t_end=3
expect_eq uneven-t "$(column uneven.csv 1)" "0 0.7 1.4 2.1 2.8"

# the default step is 0.1 s
run default 0 "$AMBIENT" simulate "$SCENE" --csv default.csv --set simulate.t_end=2
expect_eq default-rows "$(rows_of default.csv)" 21

# two beanies: seven columns each, numbered from 1; --set reaches the second one
cat > two.toml <<'TOML'
[scene]
system = "beanie"
[platform]
M = 2
[[beanie]]
phi = 0.5
[[beanie]]
y = 2
phi = -0.5
[simulate]
t_end = 1
TOML
run two 0 "$AMBIENT" simulate two.toml --csv two.csv --every 0.25 --set beanie.2.phi=0.25
two_header="t,xp,yp"
for i in 1 2; do
  for c in x y theta phi xi J_LT J_RW; do two_header+=",$c$i"; done
done
two_header+=",J_X,J_Y,energy,constraint_residual,xw1,yw1,xw2,yw2"
expect_eq two-header "$(header_of two.csv)" "$two_header"
expect_eq two-rows "$(rows_of two.csv)" 5
expect_eq two-phi2 "$(sed -n 2p two.csv | cut -d, -f14)" 0.25
expect_eq two-y2 "$(sed -n 2p two.csv | cut -d, -f12)" 2
# world positions: xw{i} = xp + x{i}, yw{i} = yp + y{i} in every row (to the printed digits)
world_ok() {  # FILE XP YP X Y XW YW (column numbers)
  tail -n +2 "$1" | awk -F, -v xp="$2" -v yp="$3" -v x="$4" -v y="$5" -v xw="$6" -v yw="$7" '
    { ex = $xp + $x - $xw; ey = $yp + $y - $yw; if (ex < 0) ex = -ex; if (ey < 0) ey = -ey
      s = ($xw < 0 ? -$xw : $xw) + ($yw < 0 ? -$yw : $yw) + 1
      if (ex > 1e-8 * s || ey > 1e-8 * s) bad = 1 }
    END { exit bad }'
}
world_ok two.csv 2 3 4 5 22 23 && pass "two: xw1, yw1 = platform + relative" || fail "two: xw1/yw1 are not xp + x1, yp + y1"
world_ok two.csv 2 3 11 12 24 25 && pass "two: xw2, yw2 = platform + relative" || fail "two: xw2/yw2 are not xp + x2, yp + y2"
# the platform recoils (M = 2), so world and relative positions differ
[ "$(tail -n 1 two.csv | cut -d, -f2)" != 0 ] && pass "two: the platform moved" || fail "two: xp stayed 0"

# --csv - writes the same table to standard output, and no file named "-"
run stdout 0 "$AMBIENT" simulate two.toml --csv - --every 0.25 --set beanie.2.phi=0.25
if cmp -s stdout.out two.csv; then pass "stdout: same table as --csv two.csv"; else fail "stdout: differs from two.csv: $(head -c 300 stdout.out)"; fi
absent stdout ./-
no_temps all .
finish
