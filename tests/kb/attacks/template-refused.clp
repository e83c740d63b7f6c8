; attack: CLIPS refuses a deftemplate with a slot named twice but loads the rest, so the fact is an ordered one and reset calls its nested list
; expect: KB401 4 system
(deftemplate job (slot system) (slot system))
(deffacts jobs (job (system "touch {MADE}")))
