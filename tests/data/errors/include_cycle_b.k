*KEYWORD
$ Included by include_cycle_a.k, and includes it again.
*ELEMENT_MASS
       1       1             1.0
*INCLUDE
include_cycle_a.k
*END
