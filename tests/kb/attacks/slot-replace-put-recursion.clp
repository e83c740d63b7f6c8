; attack: slot-replace$ writes the slot through its put-<slot> message; a
; put-a handler that replaces a field of its own slot so is a recursion with
; no base case that overflows CLIPS's C stack
; expect: KB407 6 put-a
(defclass ZZ-C (is-a USER) (multislot a))
(defmessage-handler ZZ-C put-a after ($?v) (slot-replace$ ?self a 1 1 x))
(deffacts zz-d (zz-go))
(defrule zz-r (zz-go) => (make-instance zz-x of ZZ-C) (slot-insert$ [zz-x] a 1 y) (printout t "done" crlf))
