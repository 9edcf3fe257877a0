*KEYWORD
*NODE
       1             0.0             0.0             0.0
       2             5.0             0.0             0.0
*ELEMENT_MASS
       1       1             1.0
*MAT_RIGID
         1       1.0
*PART
wall
         1         0         1
*CAVITY_BOX
$ cavid, nid, pid, xmin, ymin, zmin, xmax, ymax, zmax
1, 1, 1, -1.0, -1.0, -1.0, 1.0, 1.0, 1.0
2, 2, 1, 4.0, -1.0, -1.0, 6.0, 1.0, 1.0
*CONTROL_TERMINATION
       1.0
*END
