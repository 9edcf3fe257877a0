*KEYWORD
*PARAMETER
R MASS    , 1.0
*NODE
       1             0.0             0.0             0.0
*ELEMENT_MASS
$#   eid     nid            mass     pid
       1       1           &NOPE
*END
