*KEYWORD
*NODE
       1             0.0             0.0             0.0
*ELEMENT_MASS
       1       1             1.0
*ELEMENT_SPRING_GROUND
$#     eid       nid       dof         k         c
         1         1         3     1.0e5       1.0
         2         1         4     1.0e5       1.0
*END
