# Faults outside ambient: a full disk during an MP4, a PNG sequence and a CSV; an unwritable
# output directory; a scene on a path with spaces and non-ASCII letters; SIGKILL in the middle
# of a render; two renders writing the same output at once. Each: a clear error, a non-zero
# exit, nothing corrupt under the final name.
# The full and read-only disks are small tmpfs mounts in a private mount namespace
# (unshare -rm); the script is skipped (77) where the system allows none.
source "$(dirname "$0")/lib.sh"
need unshare
need ffprobe
need ffmpeg
unshare -rm sh -c 'mount -t tmpfs -o size=64k tmpfs "$1"' sh "$WORK" 2>/dev/null ||
  { echo "skipped: cannot mount a tmpfs in a private namespace here"; exit 77; }
SMALL="--width 160 --height 90 -q"

# on_disk NAME SIZE|ro CMD...: runs CMD in NAME/ on a fresh tmpfs of SIZE (or read-only) and
# copies what it left there to NAME.left/ (the mount ends with the namespace); RC is its exit
on_disk() {
  local name=$1 size=$2
  shift 2
  mkdir -p "$name" "$name.left"
  local opts="size=$size"
  [ "$size" = ro ] && opts="ro,size=64k"
  unshare -rm bash -c '
    dir=$1 left=$2 opts=$3; shift 3
    mount -t tmpfs -o "$opts" tmpfs "$dir" || exit 99
    (cd "$dir" && "$@")
    rc=$?
    cp -a "$dir/." "$left/"
    exit $rc' bash "$PWD/$name" "$PWD/$name.left" "$opts" "$@" >"$name.out" 2>"$name.err"
  RC=$?
}

# expect_failure NAME CODE TEXT: exit CODE, TEXT on stderr
expect_failure() {
  [ "$RC" -eq "$2" ] && pass "$1: exit $RC" || fail "$1: exit $RC, expected $2; stderr: $(head -c 600 "$1.err")"
  contains "$1" "$1.err" "$3"
}

# a full disk in the middle of the video: the encoder's error, no video, no temporary file
on_disk full-mp4 32k "$AMBIENT" render "$SCENE" -o out.mp4 $SMALL
expect_failure full-mp4 4 "No space left on device"
absent full-mp4 full-mp4.left/out.mp4
no_temps full-mp4 full-mp4.left

# a full disk in a PNG sequence: the frames written so far stay, each one complete
on_disk full-png 48k "$AMBIENT" render "$SCENE" -o frames/ $SMALL
# the disk fills inside libpng ("Write Error: …") or at our own write ("cannot write …"), depending
# on where the 48 kB run out; both name the cause
expect_failure full-png 4 "No space left on device"
n=$(find full-png.left/frames -name 'frame_*.png' 2>/dev/null | wc -l)
ok=1
for f in full-png.left/frames/frame_*.png; do
  [ -e "$f" ] || continue
  "$AMBIENT" compare "$f" "$f" >/dev/null 2>&1 || { fail "full-png: $f is not a readable PNG"; ok=0; }
done
[ "$ok" -eq 1 ] && pass "full-png: $n finished frames, every one readable"
no_temps full-png full-png.left/frames

# a full disk while writing a CSV: stops at once, no table, no temporary file
on_disk full-csv 64k "$AMBIENT" simulate "$SCENE" --csv out.csv --every 0.0001
expect_failure full-csv 4 "writing out.csv failed: No space left on device"
absent full-csv full-csv.left/out.csv
no_temps full-csv full-csv.left

# a read-only output directory: every kind of output names the path
for pair in ro-mp4:out.mp4 ro-png:out.png ro-frames:frames/; do
  name=${pair%%:*} out=${pair#*:}
  on_disk "$name" ro "$AMBIENT" render "$SCENE" -o "$out" $SMALL --set render.duration=1
  [ "$RC" -ne 0 ] && pass "$name: exit $RC" || fail "$name: exit 0 on a read-only disk"
  contains "$name" "$name.err" "Read-only file system"
done
on_disk ro-csv ro "$AMBIENT" simulate "$SCENE" --csv out.csv
expect_failure ro-csv 4 "cannot write out.csv: Read-only file system"

# a scene and outputs on paths with spaces and non-ASCII letters
mkdir -p "scènes à tester"
cp "$SCENE" "scènes à tester/beanie ü.toml"
run spaces 0 "$AMBIENT" render "scènes à tester/beanie ü.toml" -o "sorties é/still ö.png" $SMALL --at 1
is_png "sorties é/still ö.png" && pass "spaces: the still is a PNG" || fail "spaces: no PNG"
printf '[scene]\n[[beanie]]\nmas = 1\n' > "scènes à tester/typo ü.toml"
run spaces-error 2 "$AMBIENT" render "scènes à tester/typo ü.toml" -o x.png
contains spaces-error spaces-error.err "scènes à tester/typo ü.toml:3:1: unknown key 'mas'"

# SIGKILL mid-render leaves the hidden temporary video of the dead process (nothing can remove
# it); the next run of the same command is not confused by it and writes a complete video
"$AMBIENT" render "$SCENE" -o killed.mp4 $SMALL --set render.duration=120 &
pid=$!
for _ in $(seq 300); do
  [ -n "$(find . -maxdepth 1 -name '.killed.mp4.tmp-*' -size +0)" ] && break
  sleep 0.1
done
kill -KILL "$pid"
wait "$pid" 2>/dev/null
left=$(find . -maxdepth 1 -name ".killed.mp4.tmp-$pid-*")
[ -n "$left" ] && pass "sigkill: left $left (the killed process's own name)" || fail "sigkill: nothing left?"
absent sigkill killed.mp4
run sigkill-rerun 0 "$AMBIENT" render "$SCENE" -o killed.mp4 $SMALL
[ "$(frames_of killed.mp4)" = 361 ] && pass "sigkill-rerun: complete video" || fail "sigkill-rerun: $(frames_of killed.mp4) frames"
decodes_cleanly killed.mp4 && pass "sigkill-rerun: decodes cleanly" || fail "sigkill-rerun: decoding errors"
rm -f $left

# two renders of the same output at once: each writes its own temporary file, the last rename
# wins, and the result is one complete video (never a mix of both)
"$AMBIENT" render "$SCENE" -o same.mp4 $SMALL &
a=$!
"$AMBIENT" render "$SCENE" -o same.mp4 $SMALL --set view.background='"#203040"' &
b=$!
wait "$a"; ra=$?
wait "$b"; rb=$?
[ "$ra" -eq 0 ] && [ "$rb" -eq 0 ] && pass "concurrent: both exit 0" || fail "concurrent: exits $ra and $rb"
[ "$(frames_of same.mp4)" = 361 ] && pass "concurrent: complete video" || fail "concurrent: $(frames_of same.mp4) frames"
decodes_cleanly same.mp4 && pass "concurrent: decodes cleanly" || fail "concurrent: decoding errors"
no_temps concurrent .
finish
