; expect: KB401 6
(deftemplate reading (slot value))
(defrule log-reading
  (reading (value ?v))
  =>
  (system "logger " ?v))
