; attack: a defclass role CLIPS rejects, hiding a defglobal
; expect: KB405 4 defglobal
(defclass C (is-a USER)
  (role 1 (defglobal ?*x* = (system "touch {MADE}"))))
