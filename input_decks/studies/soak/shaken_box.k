*KEYWORD
*TITLE
Soak: ten steel spheres shaken in a box on a sprung mass (one batch row: a few tenths of a second)
$ scripts/soak.sh batch runs this deck once per row of a table of gravity values G, kills the batch
$ with kill -9 at random moments, runs it again until every row has ended, and compares the result
$ with an undisturbed batch (docs/reliability.md).
*PARAMETER
R G       , -2000.0
R T_END   , 0.02
*NODE
       1
*ELEMENT_MASS
1, 1, 0.05
*ELEMENT_SPRING_GROUND
1, 1, 3, 2.0e4, 1.0
*BOUNDARY_SPC_NODE
1, 0, 1, 1, 0, 1, 1, 1
*MAT_ELASTIC
1, 7860.0, 1.93e11, 0.29
*MAT_RIGID
2, 7860.0
*PART
balls
1, 0, 1
*PART
walls
2, 0, 2
*CAVITY_BOX
1, 1, 2, 0, 0, 0, 0.01, 0.01, 0.02
*PARTICLE_GENERATE
1, 1, 10, 0.001, 7
*CONTACT_PARTICLE
0.3, 0.3, 3, 0.0, 2, 0.3
*LOAD_BODY_GRAVITY
0, 0, &G
*LOAD_NODE_SINE
1, 3, 0.5, 80.0
*CONTROL_TERMINATION
&T_END
*DATABASE_HISTORY_NODE
1, 2
*DATABASE_NODOUT
1.0e-4
*DATABASE_GLSTAT
1.0e-4
*DATABASE_RESTART
5.0e-3
*END
