# `ambient serve` as a user starts it wrongly: a bad scene, a bad --token, --token-file,
# AMBIENT_SERVE_TOKEN, --bind, --allow-origin or --allow-host, a port out of range. Each exits
# non-zero with a message naming what is wrong, and bad input writes nothing (not even the
# --out directory). Then a token from a file (in the URL, not in ps) and --no-token. The
# server itself is tested in tests/browser (label serve).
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
# the token's other sources, and the names it answers to
run both_tokens 2 "$AMBIENT" serve "$SCENE" --token abcdefgh12 --token-file t.txt --out out6
contains both_tokens both_tokens.err "--token and --token-file: give one of them"
run missing_token_file 2 "$AMBIENT" serve "$SCENE" --token-file missing.txt --out out7
contains missing_token_file missing_token_file.err "--token-file missing.txt: cannot be read"
AMBIENT_SERVE_TOKEN=short run short_env_token 2 "$AMBIENT" serve "$SCENE" --out out8
contains short_env_token short_env_token.err "AMBIENT_SERVE_TOKEN: the token must have 8 to 128 characters"
run token_and_no_token 2 "$AMBIENT" serve "$SCENE" --token abcdefgh12 --no-token --out out9
contains token_and_no_token token_and_no_token.err "contradict each other"
run bad_origin 2 "$AMBIENT" serve "$SCENE" --allow-origin proxy.lab --out out10
contains bad_origin bad_origin.err "--allow-origin proxy.lab: not an origin"
run bad_host 2 "$AMBIENT" serve "$SCENE" --allow-host "a b" --out out11
contains bad_host bad_host.err "--allow-host a b: not a host name"
for d in out1 out2 out3 out4 out5 out6 out7 out8 out9 out10 out11; do
  [ -e "$d" ] && fail "$d was created for bad input"
done
ls -d out* >/dev/null 2>&1 || pass "bad input writes nothing"

# a token from a file is in the printed URL and required, and not in the command line that
# other users see in ps
secret=from-a-file-0123456789
echo "$secret" > token.txt
"$AMBIENT" serve "$SCENE" --port 0 --paused --token-file token.txt --out served --exit-after 20 > serve.out 2> serve.err &
pid=$!
for _ in $(seq 100); do grep -q "open http" serve.out 2>/dev/null && break; sleep 0.1; done
url=$(sed -n 's/^  open \(http[^ ]*\)/\1/p' serve.out)
case "$url" in
  *"token=$secret") pass "the URL holds the file's token" ;;
  *) fail "the URL does not hold the file's token: $url" ;;
esac
if tr '\0' ' ' < "/proc/$pid/cmdline" | grep -qF "$secret"; then fail "the token is in /proc/$pid/cmdline"; else pass "the token is not in ps"; fi
base=${url%%\?*}
code=$(curl -s -o /dev/null -w '%{http_code}' "${base}status")
[ "$code" = 403 ] && pass "without the token: 403" || fail "without the token: $code"
code=$(curl -s -o /dev/null -w '%{http_code}' "${base}status?token=$secret")
[ "$code" = 200 ] && pass "with the token: 200" || fail "with the token: $code"
kill -TERM "$pid"; wait "$pid"

# a port in use is a bad option (exit 2) that says how to pick a free one
"$AMBIENT" serve "$SCENE" --port 0 --paused --no-token --out busy --exit-after 20 > busy.out 2> busy.err &
busy=$!
for _ in $(seq 100); do grep -q "open http" busy.out 2>/dev/null && break; sleep 0.1; done
port=$(sed -n 's/^  open http:\/\/127.0.0.1:\([0-9]*\)\/.*/\1/p' busy.out)
run port_in_use 2 "$AMBIENT" serve "$SCENE" --port "$port" --out busy2
contains port_in_use port_in_use.err "Address already in use (--port 0 picks a free port)"
kill -TERM "$busy"; wait "$busy"

# --no-token serves anyone, with a warning
"$AMBIENT" serve "$SCENE" --port 0 --paused --no-token --out open --exit-after 20 > open.out 2> open.err &
pid=$!
for _ in $(seq 100); do grep -q "open http" open.out 2>/dev/null && break; sleep 0.1; done
contains no_token open.err "warning: --no-token: anyone who reaches"
url=$(sed -n 's/^  open \(http[^ ]*\)/\1/p' open.out)
code=$(curl -s -o /dev/null -w '%{http_code}' "${url}status")
[ "$code" = 200 ] && pass "--no-token: 200 without a token" || fail "--no-token: $code ($url)"
kill -TERM "$pid"; wait "$pid"
finish
