*KEYWORD
*TITLE
Regression: 64 steel spheres in a box shaken at 100 Hz (Hertz + restitution, Mindlin)
$ ---------------------------------------------------------------------------------------------
$ A small deck for tests/regression built from the shipped benchmark pieces: the model of
$ input_decks/bench/include/steel_in_a_box.k (NMODEL 2 with COR 0.6, TMODEL 3 Mindlin spring,
$ mu 0.3, dt 2e-7 s, gravity) and the 64-sphere state of include/w2snap_N64.k, in the box
$ shaken as in input_decks/bench/w2_vibrated_N64.k (z = 0.5 mm sin(2 pi 100 t), Gamma 20),
$ but for 50 ms (250 000 steps, five periods) and with history and energy every 0.5 ms (the shipped W2 deck
$ writes energy only every 1 ms and no history).
$ History: node 1 (the box; 1.rx..rz the spheres' force on it) and spheres 101, 132, 164.
$   pdamp run tests/regression/decks/box_mindlin_shaken.k -o /tmp/w2short
$ ---------------------------------------------------------------------------------------------
*PARAMETER
R LX, 6.350000000e-03
R LY, 6.350000000e-03
R LZ, 1.270000000e-02
R T_END, 0.05
*INCLUDE
../../../input_decks/bench/include/steel_in_a_box.k
../../../input_decks/bench/include/w2snap_N64.k
*NODE
1, 0.0, 0.0, 0.0
*BOUNDARY_SPC_NODE
1, 0, 1, 1, 0, 1, 1, 1
*BOUNDARY_PRESCRIBED_MOTION_NODE
1, 3, 2, 1, 1.0
*DEFINE_CURVE_FUNCTION
1
5.0e-4*sin(2*pi*100*TIME)
*CONTROL_TERMINATION
&T_END
*DATABASE_HISTORY_NODE
1, 101, 132, 164
*DATABASE_NODOUT
5.0e-4
*DATABASE_GLSTAT
5.0e-4
*END
