; attack: a handler that sends its own message again, by a name computed at
; run time, to an alias of ?self: a recursion with no base case that
; overflows CLIPS's C stack when the rule fires
; expect: KB407 6 zz-m
(defclass ZZ-C (is-a USER))
(defmessage-handler ZZ-C zz-m () (bind ?me ?self) (send ?me (sym-cat zz- m)))
(deffacts zz-d (zz-go))
(defrule zz-r (zz-go) => (send (make-instance zz-x of ZZ-C) zz-m) (printout t "done" crlf))
