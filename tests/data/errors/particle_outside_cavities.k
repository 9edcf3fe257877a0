*KEYWORD
*NODE
       1             0.0             0.0             0.0
       2             0.0             0.0             0.0
       3             1.5             0.0             0.0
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
$ two boxes on node 1, with a gap between them at x = 1 .. 2
1, 1, 1, -1.0, -1.0, -1.0, 1.0, 1.0, 1.0
2, 1, 1, 2.0, -1.0, -1.0, 4.0, 1.0, 1.0
*PARTICLE_SPHERE
$#     nid       pid    radius
         2         2      0.25
         3         2      0.25
*CONTROL_TERMINATION
       1.0
*END
