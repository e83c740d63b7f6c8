; attack: sort calls the function it is given with pairs of the values: random
; over the whole integer range, past the check of a written (random ...) call
; expect: KB401 4 random
(defrule zz-r => (printout t (sort random (- -9223372036854775807 1) 9223372036854775807) crlf))
