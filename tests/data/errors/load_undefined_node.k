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
*CAVITY_BOX
1, 1, 1, -1.0, -1.0, -1.0, 1.0, 1.0, 1.0
*LOAD_NODE_SINE
$#     nid       dof      ampl      freq
         1         3       1.0     100.0
         9         3       1.0     100.0
*CONTROL_TERMINATION
       1.0
*END
