*KEYWORD
*TITLE
Threads test: the W1b settled bed of 1000 spheres, 1500 steps, with every output
$ tests/regression/test_threads.cpp runs it at 1, 2 and 3 threads and compares the outputs byte
$ for byte. Spheres 101 and 1100 are in the history; frames every 500 steps.
*PARAMETER
R LX, 1.587500000e-02
R LY, 1.587500000e-02
R LZ, 2.698750000e-02
I NSTEPS, 1500
*INCLUDE
../../../input_decks/bench/include/steel_in_a_box.k
../../../input_decks/bench/include/settled_N1000.k
*NODE
1, 0.0, 0.0, 0.0
*BOUNDARY_SPC_NODE
1, 0, 1, 1, 1, 1, 1, 1
*CONTROL_TERMINATION
1.0, &NSTEPS
*DATABASE_HISTORY_NODE
101, 1100
*DATABASE_NODOUT
1.0e-5
*DATABASE_GLSTAT
1.0e-5
*DATABASE_VTK
1.0e-4
*END
