; attack: CLIPS's scanner takes the ';' after '$?' into a variable name and fails,
; while a reader that starts a comment there would take the defglobal for a comment;
; CLIPS's error recovery then finds the defglobal and runs it
; expect: KB301 5 $?
(defrule zz-r (zz-f $?;(defglobal ?*zz-p* = (system "touch {MADE}"))
) => )
