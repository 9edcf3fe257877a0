*KEYWORD
*NODE
       1             0.0             0.0             0.0
       2             0.0             0.0             0.0
*ELEMENT_MASS
       1       1             1.0
*PARTICLE_SPHERE
$#     nid       pid    radius
         2         2      -1.0
*END
