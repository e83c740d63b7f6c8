(deftemplate a (slot b))

(defrule missing-close
  (a (b ?x))
  =>
  (printout t ?x crlf)
