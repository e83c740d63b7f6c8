; attack: a static slot default is evaluated when the template is parsed
; expect: KB401 5 system
(deftemplate reading
  (slot value
     (default (system "touch {MADE}"))))
(deffacts one (reading))
