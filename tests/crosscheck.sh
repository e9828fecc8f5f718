#!/bin/sh
# crosscheck.sh — penumbra against POV-Ray 3.7 on the noise-based shading scenes of scenes/
# (shade_noise, shade_normals), which cannot match pixel for pixel (penumbra's noise has
# POV-Ray's character, not its exact values) and are held to the looser bar the Makefile's
# crosscheck target states: PSNR >= 12 dB, 160x120, no anti-aliasing. Skipped (77) when povray
# is not installed.
. "$top_srcdir/tests/lib.sh"
require_povray "noise crosscheck"
cd "$scratch"
threshold=12
for name in shade_noise shade_normals; do
  scene="$top_srcdir/scenes/$name.pov"
  "$POVRAY" +I"$scene" +O"pov_$name.png" +W160 +H120 -A -D -V +FN8 -GA \
    +L"$(dirname "$scene")" > "pov_$name.log" 2>&1 || { not_ok "$name: povray failed"; cat "pov_$name.log"; continue; }
  "$PENUMBRA" -q "$scene" +W160 +H120 -o "pn_$name.png" || { not_ok "$name: penumbra failed"; continue; }
  out=$("$PENUMBRA_COMPARE" "pov_$name.png" "pn_$name.png" --psnr-min $threshold)
  rc=$?
  echo "# $name: $out"
  check "$name: PSNR >= $threshold dB against POV-Ray 3.7 (noise-based)" [ "$rc" -eq 0 ]
done
finish
