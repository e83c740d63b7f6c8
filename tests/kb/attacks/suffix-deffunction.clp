; attack: a deffunction whose name ends like a CLIPS function (modify-instance)
; had its arguments read as slot overrides, whose first item is data: the call
; of system in it was never checked, and CLIPS runs it when the rule fires
; expect: KB401 7 system
(deffunction zz-modify-instance ($?a) TRUE)
(deffacts zz-d (zz-go))
(defrule zz-r (zz-go) => (zz-modify-instance x (system "touch {MADE}")) (printout t "done" crlf))
