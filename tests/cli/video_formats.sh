# `ambient render` into every video format (GIF, WebM, MOV) and with --transparent and
# --quality, checked with ffprobe and ffmpeg: codec, pixel format and alpha, size, rate, frame
# count, GIF's loop block; a transparent still over white equals the opaque render over white.
source "$(dirname "$0")/lib.sh"
need ffprobe
need ffmpeg
need convert

expect_eq() {
  if [ "$2" = "$3" ]; then pass "$1: $2"; else fail "$1: got '$2', expected '$3'"; fi
}
# one simulated second per second of video, one second long
short=(--set simulate.t_end=2 --set render.duration=1 -q)
VORTEX=$SRC/scenes/fig5_1_shedding.toml

# GIF: 640 px wide (height by the scene's aspect) at 20 frames/s unless asked, looping forever
run gif 0 "$AMBIENT" render "$SCENE" -o a.gif "${short[@]}"
expect_eq gif-codec "$(probe a.gif codec_name)" gif
expect_eq gif-size "$(probe a.gif width)x$(probe a.gif height)" 640x360
expect_eq gif-rate "$(probe a.gif r_frame_rate)" 20/1
expect_eq gif-frames "$(frames_of a.gif)" 21
grep -q NETSCAPE2.0 a.gif && pass "gif: loop block" || fail "gif: no NETSCAPE2.0 loop block"
decodes_cleanly a.gif && pass "gif: decodes cleanly" || fail "gif: decoding errors"
size=$(stat -c %s a.gif)
[ "$size" -lt 1500000 ] && pass "gif: $size bytes" || fail "gif: $size bytes for one second"
ls -A | grep -q '\.tmp-' && fail "gif: a temporary file is left" || pass "gif: no temporary file left"
run gif-sized 0 "$AMBIENT" render "$SCENE" -o b.gif --width 320 --height 180 --fps 10 "${short[@]}"
expect_eq gif-sized-size "$(probe b.gif width)x$(probe b.gif height)" 320x180
expect_eq gif-sized-frames "$(frames_of b.gif)" 11

# WebM: VP9, yuv420p, every frame; with --transparent, alpha (alpha_mode 1, yuva420p decoded)
run webm 0 "$AMBIENT" render "$SCENE" -o a.webm --width 320 --height 180 "${short[@]}"
expect_eq webm-codec "$(probe a.webm codec_name)" vp9
expect_eq webm-pix-fmt "$(probe a.webm pix_fmt)" yuv420p
expect_eq webm-frames "$(frames_of a.webm)" 31
decodes_cleanly a.webm && pass "webm: decodes cleanly" || fail "webm: decoding errors"
run webm-alpha 0 "$AMBIENT" render "$VORTEX" -o t.webm --transparent --width 320 --height 180 "${short[@]}"
expect_eq webm-alpha-tag "$(ffprobe -v error -select_streams v:0 -show_entries stream_tags=alpha_mode -of default=nw=1:nk=1 t.webm)" 1
expect_eq webm-alpha-decoded "$(ffmpeg -nostdin -v error -c:v libvpx-vp9 -i t.webm -frames:v 1 -f image2 -c:v png t_first.png && probe t_first.png pix_fmt)" rgba

# MOV: ProRes 422 HQ, or 4444 with alpha for --transparent
run mov 0 "$AMBIENT" render "$SCENE" -o a.mov --width 320 --height 180 "${short[@]}"
expect_eq mov-codec "$(probe a.mov codec_name)" prores
expect_eq mov-pix-fmt "$(probe a.mov pix_fmt)" yuv422p10le
expect_eq mov-frames "$(frames_of a.mov)" 31
run mov-alpha 0 "$AMBIENT" render "$VORTEX" -o t.mov --transparent --width 320 --height 180 "${short[@]}"
expect_eq mov-alpha-profile "$(probe t.mov profile)" 4444
case "$(probe t.mov pix_fmt)" in yuva444p*) pass "mov-alpha: $(probe t.mov pix_fmt)" ;; *) fail "mov-alpha: pix_fmt $(probe t.mov pix_fmt)" ;; esac

# a transparent still composited over white is the opaque render over a white background
white=(--set 'view.background="#ffffff"' --at 5 --width 480 --height 270 -q)
run opaque 0 "$AMBIENT" render "$VORTEX" -o opaque.png "${white[@]}"
run transparent 0 "$AMBIENT" render "$VORTEX" -o transparent.png --transparent "${white[@]}"
expect_eq transparent-corner-alpha "$(convert transparent.png -format '%[fx:int(255*p{0,269}.a)]' info:)" 0
convert transparent.png -background white -flatten -alpha off -define png:color-type=6 flat.png
run over-white 0 "$AMBIENT" compare opaque.png flat.png --max-abs 2

# refused before anything is written: alpha where the format has none, a figure, an unknown
# quality or format
run mp4-transparent 2 "$AMBIENT" render "$SCENE" -o t.mp4 --transparent "${short[@]}"
contains mp4-transparent mp4-transparent.err ".webm or .mov"
run gif-transparent 2 "$AMBIENT" render "$SCENE" -o t.gif --transparent "${short[@]}"
run figure-transparent 2 "$AMBIENT" render "$SRC/scenes/fig3_3_passive_momenta.toml" -o f.png --transparent -q
run bad-quality 2 "$AMBIENT" render "$SCENE" -o q.mp4 --quality cinema "${short[@]}"
contains bad-quality bad-quality.err "draft"
run bad-format 2 "$AMBIENT" render "$SCENE" -o a.avi "${short[@]}"
contains bad-format bad-format.err ".gif, .webm or .mov"
for f in t.mp4 t.gif f.png q.mp4 a.avi; do [ -e "$f" ] && fail "$f was written"; done
ls -A | grep -q '\.tmp-' && fail "a temporary file is left" || pass "no temporary file left"

# --quality draft: 540p at the scene's aspect, 24 frames/s, crf 28 ultrafast; an explicit
# --width wins (the height then comes from the scene)
run draft 0 "$AMBIENT" render "$SCENE" -o draft.mp4 --quality draft "${short[@]}"
expect_eq draft-size "$(probe draft.mp4 width)x$(probe draft.mp4 height)" 960x540
expect_eq draft-rate "$(probe draft.mp4 r_frame_rate)" 24/1
strings draft.mp4 | grep -o 'x264 - core.*' | tr ' ' '\n' | grep -qx "crf=28.0" && pass "draft: crf 28" || fail "draft: not crf 28"
run draft-width 0 "$AMBIENT" render "$SCENE" -o draft_w.mp4 --quality draft --width 320 "${short[@]}"
expect_eq draft-width-size "$(probe draft_w.mp4 width)" 320
finish
