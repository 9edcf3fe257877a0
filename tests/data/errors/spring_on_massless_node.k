*KEYWORD
$ The grounded spring holds node 2, which has no mass: its acceleration would be infinite
*NODE
1
2, 1.0
*ELEMENT_MASS
1, 1, 1.0
*ELEMENT_SPRING_GROUND
1, 2, 3, 1.0e3, 0.0
*MAT_RIGID
1, 1.0
*PART
wall
1, 0, 1
*CAVITY_CYLINDER
1, 1, 1, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0
0.1, 1.0
*CONTROL_TERMINATION
1.0
*END
