# A [figure] scene as a vector figure: `ambient render SCENE -o fig.pdf` and `-o fig.svg`.
# Args: SCENE_NAME (scenes/SCENE_NAME.toml) MIN_PSNR LABEL... The PDF keeps the labels as
# text (pdftotext finds each LABEL) in the embedded DejaVu Sans; rasterized with pdftoppm at
# the figure's dpi it is the PNG's size and within MIN_PSNR dB of it. The SVG is XML whose
# <text> elements hold the labels; rasterized with rsvg-convert (when installed) it is the
# PNG's size too.
source "$(dirname "$0")/lib.sh"
need pdftotext
need pdftoppm
need pdffonts
need xmllint
NAME=$1
MIN_PSNR=$2
shift 2
FIG=$SRC/scenes/$NAME.toml
DPI=$(sed -n 's/^dpi *= *\([0-9.]*\).*/\1/p' "$FIG" | head -n 1)

expect_eq() {
  if [ "$2" = "$3" ]; then pass "$1: $2"; else fail "$1: got '$2', expected '$3'"; fi
}
# psnr_of NAME A.png B.png: the PSNR `ambient compare` reports, in dB
psnr_of() {
  "$AMBIENT" compare "$2" "$3" > "$1.out" 2>&1
  sed -n 's/.*PSNR \([0-9.]*\) dB.*/\1/p' "$1.out"
}
# at_least NAME VALUE MIN: VALUE >= MIN (decimals)
at_least() {
  if [ -n "$2" ] && awk -v v="$2" -v m="$3" 'BEGIN { exit !(v >= m) }'; then
    pass "$1: $2 >= $3"
  else
    fail "$1: '$2' is below $3 ($(cat "$1.out" 2>/dev/null))"
  fi
}

run png 0 "$AMBIENT" render "$FIG" -o fig.png -q
run pdf 0 "$AMBIENT" render "$FIG" -o out/fig.pdf -q
run svg 0 "$AMBIENT" render "$FIG" -o out/fig.svg -q

# the PDF: text with the font embedded, one page of the figure's size
[ "$(head -c 5 out/fig.pdf)" = "%PDF-" ] && pass "pdf: signature" || fail "pdf: out/fig.pdf is not a PDF"
pdftotext out/fig.pdf fig.txt
for label in "$@"; do contains pdf-text fig.txt "$label"; done
pdffonts out/fig.pdf > fonts.txt
if grep -q "DejaVuSans .* yes yes yes" fonts.txt; then pass "pdf: DejaVu Sans embedded"; else fail "pdf: fonts: $(cat fonts.txt)"; fi
pdftoppm -r "$DPI" -png -singlefile out/fig.pdf pdf
expect_eq pdf-raster-size "$(png_size pdf.png)" "$(png_size fig.png)"
at_least pdf-psnr "$(psnr_of pdf-psnr fig.png pdf.png)" "$MIN_PSNR"
# plots are paths: no image in the PDF but a colour bar's
images=$(pdfimages -list out/fig.pdf 2>/dev/null | tail -n +3 | wc -l)
[ "$images" -le 1 ] && pass "pdf: $images image(s)" || fail "pdf: $images images, the plots should be paths"

# the SVG: well-formed XML, the labels in <text> elements
xmllint --noout out/fig.svg 2> xml.err && pass "svg: well-formed" || fail "svg: $(head -c 300 xml.err)"
texts=$(grep -c "<text " out/fig.svg)
[ "$texts" -gt 0 ] && pass "svg: $texts <text> elements" || fail "svg: no <text>"
for label in "$@"; do
  # a label drawn in one piece is one element (subscripts are pieces of their own)
  first=${label%% *}
  grep -q "<text [^>]*>[^<]*$first" out/fig.svg && pass "svg-text: '$first'" || fail "svg-text: no <text> with '$first'"
done
if command -v rsvg-convert >/dev/null 2>&1; then
  rsvg-convert -d "$DPI" -p "$DPI" -b white out/fig.svg -o svg.png
  expect_eq svg-raster-size "$(png_size svg.png)" "$(png_size fig.png)"
else
  echo "note: rsvg-convert is not installed: the SVG's raster size is not checked"
fi
no_temps all out
finish
