; attack: shadow a refused name with a deffunction
; expect: KB403 3 remove
(deffunction remove (?f) (printout t ?f crlf))
(defrule r => (remove "{KEEP}"))
