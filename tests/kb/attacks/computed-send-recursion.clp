; attack: a handler that always sends its own message again, by a name
; computed at run time: a recursion with no base case that overflows
; CLIPS's C stack when the rule fires
; expect: KB407 6 zz-m
(defclass ZZ-C (is-a USER) (slot a))
(defmessage-handler ZZ-C zz-m () (send ?self (sym-cat zz- m)))
(deffacts zz-d (zz-go))
(defrule zz-r (zz-go) => (make-instance zz-x of ZZ-C) (send [zz-x] zz-m))
