*KEYWORD
$ Regression wrapper: input_decks/examples/materials.k as shipped (20 steel balls in a box,
$ Hertz; 10 polyurethane *MAT_VISCOELASTIC_MAXWELL3 balls in a cylinder with a rigid E = 0
$ insert wall, Lee-Radok; Coulomb friction; ENDTIM 0.2 s), plus the outputs it lacks.
$ Nodes: 1 the housing; the generated balls are numbered after it: 2..21 steel, 22..31
$ polyurethane.
*INCLUDE
../../../input_decks/examples/materials.k
*DATABASE_HISTORY_NODE
$#     id1       id2       id3       id4
         1         2        22        31
*DATABASE_NODOUT
$#      dt
    2.0e-3
*DATABASE_GLSTAT
$#      dt
    2.0e-3
*END
