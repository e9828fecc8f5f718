#!/bin/sh
# geometry.sh — the same scene (spheres, a box, a torus and a mesh on a plane, lit from the
# side so that shadows and self-shadowing show) scaled by 1e-4 … 1e5, camera and light
# included: every scale must render like scale 1 (PSNR >= 35 dB): no shadow acne, no light
# leaking, whatever the scene's size.
. "$top_srcdir/tests/lib.sh"
cd "$scratch"
scene() {
  cat <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare S = $1;
camera { location <0, 2, -5> * S look_at <0, 0.5, 0> * S angle 50 }
light_source { <-4, 5, -3> * S color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
plane { y, 0 scale S pigment { color rgb 0.8 } }
sphere { <-1.2, 0.6, 0>, 0.6 scale S pigment { color rgb <1, 0.3, 0.3> } }
box { <0.2, 0, -0.4>, <1, 0.8, 0.4> rotate <0, 25, 0> scale S pigment { color rgb <0.3, 1, 0.3> } }
torus { 0.5, 0.15 rotate <60, 0, 0> translate <0, 0.7, 1.5> scale S pigment { color rgb <0.3, 0.3, 1> } }
mesh { triangle { <1.5, 0, -1>, <2.5, 0, -1>, <2, 1.2, -0.5> } triangle { <2.5, 0, -1>, <2.5, 0, 0>, <2, 1.2, -0.5> }
  scale S pigment { color rgb <1, 1, 0.3> } }
POV
}
scene 1 > ref.pov
"$PENUMBRA" -q ref.pov +W160 +H120 -o ref.png || { not_ok "scale 1: penumbra failed"; finish; }
for s in 1e-4 1e-3 1e-2 0.1 10 100 1e3 1e4 1e5; do
  scene "$s" > "s_$s.pov"
  "$PENUMBRA" -q "s_$s.pov" +W160 +H120 -o "s_$s.png" || { not_ok "scale $s: penumbra failed"; continue; }
  out=$("$PENUMBRA_COMPARE" ref.png "s_$s.png" --psnr-min 35)
  rc=$?
  echo "# scale $s: $out"
  check "scale $s renders as scale 1 (PSNR >= 35 dB)" [ "$rc" -eq 0 ]
done
finish
