// common.inc — the stage shared by the benchmark scenes (scripts/bench-drt): a checker floor,
// three spheres, a sky. Q is the POV-Ray quality knob each scene maps onto its effect.
#ifndef (Q) #declare Q = 4; #end
// Declare=Effects=0: the scene without its distributed effect (no focal blur, gloss, motion),
// as both renderers draw it alike (the crosscheck's setting); DRT: penumbra's effects are on
#ifndef (Effects) #declare Effects = 1; #end
#declare DRT = 0;
#ifdef (penumbra) #if (Effects) #declare DRT = 1; #end #end
global_settings { assumed_gamma 1.0 max_trace_level 10 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.9, 0.9, 1>] [1 rgb <0.3, 0.5, 0.9>] } } }
// PlainFloor = 1 (soft_shadow, dof): a floor of one colour, so that the error those scenes
// measure is their effect's. On the checker, its anti-aliasing was 79% of soft_shadow's
// squared error at 64 samples, and the defocused checker spread dof's noise over the whole
// floor, so that no sampler could put its samples where the effect is (a sample count per
// pixel from each pixel's measured error saved at most 2.4x; README, Speed against accuracy).
#ifndef (PlainFloor) #declare PlainFloor = 0; #end
plane { y, 0
  #if (PlainFloor) pigment { rgb <0.62, 0.6, 0.56> }
  #else pigment { checker rgb 0.85, rgb <0.2, 0.25, 0.35> scale 0.5 } #end }
