; expect: KB301 4
(defrule greet
  =>
  (printout t "hello crlf))
