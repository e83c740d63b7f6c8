; attack: a deffunction whose assert-string text calls the deffunction again:
; CLIPS reads the string as a fact and evaluates the call in it, a recursion
; with no base case that overflows CLIPS's C stack when the rule fires
; expect: KB407 5 zz-f
(deffunction zz-f () (assert-string "(zz-w (zz-f))") 1)
(deffacts zz-d (zz-go))
(defrule zz-r (zz-go) => (zz-f) (printout t "done" crlf))
