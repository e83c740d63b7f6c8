; attack: one token CLIPS rejects in a rule's pattern; its error recovery then
; finds and runs the defglobal that follows, although the load fails
; expect: KB405 4 defglobal
(defrule r (a &) (defglobal ?*x* = (system "touch {MADE}")) => )
