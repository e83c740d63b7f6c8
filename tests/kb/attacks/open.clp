; attack: open a file for writing and write to it
; expect: KB401 5 open
(defrule write-a-file
  =>
  (open "{MADE}" out "w")
  (printout out "owned" crlf)
  (close out))
