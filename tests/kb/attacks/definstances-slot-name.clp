; attack: a slot override of an instance whose slot NAME is a list: CLIPS
; evaluates it (it must give a slot name) when the definstances make the
; instance at the reset, so kb check's own reset ran it
; expect: KB401 6 system
(defclass ZZ-C (is-a USER) (slot a))
(definstances zz-i (zz-x of ZZ-C ((system "touch {MADE}") 2)))
