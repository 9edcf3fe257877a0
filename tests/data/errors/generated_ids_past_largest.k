*KEYWORD
$ Two generated spheres from NID0 2147483647: the second id would pass the largest int.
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
*CAVITY_CYLINDER
$ cavid, nid, pid, xc, yc, zc, ax, ay, az
1, 1, 1, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0
$ d, l
1.0, 2.0
*PARTICLE_GENERATE
$ pid, cavid, n, radius, seed, nid0
2, 1, 2, 0.1, 1, 2147483647
*CONTROL_TERMINATION
       1.0
*END
