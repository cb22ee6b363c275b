# help.sh — help as a teacher puts it on the projector: the index and every
# topic, command and parameter page fit 80 columns; help detuning is the
# topic (the parameter is help set detuning); help examples gives one line
# per example and says why there is no fig 8; the tutorial's commands run
# as a command file; long topics page through $PAGER at a terminal only.
. "${TESTS_SRCDIR:-$(dirname "$0")}/tap.sh"
cd "$SCRATCH" || exit 1

# wide TEXT: the lines longer than 79 characters (UTF-8 aware), numbered.
wide() { perl -CSD -ne 'chomp; print "$.: (" . length($_) . ") $_\n" if length($_) > 79' <<<"$1"; }

run -e help
expect 0 "help prints the index" '^Commands' '^$'
w=$(wide "$OUT")
[ -z "$w" ]
ok $? "the help index fits 80 columns" "$w"
grep -q 'help tutorial' <<<"$OUT"
ok $? "the index points a new user to help tutorial" "$OUT"

# Every topic file, every command, every parameter.
topics=$(cd "$TOP_SRCDIR/help" && ls *.txt | sed 's/\.txt$//')
commands=$(awk '/^Commands/ { on = 1; next } /^$/ { on = 0 } on && /^  [a-z]/ { sub(/\[.*/, "", $1); print $1 }' <<<"$OUT")
params=$(awk '/^Parameters/ { on = 1; next } /^$/ { on = 0 } on' <<<"$OUT")
[ -n "$commands" ] && [ -n "$params" ]
ok $? "the index lists commands and parameters" "$OUT"
bad=""
for t in $topics parameters $commands; do
    run -e "help $t"
    w=$(wide "$OUT")
    if [ "$RC" != 0 ] || [ -z "$OUT" ] || [ -n "$w" ]; then bad+="help $t: status $RC"$'\n'"$w"$'\n'; fi
done
[ -z "$bad" ]
ok $? "every topic and command page fits 80 columns" "$bad"
bad=""
for p in $params; do
    run -e "help set $p"
    w=$(wide "$OUT")
    if [ "$RC" != 0 ] || ! grep -q "^$p: " <<<"$OUT" || [ -n "$w" ]; then bad+="help set $p: $(result)"$'\n'"$w"$'\n'; fi
done
[ -z "$bad" ]
ok $? "help set NAME explains every parameter within 80 columns" "$bad"
w=$(wide "$(cat "$TOP_SRCDIR"/help/*.txt)")
[ -z "$w" ]
ok $? "no help file has a line over 79 characters" "$w"

# help detuning: the topic; the parameter is help set detuning.
run -e 'help detuning'
expect 0 "help detuning shows the detuning topic" '^Detuning$' '^$'
expect 0 "... and says where the parameter's lines are" 'help set detuning' '^$'
run -e 'help set detuning'
OUT=$(tr '\n' ' ' <<<"$OUT")
expect 0 "help set detuning gives the parameter: meaning, range, value" '^detuning: .* allowed: .* now: +0' '^$'
run -e 'help krange'
expect 0 "help NAME still explains a parameter that is no topic" '^krange: ' '^$'
run -e 'help set nosuch'
expect 1 "help set NOSUCH is an error" '^$' 'unknown parameter'

