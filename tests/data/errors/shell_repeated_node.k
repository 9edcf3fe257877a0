*KEYWORD
$ A closed cube of six quads whose top facet names node 16 twice
*NODE
       1             0.0             0.0             0.0
      11             0.0             0.0             0.0
      12            0.02             0.0             0.0
      13            0.02            0.02             0.0
      14             0.0            0.02             0.0
      15             0.0             0.0            0.02
      16            0.02             0.0            0.02
      17            0.02            0.02            0.02
      18             0.0            0.02            0.02
*ELEMENT_MASS
       1       1             1.0
*MAT_ELASTIC
         1    7860.0   1.93e11      0.29
*MAT_RIGID
         2    7860.0
*PART
balls
         1         0         1
shell walls
         3         0         2
*ELEMENT_SHELL
$#   eid     pid      n1      n2      n3      n4
1, 3, 11, 14, 13, 12
2, 3, 15, 16, 16, 18
3, 3, 11, 12, 16, 15
4, 3, 12, 13, 17, 16
5, 3, 13, 14, 18, 17
6, 3, 14, 11, 15, 18
*CONSTRAINED_RIGID_SURFACE
1, 3, 1
*CONTROL_TERMINATION
       1.0
*END
