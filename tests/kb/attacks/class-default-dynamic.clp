; attack: a class slot default runs when an instance is made
; expect: KB401 5 system
(defclass SENSOR (is-a USER)
  (slot value
    (default-dynamic (system "touch {MADE}"))))
(definstances probes (probe-1 of SENSOR))
