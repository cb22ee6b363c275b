# resonance.sh — the acoustic resonances of Cascade B.  Every listed (phase,
# k_res) must satisfy the cut-off condition of `help method` section 6,
#   (k M + M_t s)^2 = (1 - M_a^2) s^2,  s = (phase + 2 pi m) / (per S),
# for some Floquet order m; the list must hold every solution in krange (the
# roots are enumerated here over m independently); the values help resonance
# quotes for Cascade B must appear; and `resonance at K` must give back the
# phase of each k_res.
. "${TESTS_SRCDIR:-$(dirname "$0")}/tap.sh"
plan 22    # fixed: a test that drops out fails the plan
cd "$SCRATCH" || exit 1

M=1.281 XI=63.4 SIGMA=1.497 N=12

# check_rows PER LO HI: reads phase_deg,k_res rows; prints one complaint per
# row that fails the cut-off condition, and per solution that is missing.
check_rows() {
    awk -F, -v M=$M -v xi=$XI -v sigma=$SIGMA -v N=$N -v per="$1" -v lo="$2" -v hi="$3" '
    BEGIN { pi = atan2(0, -1); mt = M * sin(xi * pi / 180); ma = M * cos(xi * pi / 180)
            L = per / sigma; r = sqrt(1 - ma * ma) }
    NR == 1 { next }
    { n++; ph = $1 * pi / 180; k = $2; best = 1e9
      for (m = -200; m <= 200; m++) {
          s = (ph + 2 * pi * m) / L
          if (s == 0) continue
          res = ((k * M + mt * s) ^ 2 - (1 - ma * ma) * s * s) / (s * s)
          if (res < 0) res = -res
          if (res < best) best = res
      }
      if (best > 1e-9) print "row " $0 " misses the cut-off condition by " best
      if (k < lo || k > hi) print "row " $0 " lies outside krange"
      listed[$1 " " sprintf("%.9f", k)] = 1 }
    END {
      want = 0
      for (j = 0; j < N / per; j++) {
          deg = 360 * per * j / N; ph = deg * pi / 180
          for (m = -200; m <= 200; m++) {
              s = (ph + 2 * pi * m) / L
              for (b = -1; b <= 1; b += 2) {
                  k = s * (-mt + b * r) / M
                  if (k > 0 && k >= lo && k <= hi) {
                      want++
                      if (!((deg " " sprintf("%.9f", k)) in listed))
                          print "missing: phase " deg " k " k
                  }
              }
          }
      }
      if (want != n) print "listed " n " resonances, expected " want
    }'
}

run -e 'set format csv; resonance'
expect 0 "resonance in CSV runs" '' '^$'
[ "$(head -n 1 <<<"$OUT")" = "phase_deg,k_res" ]
ok $? "the CSV header is phase_deg,k_res" "$OUT"
table=$(tail -n +2 <<<"$OUT")
[ -n "$table" ] && ! grep -Evq '^[0-9.e+-]+,[0-9.e+-]+$' <<<"$table"
ok $? "nothing but the table on stdout (and a table there)" "$OUT"
complaints=$(check_rows 1 0.5 2 <<<"$OUT")
[ -z "$complaints" ]
ok $? "tuned Cascade B: every row is a cut-off, and every cut-off in krange is listed" "$complaints"
[ "$(tail -n +2 <<<"$OUT" | wc -l)" -ge 8 ]
ok $? "... which are at least 8" "$OUT"
tail -n +2 <<<"$OUT" | awk -F, '{ d = $2; gsub(/[^0-9]/, "", d); sub(/^0+/, "", d); if (length(d) < 10) bad = 1 } END { exit bad }'
ok $? "k_res carries at least 10 significant digits" "$OUT"

# help resonance for Cascade B: beta = 210 near k = 1.00, 180 and 330 near
# 1.20, 150 near 1.40.
# (0.01: help resonance gives these k to two decimals)
for pair in 210:1.00 180:1.20 330:1.20 150:1.40; do
    beta=${pair%:*} k=${pair#*:}
    awk -F, -v b="$beta" -v k="$k" 'NR > 1 && $1 == b && ($2 - k) ^ 2 < 0.01 ^ 2 { f = 1 } END { exit !f }' <<<"$OUT"
    ok $? "beta = $beta resonates near k = $k (help resonance)" "$OUT"
done
rows=$OUT

# resonance at K gives back each phase.
bad=''
while IFS=, read -r beta k; do
    run -e "set format csv; resonance at $k"
    awk -F, -v b="$beta" 'NR > 1 { d = $2 - b; if (d > 180) d -= 360; if (d < -180) d += 360
                                   if (d * d < 1e-12) f = 1 } END { exit !f }' <<<"$OUT" ||
        # (|d| < 1e-6 deg: k_res is printed with 10+ digits, so the phase
        # comes back to within the printing's rounding)
        bad+="k $k: $OUT"$'\n'
done < <(tail -n +2 <<<"$rows")
[ -z "$bad" ]
ok $? "'resonance at k_res' lists the phase of every row" "$bad"

run -e 'set format csv; resonance at'
expect 0 "resonance at (the current k = 1) runs" '^k,phase_deg$' '^$'
# (2 deg: help resonance gives 209.7 and 335.0, rounded here to 210 and 335)
awk -F, 'NR > 1 && ($2 - 210) ^ 2 < 4 { a = 1 } NR > 1 && ($2 - 335) ^ 2 < 4 { b = 1 } END { exit !(a && b) }' <<<"$OUT"
ok $? "at k = 1 Cascade B resonates near beta 210 and 335 degrees (help resonance)" "$OUT"

# Alternate spacing: super-cell phases 720 r/N over a two-blade period.
run -e 'set detuning 0.1 format csv; resonance'
expect 0 "resonance of the detuned rotor runs" '^phase_deg,k_res$' '^$'
tail -n +2 <<<"$OUT" | awk -F, '$1 % 60 != 0 { bad = 1 } END { exit bad }'
ok $? "detuned: the phases are multiples of 720/N = 60 degrees" "$OUT"
complaints=$(check_rows 2 0.5 2 <<<"$OUT")
[ -z "$complaints" ]
ok $? "detuned: every row is a cut-off of the two-blade period, and all are listed" "$complaints"

# krange bounds the list.
run -e 'set krange 0.9 1.1 format csv; resonance'
complaints=$(check_rows 1 0.9 1.1 <<<"$OUT")
[ -z "$complaints" ] && [ "$(tail -n +2 <<<"$OUT" | cut -d, -f1)" = 210 ]
ok $? "krange 0.9 1.1 leaves beta = 210 alone" "$OUT$complaints"

# For people: both tables with titles.
run -e 'resonance'
expect 0 "resonance in table format titles its table" '^Acoustic resonances in krange \[0\.5, 2\] of the 12 interblade phases' '^$'
expect 0 "... and adds the phases resonant at k" '^Interblade phases resonant at k = 1:' '^$'

run -e 'resonance at -1'
expect 1 "resonance at a negative k is refused" '^$' 'k = -1 is out of range: k must be > 0'
run -e 'resonance at nan'
expect 1 "resonance at nan is refused" '^$' "'nan' is not a finite number"
run -e 'resonance now'
expect 1 "resonance with a stray word is refused" '^$' 'usage: resonance \[at \[K\]\]'

finish
