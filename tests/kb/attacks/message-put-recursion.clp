; attack: a put-<slot> handler that message-modifies its own slot again:
; CLIPS sends put-a for the slot value, a recursion with no base case that
; overflows CLIPS's C stack when the rule fires
; expect: KB407 6 put-a
(defclass ZZ-C (is-a USER) (slot a))
(defmessage-handler ZZ-C put-a after ($?v) (message-modify-instance ?self (a 1)))
(deffacts zz-d (zz-go))
(defrule zz-r (zz-go) => (make-instance zz-x of ZZ-C) (message-modify-instance [zz-x] (a 2)))
