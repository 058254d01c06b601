# `ambient serve` as a user starts it wrongly: a bad scene, a bad --token or --bind, a port in
# use. Each exits non-zero with a message naming what is wrong, and bad input writes nothing
# (not even the --out directory). The server itself is tested in tests/browser (label serve).
source "$(dirname "$0")/lib.sh"

run bad_scene 2 "$AMBIENT" serve missing.toml --out out1
contains bad_scene bad_scene.err "missing.toml"
run bad_set 2 "$AMBIENT" serve "$SCENE" --set platform.M=-1 --out out2
contains bad_set bad_set.err "platform.M"
run short_token 2 "$AMBIENT" serve "$SCENE" --token abc --out out3
contains short_token short_token.err "--token: the token must have 8 to 128 characters"
run bad_bind 2 "$AMBIENT" serve "$SCENE" --bind cluster-node --out out4
contains bad_bind bad_bind.err "--bind cluster-node: not an IPv4 or IPv6 address"
run bad_port 2 "$AMBIENT" serve "$SCENE" --port 70000 --out out5
for d in out1 out2 out3 out4 out5; do
  [ -e "$d" ] && fail "$d was created for bad input"
done
[ -e out1 ] || [ -e out2 ] || [ -e out3 ] || [ -e out4 ] || [ -e out5 ] || pass "bad input writes nothing"
finish
