# man.sh — the manual page is clean under groff -man -ww, and it, the help
# files and the help index agree with the command and parameter tables.
. "${TESTS_SRCDIR:-$(dirname "$0")}/tap.sh"
MAN="$TOP_SRCDIR/man/detune.1"
GROFF_BIN=${DETUNE_GROFF:-$(command -v groff)}

# The commands and parameters, as the help index lists them (from the
# command and parameter tables), and the help files: the plan is made of
# them, and their counts are checked below.
run -e help
index=$OUT
# (a summary too long for its line goes on below, indented further)
commands=$(sed -n '/^Commands/,/^$/p' <<<"$index" | awk 'NR > 1 && /^  [^ ]/ { print $1 }' | tr -d '[]')
params=$(sed -n '/^Parameters/,/^$/p' <<<"$index" | tail -n +2)
helpfiles=$(ls "$TOP_SRCDIR"/help/*.txt)
ncommands=$(wc -w <<<"$commands") nparams=$(wc -w <<<"$params") nhelp=$(wc -w <<<"$helpfiles")
# 2 groff, 10 sections, 3 index, 4 per command, 2 per parameter, 1 per help
# file, 3 on where the help files are found
plan $((2 + 10 + 3 + 4 * ncommands + 2 * nparams + nhelp + 3))

if [ -n "$GROFF_BIN" ] && [ -x "$GROFF_BIN" ]; then
    warnings=$("$GROFF_BIN" -man -ww -z "$MAN" 2>&1)
    ok $(( $? != 0 )) "groff -man -ww -z exits 0" "$warnings"
    [ -z "$warnings" ]
    ok $? "... with no warning" "$warnings"
else
    skip 2 groff "groff is not installed" "groff -man -ww -z"
fi

for section in NAME SYNOPSIS DESCRIPTION OPTIONS COMMANDS 'EXIT STATUS' ENVIRONMENT FILES EXAMPLES 'SEE ALSO'; do
    grep -q "^\.SH \"\{0,1\}$section\"\{0,1\}$" "$MAN"
    ok $? "the manual has a $section section"
done

# The commands (the last run is still `help`).
expect 0 "help prints the index" '^Commands' '^$'
[ "$ncommands" -ge 9 ]
ok $? "the index lists the commands ($ncommands)" "$index"
[ "$nparams" -ge 20 ] && [ "$nhelp" -ge "$ncommands" ]
ok $? "the index lists the parameters ($nparams), and there are help files ($nhelp)" "$index" "$helpfiles"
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

# The parameters.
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
for f in $helpfiles; do
    grep -q "$(basename "$f")" "$TOP_SRCDIR/help/Makefile.am"
    ok $? "help/$(basename "$f") is installed"
done

# Where the help files are looked for.
DETUNE_DATADIR=/nonexistent run -e 'help files'
expect 1 "help files missing: a message names the folder looked in" '^$' "not in /nonexistent/help \(set DETUNE_DATADIR\?\)"
DETUNE_DATADIR=/nonexistent run -e 'help set'
expect 0 "help on a command without its file warns" '^se\[t\]' 'warning: no help file /nonexistent/help/set\.txt'
# Without DETUNE_DATADIR: an in-tree build finds help/ beside its src/; an
# out-of-tree one (CI's sanitizer run, distcheck) looks in the folder it is
# installed to, $(pkgdatadir): it finds help/ there once installed, and says
# that is where it looked before.
saved=$DETUNE_DATADIR
unset DETUNE_DATADIR
run -e 'help files'
export DETUNE_DATADIR=$saved
if [ "$(cd "$(dirname "$DETUNE")/.." && pwd -P)" = "$(cd "$TOP_SRCDIR" && pwd -P)" ]; then
    expect 0 "an in-tree build finds help/ beside its src/ without DETUNE_DATADIR" '^Command files' '^$'
elif [ -z "${DETUNE_PKGDATADIR:-}" ]; then
    ok 1 "an out-of-tree build: make check sets DETUNE_PKGDATADIR"
elif [ -f "$DETUNE_PKGDATADIR/help/files.txt" ]; then
    expect 0 "an out-of-tree build finds help/ in $DETUNE_PKGDATADIR, where it is installed" '^Command files' '^$'
else
    expect 1 "an out-of-tree build, not yet installed, looks for help/ in $DETUNE_PKGDATADIR" '^$' \
        "not in ${DETUNE_PKGDATADIR//./\\.}/help \\(set DETUNE_DATADIR\\?\\)"
fi

finish
