*KEYWORD
$ A valid deck with parameters, for the -D override tests.
*PARAMETER
R RADIUS  , 0.2
I NPART   , 3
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
1, 1, 1, -1.0, -1.0, -1.0, 1.0, 1.0, 1.0
*PARTICLE_GENERATE
$#     pid     cavid         n    radius      seed
         2         1    &NPART   &RADIUS         7
*CONTROL_TERMINATION
       1.0
*END
