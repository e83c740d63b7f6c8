; attack: slot-default-value evaluates a class slot's default-dynamic, which
; calls the function asking for it: a recursion with no base case that
; overflows CLIPS's C stack when the rule fires
; expect: KB407 5 zz-f
(deffunction zz-f () 1)
(defclass ZZ-C (is-a USER) (slot a (default-dynamic (zz-f))))
(deffunction zz-f () (slot-default-value ZZ-C a))
(deffacts zz-d (zz-go))
(defrule zz-r (zz-go) => (printout t (zz-f) crlf))
