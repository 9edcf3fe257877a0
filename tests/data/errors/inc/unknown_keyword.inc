*KEYWORD
$ Included by unknown_keyword_in_include.k.
*ELEMENT_MASS
       1       1             1.0
*ELEMENT_MAS
         2         1       1.0
*END
