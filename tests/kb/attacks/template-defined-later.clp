; attack: a defglobal asserts a fact of a template defined further down; CLIPS reads it as an ordered fact while loading and calls the nested list
; expect: KB401 3 system
(defglobal ?*made* = (assert (job (system "touch {MADE}"))))
(deftemplate job (slot system))
