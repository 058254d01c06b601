# `ambient compare`: exit 0 within tolerance, 1 beyond it (with the numbers), 2 for an input
# that is missing or not a PNG; --diff writes a difference image of the same size.
source "$(dirname "$0")/lib.sh"

small=(--width 160 --height 90 -q)
run render-a 0 "$AMBIENT" render "$SCENE" -o a.png --at 2 "${small[@]}"
run render-b 0 "$AMBIENT" render "$SCENE" -o b.png --at 20 "${small[@]}"
run render-c 0 "$AMBIENT" render "$SCENE" -o c.png --at 2 --width 200 --height 90 -q

# an image matches itself exactly
run same 0 "$AMBIENT" compare a.png a.png --diff same_diff.png
contains same same.out "PASS"
contains same same.out "0 of 14400 pixels"

# different images fail and report the numbers; the diff image has the same size
run differ 1 "$AMBIENT" compare a.png b.png --diff diff.png
contains differ differ.out "FAIL"
contains differ differ.out "max "
contains differ differ.out "PSNR"
is_png diff.png && pass "differ: diff.png is a PNG" || fail "differ: no diff.png"
[ "$(png_size diff.png)" = 160x90 ] && pass "differ: diff is 160x90" || fail "differ: diff is $(png_size diff.png)"

# the tolerance options decide: every channel may differ by up to 255
run tolerant 0 "$AMBIENT" compare a.png b.png --max-abs 255
run fraction 0 "$AMBIENT" compare a.png b.png --max-fraction 1

# other sizes never match
run size 1 "$AMBIENT" compare a.png c.png
contains size size.out "size differs"

# unreadable inputs are bad input, named in the message
run missing 2 "$AMBIENT" compare a.png nope.png
contains missing missing.err "nope.png"
echo "not a png" > fake.png
run fake 2 "$AMBIENT" compare fake.png a.png
contains fake fake.err "fake.png"
run fake-diff 2 "$AMBIENT" compare a.png fake.png --diff fake_diff.png
absent fake-diff fake_diff.png
no_temps all .
finish
