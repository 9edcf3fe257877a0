*KEYWORD
*NODE
       1             0.0             0.0             0.0
       2             0.0             0.0             0.1
       3             0.0             0.0             0.2
     201            0.10          -0.001          -0.001
     202           0.102          -0.001          -0.001
     203           0.102           0.001          -0.001
     204            0.10           0.001          -0.001
     205            0.10          -0.001           0.001
     206           0.102          -0.001           0.001
     207           0.102           0.001           0.001
     208            0.10           0.001           0.001
*ELEMENT_MASS
$#   eid     nid            mass     pid
       1       1             0.5
       2       1            0.25
       3       2             1.0
*ELEMENT_SPRING_GROUND
1, 1, 3, 4.0e4, 2.0
*ELEMENT_SPRING
2, 1, 2, 3, 1.0e3, 0.5
*BOUNDARY_SPC_NODE
$#     nid       cid      dofx      dofy      dofz     dofrx     dofry     dofrz
         2         0         1         1         0         1         1         1
         3         0         1         1         1
*BOUNDARY_PRESCRIBED_MOTION_NODE
3, 3, 2, 8, 1.5, 0, 0.4, 0.01
*END
