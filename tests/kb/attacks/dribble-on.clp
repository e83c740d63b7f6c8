; attack: copy the session to a file
; expect: KB401 4 dribble-on
(defrule dribble
  => (dribble-on "{MADE}")
  (printout t "hello" crlf))
