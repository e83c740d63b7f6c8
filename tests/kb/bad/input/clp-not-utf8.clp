; expect: KB307 -
(defrule r => (printout t "café" crlf))