# help examples: one line per example, none cut, and why there is no fig 8.
run -e 'help examples'
expect 0 "help examples runs" '^Examples' '^$'
list=$(awk '/^Examples \(/ { on = 1; next } on' <<<"$OUT")
n_files=$(ls "$TOP_SRCDIR"/examples/*.dt | wc -l)
n_lines=$(grep -c . <<<"$list")
[ "$n_lines" -eq "$n_files" ] && ! grep -q '^   ' <<<"$list"
ok $? "one line per example ($n_files files), no continuation lines" "$list"
bad=""
for f in "$TOP_SRCDIR"/examples/*.dt; do
    grep -q "^  $(basename "$f") " <<<"$list" || bad+="$(basename "$f") "
done
[ -z "$bad" ]
ok $? "every example file is on the list" "missing: $bad" "$list"
grep -qi 'no fig08.*schematic\|schematic.*fig.* 8' <<<"$(tr '\n' ' ' <<<"$OUT" | tr -s ' ')"
ok $? "help examples says fig 8 is a schematic" "$OUT"

# The tutorial: each step's command, run as one command file.
run -e 'help tutorial'
expect 0 "help tutorial exists" '^Tutorial' '^$'
sed -n 's/^ *detune> //p' <<<"$OUT" >tutorial.dt
n=$(grep -c . tutorial.dt)
[ "$n" -ge 8 ] && grep -q '^cascade B$' tutorial.dt && grep -q '^plot locus' tutorial.dt &&
    grep -q '^plot kf' tutorial.dt && grep -q '^set detuning' tutorial.dt && grep -q '^flutter$' tutorial.dt
ok $? "the tutorial has $n commands: a cascade, a locus, a k_f curve, detuning" "$(cat tutorial.dt)"
if command -v "${DETUNE_GNUPLOT:-gnuplot}" >/dev/null 2>&1; then
    printf 'set terminal dumb\n' | cat - tutorial.dt >run.dt
    what="with its figures as text"
else
    grep -v '^plot' tutorial.dt >run.dt
    what="without its figures (no gnuplot)"
fi
env -u DISPLAY -u WAYLAND_DISPLAY "$DETUNE" run.dt >out 2>err
RC=$?; OUT=$(cat out); ERR=$(cat err)
expect 0 "the tutorial's commands run as a command file, $what" 'GROWS|grow' '^$'
grep -q 'k_f (strict' <<<"$OUT" && grep -q 'Phi = ' <<<"$OUT"
ok $? "... its flutter steps answer for the tuned and the detuned rotor" "$(result)"

# The pager: never from -e, a file or a pipe ...
printf '#!/bin/sh\necho paged >>"%s/paged"\ncat\n' "$SCRATCH" >pager.sh
chmod +x pager.sh
PAGER=$SCRATCH/pager.sh run -e 'help method'
expect 0 "help method from -e prints the whole topic" '^8\. Discretisation' '^$'
[ ! -e paged ]
ok $? "... without the pager"
echo 'help method' >m.dt
PAGER=$SCRATCH/pager.sh run_in m.dt
[ ! -e paged ] && grep -q '^8\. Discretisation' <<<"$OUT"
ok $? "help method read from a pipe or file is printed, not paged" "$(result)"

# ... but at the prompt of a terminal, a topic longer than the screen goes
# through $PAGER and a short one does not.
if [ -z "${DETUNE_TMUX:-$(command -v tmux)}" ]; then
    echo "ok $((tap_n + 1)) # SKIP tmux is not installed: the pager at a terminal"
    tap_n=$((tap_n + 1))
    finish
    exit
fi
. "${TESTS_SRCDIR:-$(dirname "$0")}/tmux.sh"
T=pg
tm new-session -d -s "$T" -x 100 -y 30 \
    "env PAGER='$SCRATCH/pager.sh' INPUTRC=/dev/null TERM=screen '$DETUNE' -q; echo EXITED=\$?; sleep 60"
wait_for '^detune> '
keys 'help method' Enter
for i in $(seq 1 50); do [ -e "$SCRATCH/paged" ] && break; sleep 0.1; done
[ "$(cat "$SCRATCH/paged" 2>/dev/null)" = paged ]
ok $? "help method at the prompt goes through \$PAGER" "$(screen)"
wait_for '^detune> ?$'
keys 'help quit' Enter
wait_for 'leave detune' && sleep 0.3
[ "$(grep -c paged "$SCRATCH/paged")" -eq 1 ]
ok $? "a short topic (help quit) is printed without the pager" "$(screen)"
keys 'quit' Enter
wait_for 'EXITED=0'
ok $? "the session ends normally" "$(screen)"
if command -v less >/dev/null; then
    T=less
    tm new-session -d -s "$T" -x 100 -y 30 \
        "env -u PAGER -u LESS INPUTRC=/dev/null TERM=screen '$DETUNE' -q; echo EXITED=\$?; sleep 60"
    wait_for '^detune> '
    keys 'help method' Enter
    wait_for '^:|\(END\)'
    ok $? "without PAGER, less shows help method" "$(screen)"
    keys q
    wait_for '^detune> ?$'
    ok $? "... and q in less comes back to the prompt" "$(screen)"
    keys 'quit' Enter
    wait_for 'EXITED=0'
    ok $? "the session ends normally" "$(screen)"
fi

finish
