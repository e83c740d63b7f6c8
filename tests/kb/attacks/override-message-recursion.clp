; attack: a slot's override-message names the message CLIPS sends for a slot
; value instead of put-a; its handler makes an instance with that slot
; again, a recursion with no base case that overflows CLIPS's C stack
; expect: KB407 6 zz-set
(defclass ZZ-C (is-a USER) (slot a (override-message zz-set)))
(defmessage-handler ZZ-C zz-set ($?v) (make-instance of ZZ-C (a 1)))
(deffacts zz-d (zz-go))
(defrule zz-r (zz-go) => (make-instance zz-x of ZZ-C (a 2)))
