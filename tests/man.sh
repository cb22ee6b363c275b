# man.sh — the manual page is clean under groff -man -ww, and it, the help
# files and the help index agree with the command and parameter tables.
. "${TESTS_SRCDIR:-$(dirname "$0")}/tap.sh"
MAN="$TOP_SRCDIR/man/detune.1"
GROFF_BIN=${DETUNE_GROFF:-$(command -v groff)}

if [ -n "$GROFF_BIN" ] && [ -x "$GROFF_BIN" ]; then
    warnings=$("$GROFF_BIN" -man -ww -z "$MAN" 2>&1)
    ok $(( $? != 0 )) "groff -man -ww -z exits 0" "$warnings"
    [ -z "$warnings" ]
    ok $? "... with no warning" "$warnings"
else
    echo "ok 1 # SKIP groff is not installed"
    echo "ok 2 # SKIP groff is not installed"
    tap_n=2
fi

for section in NAME SYNOPSIS DESCRIPTION OPTIONS COMMANDS 'EXIT STATUS' ENVIRONMENT FILES EXAMPLES 'SEE ALSO'; do
    grep -q "^\.SH \"\{0,1\}$section\"\{0,1\}$" "$MAN"
    ok $? "the manual has a $section section"
done

# The commands, as the help index lists them (from the command table).
run -e help
expect 0 "help prints the index" '^Commands' '^$'
# (a summary too long for its line goes on below, indented further)
commands=$(sed -n '/^Commands/,/^$/p' <<<"$OUT" | awk 'NR > 1 && /^  [^ ]/ { print $1 }' | tr -d '[]')
[ "$(wc -w <<<"$commands")" -ge 9 ]
ok $? "the index lists the commands" "$OUT"
# tp_heads SECTION: the heading line of every .TP item of that section.
tp_heads() {
    sed -n "/^\.SH $1/,/^\.SH /p" "$MAN" | awk 'tp { print; tp = 0 } /^\.TP/ { tp = 1 }'
}
# heads_name NAME: some heading starts an item for NAME.
heads_name() {
    grep -Eq "^(\.BR? |\.BI |\\\\fB)(.*[\" ])?$1(\\\\fR|[\" ]|$)"
}
man_commands=$(tp_heads COMMANDS)
for c in $commands; do
    heads_name "$c" <<<"$man_commands"
    ok $? "the manual's COMMANDS section describes $c"
    run -e "help $c"
    expect 0 "help $c prints its synopsis and its help file" "^$c|^${c:0:2}" '^$'
    [ -f "$TOP_SRCDIR/help/$c.txt" ]
    ok $? "help/$c.txt exists"
done

# The README's list of commands names them all too.
readme_commands=$(sed -n '/^## Commands/,/^## /p' "$TOP_SRCDIR/README.md")
for c in $commands; do
    grep -Eq "^    ([a-z]+ .*/ )?$c\b|^    [a-z]+, $c\b" <<<"$readme_commands"
    ok $? "README.md's command list has $c"
done

# The parameters, as the help index lists them (from the parameter table).
params=$(sed -n '/^Parameters/,/^$/p' <<<"$OUT" | tail -n +2)
man_params=$(tp_heads PARAMETERS)
for p in $params; do
    heads_name "$p" <<<"$man_params"
    ok $? "the manual's PARAMETERS section describes $p"
done
run -e 'help set'
for p in $params; do
    grep -Eq "^  $p " <<<"$OUT"
    ok $? "help set lists $p"
done

# Every help file is installed (listed in help/Makefile.am).
for f in "$TOP_SRCDIR"/help/*.txt; do
    grep -q "$(basename "$f")" "$TOP_SRCDIR/help/Makefile.am"
    ok $? "help/$(basename "$f") is installed"
done

# Where the help files are looked for.
DETUNE_DATADIR=/nonexistent run -e 'help files'
expect 1 "help files missing: a message names the folder looked in" '^$' "not in /nonexistent/help \(set DETUNE_DATADIR\?\)"
DETUNE_DATADIR=/nonexistent run -e 'help set'
expect 0 "help on a command without its file warns" '^se\[t\]' 'warning: no help file /nonexistent/help/set\.txt'
if [ "$(cd "$(dirname "$DETUNE")/.." && pwd -P)" = "$(cd "$TOP_SRCDIR" && pwd -P)" ]; then
    saved=$DETUNE_DATADIR
    unset DETUNE_DATADIR
    run -e 'help files'
    export DETUNE_DATADIR=$saved
    expect 0 "an in-tree build finds help/ beside its src/ without DETUNE_DATADIR" '^Command files' '^$'
else
    tap_n=$((tap_n + 1))
    echo "ok $tap_n # SKIP an out-of-tree build finds help/ only through DETUNE_DATADIR or once installed"
fi

finish
