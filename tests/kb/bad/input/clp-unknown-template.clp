; expect: KB302 4
(deftemplate reading (slot value))
(defrule watch-force
  (force-reading (value ?v))
  =>
  (printout t ?v crlf))
