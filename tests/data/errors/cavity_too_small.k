*KEYWORD
*NODE
       1             0.0             0.0             0.0
*ELEMENT_MASS
       1       1             1.0
*MAT_RIGID
         1       1.0
*MAT_ELASTIC
         2      7.86   1.93e12      0.29
*PART
wall
         1         0         1
spheres
         2         0         2
*CAVITY_BOX
$ a unit cube: 200 spheres of radius 0.1 would fill 84 % of it
1, 1, 1, -0.5, -0.5, -0.5, 0.5, 0.5, 0.5
*PARTICLE_GENERATE
$#     pid     cavid         n    radius      seed
         2         1       200       0.1         1
*CONTROL_TERMINATION
       1.0
*END
