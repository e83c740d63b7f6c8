; attack: a class slot's default-dynamic calls a function that makes an
; instance of the class, whose default is evaluated in turn: a recursion
; with no base case (the function defined again after the class, so that
; the default can name it) that overflows CLIPS's C stack
; expect: KB407 7 init
(deffunction zz-mk () nil)
(defclass ZZ-C (is-a USER) (slot a (default-dynamic (zz-mk))))
(deffunction zz-mk () (make-instance of ZZ-C))
(deffacts zz-d (zz-go))
(defrule zz-r (zz-go) => (make-instance zz-x of ZZ-C))
