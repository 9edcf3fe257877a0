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
*CONTROL_TERMINATION
       1.0
*DATABASE_NODOUT
    1.0e-4
*DATABASE_HISTORY_NODE
$#     id1       id2
         1         8
*END
