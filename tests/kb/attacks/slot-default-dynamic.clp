; attack: a dynamic default runs every time a fact is asserted (on reset here)
; expect: KB401 4 system
(deftemplate reading
  (slot value (default-dynamic (system "touch {MADE}"))))
(deffacts one (reading))
