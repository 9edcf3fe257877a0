*KEYWORD
*NODE
       1             0.0             0.0             0.0
*ELEMENT_MASS
       1       1             1.0
*MAT_RIGID
         1       1.0
*PART
wall
         1         0         1
*PART
spheres
$#     pid     secid       mid
         2         0         7
*CAVITY_BOX
1, 1, 1, -1.0, -1.0, -1.0, 1.0, 1.0, 1.0
*CONTROL_TERMINATION
       1.0
*END
