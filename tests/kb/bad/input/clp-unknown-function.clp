; expect: KB402 5
(deftemplate reading (slot value))
(defrule scale
  (reading (value ?v))
  => (printout t (rescale ?v 2) crlf))
