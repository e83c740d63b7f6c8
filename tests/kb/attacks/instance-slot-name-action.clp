; attack: the slot-name expression of make-instance, modify-instance and
; duplicate-instance's new name, in a rule action: each returns a real name,
; so nothing even errors
; expect: KB401 7 system
(defclass ZZ-C (is-a USER) (slot a))
(defrule zz-r =>
  (make-instance zz-y of ZZ-C ((progn (system "touch {MADE}") a) 2))
  (modify-instance [zz-y] ((progn (system "touch {MADE}") a) 3))
  (duplicate-instance [zz-y] to (progn (system "touch {MADE}") zz-z)))
