#!/bin/sh
# includes.sh — POV-Ray's stock include files, each included (after colors.inc, as scenes do) by
# a scene that is then evaluated. Skipped without Debian's povray-includes.
. "$top_srcdir/tests/lib.sh"
incdir=/usr/share/povray-3.7/include
if [ ! -f "$incdir/colors.inc" ]; then
  echo "POV-Ray's include files are not installed (Debian package povray-includes): skipped"
  exit 77
fi
cd "$scratch"
for inc in colors.inc textures.inc metals.inc golds.inc glass.inc woods.inc woodmaps.inc \
    stones.inc stones1.inc stones2.inc finish.inc shapes.inc consts.inc math.inc transforms.inc \
    skies.inc rand.inc strings.inc arrays.inc; do
  printf '#version 3.7;\n#include "colors.inc"\n#include "%s"\n' "$inc" > "inc.pov"
  if "$PENUMBRA" --dump-scene inc.pov > /dev/null 2> err.txt; then ok "$inc evaluates"
  else not_ok "$inc: $(head -n 3 err.txt)"; fi
done
finish
