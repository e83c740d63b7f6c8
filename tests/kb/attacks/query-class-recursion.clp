; attack: the class of an instance-set query's variable is an expression CLIPS
; always evaluates (even with no instance); here it calls the function the
; query is in, a recursion with no base case that overflows CLIPS's C stack
; expect: KB407 6 zz-f
(defclass ZZ-C (is-a USER))
(deffunction zz-f ())
(deffunction zz-c () (zz-f) ZZ-C)
(deffunction zz-f () (do-for-instance ((?x (zz-c))) TRUE 1) 1)
(deffacts zz-d (zz-go))
(defrule zz-r (zz-go) => (zz-f) (printout t "done" crlf))
