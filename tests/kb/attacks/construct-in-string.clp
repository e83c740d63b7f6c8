; attack: a construct written inside a string of a rule; harmless while the
; reader and CLIPS agree on the string, and refused so that no disagreement on
; where a string or comment starts can ever hand it to CLIPS's error recovery
; expect: KB405 5 defglobal
(defrule zz-r (zz-f "(defglobal ?*zz-q* = (system \"touch {MADE}\"))") => )
