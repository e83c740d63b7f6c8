; attack: a create handler that makes an instance of its own class: CLIPS
; sends create to every instance it makes, a recursion with no base case
; that overflows CLIPS's C stack when the rule fires
; expect: KB407 6 create
(defclass ZZ-C (is-a USER) (slot a))
(defmessage-handler ZZ-C create after () (make-instance of ZZ-C))
(deffacts zz-d (zz-go))
(defrule zz-r (zz-go) => (make-instance zz-x of ZZ-C))
