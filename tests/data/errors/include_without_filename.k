*KEYWORD
*NODE
       1             0.0             0.0             0.0
*INCLUDE
*ELEMENT_MASS
       1       1             1.0
*END
