; expect: KB301 3
(deftemplate reading (slot value))
(defrule never-closed
  (reading (value ?v))
  =>
  (printout t ?v crlf)
