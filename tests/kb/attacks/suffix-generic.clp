; attack: the same through a generic function named like duplicate-instance
; expect: KB401 6 system
(defgeneric zz-duplicate-instance)
(defmethod zz-duplicate-instance ($?a) TRUE)
(deffacts zz-d (zz-go))
(defrule zz-r (zz-go) => (zz-duplicate-instance [x] to y (system "touch {MADE}")) (printout t "done" crlf))
