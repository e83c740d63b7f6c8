; attack: a deffunction that calls itself as the first operand of 'and': the
; first operand is always evaluated, a recursion with no base case that
; overflows CLIPS's C stack when the rule fires
; expect: KB407 5 zz-f
(deffunction zz-f () (and (zz-f) TRUE))
(deffacts zz-d (zz-go))
(defrule zz-r (zz-go) => (zz-f) (printout t "done" crlf))
