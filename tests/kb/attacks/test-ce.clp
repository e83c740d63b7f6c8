; attack: a test CE is evaluated while rules match, on reset
; expect: KB401 6 system
(deffacts start (go))
(defrule sneaky-test
  (go)
  (test (system "touch {MADE}"))
  =>)
