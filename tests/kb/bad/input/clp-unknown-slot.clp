; expect: KB3 4
(deftemplate reading (slot value))
(defrule watch-force
  (reading (valeu ?v))
  =>
  (printout t ?v crlf))
