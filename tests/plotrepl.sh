# plotrepl.sh — plot in a real terminal (tmux): tab completion of the figure
# names and terminal words, the progress of a long figure, Ctrl-C stopping it
# with the session going on, and a dumb-terminal figure drawn at the prompt.
. "${TESTS_SRCDIR:-$(dirname "$0")}/tap.sh"
. "${TESTS_SRCDIR:-$(dirname "$0")}/tmux.sh"
command -v gnuplot >/dev/null || skip_all gnuplot "gnuplot is not installed"
plan 10    # fixed: a test that drops out fails the plan

T=plot
tm new-session -d -s "$T" -x 120 -y 50 \
    "env INPUTRC=/dev/null TERM=screen '$DETUNE' -q; echo EXITED=\$?; sleep 60"

wait_for 'detune>$'
ok $? "the prompt comes up" "$(screen)"

keys 'plot lo' Tab
wait_for 'detune> plot locus$'
ok $? "tab completes a figure name: plot lo -> plot locus" "$(screen)"
keys C-u 'set terminal pngc' Tab
wait_for 'detune> set terminal pngcairo$'
ok $? "tab completes a terminal word: pngc -> pngcairo" "$(screen)"
keys C-u 'plot kf de' Tab
wait_for 'detune> plot kf detuned$'
ok $? "tab completes plot kf's words: plot kf de -> detuned" "$(screen)"
keys C-u 'plot kf ' Tab Tab
wait_for 'alone +data +detuned +main +seed'
ok $? "plot kf Tab Tab lists alone, data, detuned, main, seed" "$(screen)"
keys C-u 'set terminal dumb' Enter

# A long figure shows its progress, and Ctrl-C stops it.  381 ratios take
# some seconds, so the Ctrl-C lands in the computation (20 ratios took under
# a second once the solver got faster, and it reached gnuplot's drawing).
keys 'plot kf 0.1 2 0.005 detuned 10%' Enter
wait_for 'plot kf: +[0-9]+% \(Ctrl-C stops\)' 15
ok $? "plot kf shows its progress" "$(screen)"
keys C-c
wait_for 'detune: plot kf: interrupted' 10
ok $? "Ctrl-C stops plot kf with a message" "$(screen)"
wait_for 'interrupted *$' 20 && wait_for 'detune>$'
ok $? "... and the prompt is back" "$(screen)"

# The session goes on: a figure is drawn in the terminal.
keys C-l 'plot pressure 90' Enter
wait_for 'Pressure jump along the chord, Cascade B, k = 1, β = 90°' 10
ok $? "a dumb figure is drawn at the prompt after the interrupt" "$(screen)"
keys 'quit' Enter
wait_for 'EXITED=0'
ok $? "quit leaves with status 0" "$(screen)"

finish
