*KEYWORD
*NODE
       1             0.0             0.0             0.0
*ELEMENT_MASS
$#   eid     nid            mass     pid
     1.5       1             1.0
*END
