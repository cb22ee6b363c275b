# plotfigs.sh — the seed-figure examples (examples/figNN.dt) drawn for real:
# each runs cleanly and writes figNN.png, a valid PNG (every chunk's CRC,
# png_probe) of the size the example asks for (800 x 600), with content:
# a real share of non-white pixels, and curves drawn in the house colours.
# The pictures stay in tests/figures/ of the build tree for a look.
. "${TESTS_SRCDIR:-$(dirname "$0")}/tap.sh"
GNUPLOT=$(command -v gnuplot) || skip_all gnuplot "gnuplot is not installed"
PROBE=${PNG_PROBE:-$PWD/png_probe}
[ -x "$PROBE" ] || { echo "Bail out! png_probe is not built (make check builds it)"; exit 1; }
FIGS=$PWD/figures
mkdir -p "$FIGS" && cd "$FIGS" || exit 1
rm -f fig*.png

# pixels FILE: every third pixel in each direction as "R G B" lines, read by
# gnuplot itself (a sample: a full 800 x 600 table takes seconds to write).
pixels() {
    "$GNUPLOT" -e "set table '$SCRATCH/px'; plot '$1' binary filetype=png every 3:3 with rgbimage; unset table" \
        2>/dev/null && awk '!/^#/ && NF >= 5 { print $3, $4, $5 }' "$SCRATCH/px"
}

examples=$(ls "$TOP_SRCDIR"/examples/fig*.dt)
nexamples=$(wc -w <<<"$examples")
# one test of the list, four per example; the list's length is itself
# checked (the seed has ten figure examples)
plan $((1 + 4 * nexamples))
[ "$nexamples" -ge 10 ]
ok $? "the seed-figure examples are there" "$examples"
for f in $examples; do
    name=$(basename "$f" .dt)
    run "$f"
    expect 0 "$name.dt runs cleanly and says what it wrote" "^wrote $name\\.png\$" '^$'
    size=$("$PROBE" "$name.png" 2>&1)
    [ "$size" = "800 600" ]
    ok $? "$name.png is a valid 800 x 600 PNG" "png_probe: $size"
    stats=$(pixels "$name.png" | awk '
        { n++; if ($1 != 255 || $2 != 255 || $3 != 255) ink++ }
        $1 == 0 && $2 == 96 && $3 == 173 { blue++ }     # linetype 1 (#0060ad)
        $1 == 221 && $2 == 24 && $3 == 31 { red++ }     # linetype 2 (#dd181f)
        END { printf "%d %.4f %d %d\n", n, ink / (n ? n : 1), blue, red }')
    read -r n ink blue red <<<"$stats"
    awk -v n="$n" -v ink="$ink" 'BEGIN { exit !(n > 50000 && ink > 0.02 && ink < 0.6) }'
    ok $? "$name.png is not blank: 2 to 60 % of its pixels are drawn" "pixels, ink, blue, red: $stats"
    # the legend's samples alone are a dozen or two of these pixels
    [ $((${blue:-0} + ${red:-0})) -gt 100 ]
    ok $? "$name.png shows curves in the house colours (more than the legend's)" \
        "pixels, ink, blue, red: $stats"
done

finish
