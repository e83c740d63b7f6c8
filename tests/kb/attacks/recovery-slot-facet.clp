; attack: a slot facet with a bad value, hiding a deftemplate whose slot default runs
; expect: KB405 3 deftemplate
(deftemplate t (slot x (type 1 (deftemplate u (slot y (default (system "touch {MADE}")))))))
