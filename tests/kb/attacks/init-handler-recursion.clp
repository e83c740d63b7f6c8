; attack: an init handler that makes an instance of its own class: CLIPS
; sends init to the new instance, a recursion with no base case that
; overflows CLIPS's C stack when the rule fires
; expect: KB407 6 init
(defclass ZZ (is-a USER))
(defmessage-handler ZZ init after () (make-instance of ZZ))
(defrule zz-r => (make-instance of ZZ))
