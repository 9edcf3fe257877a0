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
*DEFINE_CURVE
$#    lcid      sidr       sfa       sfo
         1
                 0.0                 0.0
                 1.0                 1.0
*LOAD_NODE_POINT
$#     nid       dof      lcid        sf
         1         3         3       1.0
*CONTROL_TERMINATION
       1.0
*END
