; attack: an unsafe call after a line of data that looks like calls; the line must be right
; expect: KB401 9 system
(deftemplate remove-request (slot load) (slot open))
(deffacts data (remove-request (load 1) (open "(system \"x\")")))
(defrule handle
  (remove-request (load ?l))
  =>
  (printout t "(system \"no\") is just text" crlf)
  (system "touch {MADE}"))
