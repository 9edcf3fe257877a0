*KEYWORD
*TITLE
A bed of 2 000 steel spheres settling in one box: the one-cavity rank-count test deck
$ ---------------------------------------------------------------------------------------------
$ 2 000 spheres of 0.5 mm radius placed at random (SEED 3) in a 10 x 10 x 40 mm steel box on a
$ fixed node, falling under 1e4 m/s^2 (the bottom layers hit the floor and the rest within the
$ run) for STEPS steps (20 000: t = 1.09e-3 s, 40 list builds). One cavity: under mpirun it is
$ split in space over every rank, slabs of cell layers cut anew at each list build
$ (docs/scaling.md); the test checks that the outputs are still the serial run's, byte for byte.
$ Frames and restart files every OUT seconds.
$   mpirun -np 2 build/pdamp run input_decks/studies/ranks/settling_bed_2000.k -o /tmp/bed_2
$ ---------------------------------------------------------------------------------------------
*PARAMETER
I STEPS   , 20000
R OUT     , 5.0e-4
*NODE
1, 0.0, 0.0, 0.0
*ELEMENT_MASS
1, 1, 1.0
*BOUNDARY_SPC_NODE
1, 0, 1, 1, 1, 1, 1, 1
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
1, 1, 2, 0, 0, 0, 0.01, 0.01, 0.04
*PARTICLE_GENERATE
1, 1, 2000, 0.0005, 3
*CONTACT_PARTICLE
0.3, 0.3, 3, 0.0, 2, 0.3
*LOAD_BODY_GRAVITY
0, 0, -1.0e4
*CONTROL_PARTICLE
1.0
*CONTROL_TERMINATION
1.0, &STEPS
*DATABASE_HISTORY_NODE
2, 500, 1000, 2001
*DATABASE_NODOUT
2.0e-5
*DATABASE_GLSTAT
2.0e-5
*DATABASE_VTK
&OUT
*DATABASE_RESTART
&OUT
*END
