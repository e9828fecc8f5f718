#!/bin/sh
# parse.sh — data-driven front-end cases in tests/lang/: NAME.pov with NAME.out (the exact
# messages the scene prints with #debug, exit status 0) or NAME.err (the exact diagnostics,
# caret lines included, exit status 2) or NAME.dump (the exact --dump-scene output); NAME.args, when present, holds extra command-line
# arguments. Scenes are evaluated with --dump-scene (no render).
. "$top_srcdir/tests/lib.sh"
cd "$top_srcdir/tests/lang"
for pov in *.pov; do
  name=${pov%.pov}
  set --
  [ -f "$name.args" ] && eval "set -- $(cat "$name.args")"
  "$PENUMBRA" --dump-scene "$pov" "$@" > "$scratch/$name.dump" 2> "$scratch/$name.stderr"
  rc=$?
  if [ -f "$name.err" ]; then
    if [ "$rc" -eq 2 ] && cmp -s "$name.err" "$scratch/$name.stderr"; then ok "$name: expected diagnostic"
    else not_ok "$name: exit $rc, diagnostic differs:"; diff "$name.err" "$scratch/$name.stderr" | sed 's/^/#   /'; fi
  elif [ -f "$name.dump" ]; then
    if [ "$rc" -eq 0 ] && cmp -s "$name.dump" "$scratch/$name.dump"; then ok "$name: expected scene"
    else not_ok "$name: exit $rc, scene differs:"; diff "$name.dump" "$scratch/$name.dump" | sed 's/^/#   /'; fi
  elif [ -f "$name.out" ]; then
    if [ "$rc" -eq 0 ] && cmp -s "$name.out" "$scratch/$name.stderr"; then ok "$name: expected output"
    else not_ok "$name: exit $rc, output differs:"; diff "$name.out" "$scratch/$name.stderr" | sed 's/^/#   /'; fi
  else
    not_ok "$name: has neither $name.out nor $name.err"
  fi
done
finish
