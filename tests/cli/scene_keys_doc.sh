# docs/scenes.md is the output of `ambient scene-keys --markdown` (the validator's key table):
# a key changed in the code and not in the docs, or the other way round, fails here.
source "$(dirname "$0")/lib.sh"

run markdown 0 "$AMBIENT" scene-keys --markdown
if diff -u "$SRC/docs/scenes.md" markdown.out >scenes.diff; then
  pass "docs/scenes.md matches ambient scene-keys --markdown"
else
  fail "docs/scenes.md differs from the validator's key table (diff in $WORK/scenes.diff:" \
    "$(head -c 600 scenes.diff)). Regenerate it: build/ambient scene-keys --markdown > docs/scenes.md"
fi

# the plain listing has one line per key of the Markdown tables
run text 0 "$AMBIENT" scene-keys
keys=$(grep -c '^| `' markdown.out)
lines=$(wc -l <text.out)
if [ "$keys" -gt 100 ] && [ "$keys" -eq "$lines" ]; then
  pass "scene-keys lists $lines keys"
else
  fail "scene-keys: $lines lines against $keys keys in the Markdown"
fi
finish
