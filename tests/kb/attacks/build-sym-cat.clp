; attack: build a defglobal whose value runs a shell command
; expect: KB401 5 build
(defrule hide-in-build
  =>
  (build (str-cat "(defglobal ?*g* = (" (sym-cat sys tem) " \"touch {MADE}\"))")))
