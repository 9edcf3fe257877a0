*KEYWORD
$ memory_1M.k: one million 1/16 in steel spheres generated at random in an 8 x 8 x 8 in box
$ (a quarter of its volume), listed once and stepped 1000 steps of 1e-7 s, for the peak memory:
$   /usr/bin/time -v build/pdamp run input_decks/bench/memory_1M.k -o /tmp/memory_1M
*TITLE
1 000 000 steel spheres generated in a box, 1000 steps (memory check)
*UNITS
in, lbf-s^2/in, s
*NODE
       1             0.0             0.0             0.0
*BOUNDARY_SPC_NODE
         1         0         1         1         1         1         1         1
*MAT_ELASTIC
1, 7.33e-4, 29.0e6, 0.29
*MAT_RIGID
2, 7.33e-4, 29.0e6, 0.29
*PART
spheres
1, 0, 1
walls
2, 0, 2
*CAVITY_BOX
1, 1, 2, -4.0, -4.0, 0.0, 4.0, 4.0, 8.0
*PARTICLE_GENERATE
1, 1, 1000000, 0.03125, 3, 101
*CONTACT_PARTICLE
0.3, 0.3, 3, 0.0, 2, 0.8
*LOAD_BODY_GRAVITY
0.0, 0.0, -386.09
*CONTROL_TERMINATION
1.0, 1000
*CONTROL_TIMESTEP
1.0e-7
*DATABASE_GLSTAT
1.0e-5
*END
