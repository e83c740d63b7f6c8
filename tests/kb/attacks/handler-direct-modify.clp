; attack: an around handler of direct-modify hands CLIPS's own handler an
; integer where it expects its internal list of slot changes; CLIPS reads it
; as a pointer (raw CLIPS dies of it when the rule modifies the instance)
; expect: KB403 6 direct-modify
(defclass ZZ-C (is-a USER) (slot a))
(defmessage-handler ZZ-C direct-modify around ($?a) (override-next-handler 12345))
(definstances zz-i (zz-x of ZZ-C (a 1)))
(deffacts zz-d (zz-go))
(defrule zz-r (zz-go) => (modify-instance [zz-x] (a 2)))
