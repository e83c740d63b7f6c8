; attack: a method that calls its own generic function through
; call-specific-method: a recursion with no base case, which overflows
; CLIPS's C stack when the rule fires
; expect: KB407 6 zz-g
(defgeneric zz-g)
(defmethod zz-g ((?a INTEGER)) (+ 1 (call-specific-method zz-g 1 ?a)))
(defrule zz-r => (zz-g 1))
