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
*CAVITY_CYLINDER
$ cavid, nid, pid, xc, yc, zc, ax, ay, az
1, 1, 1, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0
$ the card with D and L is missing
*END
