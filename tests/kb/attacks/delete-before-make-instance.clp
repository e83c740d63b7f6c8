; attack: make-instance of a name that exists already first deletes the old
; instance, sending it delete; a delete handler that makes the instance again
; is a recursion with no base case that overflows CLIPS's C stack
; expect: KB407 6 delete
(defclass ZZ-C (is-a USER) (slot a))
(defmessage-handler ZZ-C delete before () (make-instance zz-x of ZZ-C))
(deffacts zz-d (zz-go))
(defrule zz-r (zz-go) => (make-instance zz-x of ZZ-C) (make-instance zz-x of ZZ-C) (printout t "made" crlf))
