#!/bin/sh
# includes.sh — POV-Ray's stock include files, included by a scene and evaluated. Issue 2's slice
# needs colors.inc; the others are listed as the front end grows. Skipped without povray-includes.
. "$top_srcdir/tests/lib.sh"
incdir=/usr/share/povray-3.7/include
if [ ! -f "$incdir/colors.inc" ]; then
  echo "POV-Ray's include files are not installed (Debian package povray-includes): skipped"
  exit 77
fi
cd "$scratch"
for inc in colors.inc; do
  printf '#version 3.7;\n#include "%s"\n' "$inc" > "inc.pov"
  if "$PENUMBRA" --dump-scene inc.pov > /dev/null 2> err.txt; then ok "$inc evaluates"
  else not_ok "$inc: $(head -n 3 err.txt)"; fi
done
finish
