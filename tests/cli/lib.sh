# Helpers shared by the CLI test scripts (sourced, not run).
# Every script is called as: bash script.sh AMBIENT SOURCE_DIR WORK_DIR [args...]
# It runs in a fresh WORK_DIR, prints one line per failed check and exits 1 if any failed,
# 77 (ctest: skipped) if a tool it needs is missing.
set -u

AMBIENT=$1
SRC=$2
WORK=$3
shift 3
SCENE=$SRC/scenes/beanie_passive.toml
FAILURES=0

# a fresh working directory, the current one from here on
rm -rf "$WORK"
mkdir -p "$WORK"
cd "$WORK" || exit 1

fail() {
  echo "FAIL: $*" >&2
  FAILURES=$((FAILURES + 1))
}

pass() { echo "ok: $*"; }

finish() {
  if [ "$FAILURES" -gt 0 ]; then
    echo "$FAILURES check(s) failed" >&2
    exit 1
  fi
  echo "all checks passed"
  exit 0
}

need() {
  command -v "$1" >/dev/null 2>&1 || { echo "skipped: $1 is not installed"; exit 77; }
}

# run NAME WANT_RC cmd...: runs the command with stdout in NAME.out, stderr in NAME.err and
# checks its exit code; RC holds the code afterwards
run() {
  local name=$1 want=$2
  shift 2
  "$@" >"$name.out" 2>"$name.err"
  RC=$?
  if [ "$RC" -eq "$want" ]; then
    pass "$name: exit $RC"
  else
    fail "$name: exit $RC, expected $want ($*); stderr: $(head -c 600 "$name.err")"
  fi
}

# contains NAME FILE TEXT: FILE holds TEXT literally
contains() {
  if grep -qF -- "$3" "$2"; then
    pass "$1: has '$3'"
  else
    fail "$1: '$3' not in $2: $(head -c 600 "$2")"
  fi
}

absent() {
  if [ -e "$2" ]; then fail "$1: $2 exists but should not"; else pass "$1: no $2"; fi
}

# no_temps NAME DIR: no hidden temporary file (.<name>.tmp-...) is left in DIR
no_temps() {
  local left
  left=$(find "$2" -maxdepth 1 -name '.*.tmp-*' 2>/dev/null)
  if [ -n "$left" ]; then
    fail "$1: temporary files left: $left"
  else
    pass "$1: no temporary files"
  fi
}

# is_png FILE: starts with the 8-byte PNG signature
is_png() {
  [ -f "$1" ] && [ "$(od -An -tx1 -N8 "$1" | tr -d ' \n')" = "89504e470d0a1a0a" ]
}

# png_size FILE: "WxH" from the IHDR chunk (big-endian at bytes 16..23)
png_size() {
  local b w h
  b=($(od -An -tu1 -j16 -N8 "$1"))
  w=$(( (b[0] << 24) | (b[1] << 16) | (b[2] << 8) | b[3] ))
  h=$(( (b[4] << 24) | (b[5] << 16) | (b[6] << 8) | b[7] ))
  echo "${w}x${h}"
}

# probe FILE ENTRY: one stream entry of the first video stream (codec_name, width, ...)
probe() {
  ffprobe -v error -select_streams v:0 -show_entries "stream=$2" -of default=nw=1:nk=1 "$1"
}

# frames_of FILE: decoded frame count of the first video stream
frames_of() {
  ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames \
    -of default=nw=1:nk=1 "$1"
}

# decodes_cleanly FILE: ffmpeg decodes every frame without a single error message
decodes_cleanly() {
  local errors
  errors=$(ffmpeg -nostdin -v error -i "$1" -f null - 2>&1) && [ -z "$errors" ]
}

