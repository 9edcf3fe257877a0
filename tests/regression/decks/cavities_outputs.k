*KEYWORD
$ Regression wrapper: input_decks/examples/cavities.k as shipped (a cylinder along x, a box and
$ a faceted shell cube, each with three 4 mm steel balls; Hertz from *MAT_ELASTIC, Coulomb
$ friction 0.3; two hosts on springs under gravity; ENDTIM 0.2 s), plus the outputs it lacks.
$ The wrapper also throws every ball (*INITIAL_VELOCITY_NODE, 0.2-0.5 m/s with some spin) so
$ that they strike the curved cylinder wall and its end caps, the box walls, the cube's
$ facets, edges and each other within the 0.2 s, with friction sliding at every contact.
$ Nodes: 1 master of cylinder and box, 2 master of the shell cube, 101 (cylinder), 201 (box),
$ 301 (cube).
*INCLUDE
../../../input_decks/examples/cavities.k
*INITIAL_VELOCITY_NODE
$#     nid        vx        vy        vz       vxr       vyr       vzr
       101       0.3       0.2       0.1       0.0      20.0       0.0
       102      -0.2       0.0       0.4       0.0       0.0       0.0
       103      -0.4      -0.3       0.2      10.0       0.0       0.0
       201       0.5       0.3       0.0       0.0       0.0      30.0
       202      -0.3       0.4       0.2       0.0       0.0       0.0
       203       0.0      -0.5       0.3       0.0      15.0       0.0
       301       0.4       0.1       0.3       0.0       0.0       0.0
       302       0.2       0.3      -0.4      25.0       0.0       0.0
       303      -0.3       0.2       0.1       0.0       0.0      10.0
*DATABASE_HISTORY_NODE
$#     id1       id2       id3       id4       id5
         1         2       101       201       301
*DATABASE_NODOUT
$#      dt
    2.0e-3
*DATABASE_GLSTAT
$#      dt
    2.0e-3
*END
