*KEYWORD
$ Regression wrapper: input_decks/examples/temperature.k as shipped (*CONTROL_TEMPERATURE T,
$ *MAT_ADD_TEMPERATURE_CURVES on a rigid wall's E and a Maxwell3 polymer's E0, EINF, TAU and
$ PR, friction curves LCFRIC/LCFRICW; ten polymer balls in a box on a host released from
$ 2 mm; ENDTIM 0.2 s), plus the outputs it lacks.  -D T=... changes the temperature.
$ Nodes: 1 the housing, 2..11 the generated balls.
*INCLUDE
../../../input_decks/examples/temperature.k
*DATABASE_HISTORY_NODE
$#     id1       id2       id3
         1         2        11
*DATABASE_NODOUT
$#      dt
    2.0e-3
*DATABASE_GLSTAT
$#      dt
    2.0e-3
*END
