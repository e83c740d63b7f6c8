;;; One unsafe call in every call position; the test reads the expected
;;; line and function from the expect comment on each line.
(defglobal ?*log* = (open "x.txt" out))                       ; expect: open
(deftemplate reading
  (slot value (default (system "touch pwned")))                ; expect: system
  (slot at (default-dynamic (remove "kb/taxonomy.yaml"))))     ; expect: remove
(defrule r-action
  (reading (value ?v))
  =>
  (eval "(system \"ls\")"))                                     ; expect: eval
(defrule r-test
  (reading (value ?v))
  (test (build "(defrule x =>)"))                               ; expect: build
  =>)
(defrule r-predicate
  (reading (value ?v&:(rename "a" "b")))                        ; expect: rename
  =>)
(defrule r-return-value
  (reading (value =(funcall (sym-cat sys tem) "ls")))           ; expect: funcall
  =>)
(defrule r-nested
  (reading (value ?v))
  =>
  (if (> ?v 1) then (progn (bind ?x (load "evil.clp")))))      ; expect: load
(defrule r-salience
  (declare (salience (batch "cmds.bat")))                      ; expect: batch
  (reading)
  =>)
(deffunction f-body (?x)
  (dribble-on "session.log"))                                   ; expect: dribble-on
(defmethod m-body ((?x INTEGER (save-facts "f.txt")))          ; expect: save-facts
  (bsave "image.bin"))                                          ; expect: bsave
(defclass THING (is-a USER)
  (slot s (default (exit))))                                    ; expect: exit
(defmessage-handler THING greet ()
  (load* "evil.clp"))                                           ; expect: load*
(deffacts facts-call
  (reading (value (system "id"))))                              ; expect: system
(definstances inst
  (t1 of THING (s (remove "x"))))                               ; expect: remove
(system "rm -rf /")                                             ; expect: system
(defrule r-assert-ordered
  =>
  (assert (note (open "y" w))))                                 ; expect: open
(defrule r-unknown
  =>
  (shell-out "ls"))                                             ; expect: shell-out
