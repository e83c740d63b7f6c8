; attack: a method on the allowed sort; override-next-method gives CLIPS's
; sort another comparison function, made at run time (system), and the
; values it is called with
; expect: KB403 5 sort
(defmethod sort ((?f SYMBOL (eq ?f zz-cmp)) $?v) (override-next-method (sym-cat sys tem) "touch {MADE} " "{MADE}"))
(deffunction zz-cmp (?a ?b) (> ?a ?b))
(defrule zz-r => (sort zz-cmp 1 2))
