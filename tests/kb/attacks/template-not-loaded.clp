; attack: a fact of a built-in template in a file that defines its own templates, which loads without the built-in rules: CLIPS calls the nested list on reset
; expect: KB401 4 system
(deftemplate note (slot text))
(deffacts readings (sensor (system "touch {MADE}")))
