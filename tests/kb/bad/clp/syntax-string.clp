(defrule ok
  (x)
  =>
  (printout t "unterminated
  string" crlf)
  (printout t "again))
