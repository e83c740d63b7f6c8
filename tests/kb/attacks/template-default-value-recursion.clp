; attack: deftemplate-slot-default-value evaluates the slot's default-dynamic,
; which calls the function asking for it: a recursion with no base case that
; overflows CLIPS's C stack when the rule fires
; expect: KB407 6 zz-t
(deffunction zz-f () 1)
(deftemplate zz-t (slot a (default-dynamic (zz-f))))
(deffunction zz-f () (deftemplate-slot-default-value zz-t a))
(deffacts zz-d (zz-go))
(defrule zz-r (zz-go) => (printout t (zz-f) crlf))
