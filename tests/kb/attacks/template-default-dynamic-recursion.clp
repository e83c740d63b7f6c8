; attack: a template slot's default-dynamic calls a function that asserts a
; fact of the template, whose default is evaluated in turn (the function is
; defined again after the template, so that the default can name it): a
; recursion with no base case that overflows CLIPS's C stack
; expect: KB407 7 zz-t
(deffunction zz-f () 1)
(deftemplate zz-t (slot a (default-dynamic (zz-f))))
(deffunction zz-f () (assert (zz-t)) 1)
(deffacts zz-d (zz-go))
(defrule zz-r (zz-go) => (assert (zz-t)) (printout t "done" crlf))
