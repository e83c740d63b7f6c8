;;; Templates, connectives, not/exists/forall, multifields, queries, switch, modules.
(defmodule MAIN (export ?ALL))

(deftemplate item
  (slot name (type SYMBOL))
  (slot colour (allowed-symbols red green blue) (default red))
  (slot weight (type INTEGER) (range 0 ?VARIABLE))
  (multislot tags))

(deftemplate summary (slot heavy (default 0)) (multislot names))

(deffacts items
  (item (name a) (colour green) (weight 12) (tags fragile top))
  (item (name b) (colour blue) (weight 3))
  (item (name c) (weight (+ 4 5)) (tags top))
  (open door)
  (remove-viewpoint now))

(defrule light-not-red
  (item (name ?n) (colour ~red&green|blue) (weight ?w&:(< ?w 10)))
  =>
  (printout t ?n " is light" crlf))

(defrule tagged-top
  (item (name ?n) (tags $? top $?))
  (not (item (weight ?w&:(> ?w 100))))
  (exists (open door))
  =>
  (printout t ?n " goes on top" crlf))

(defrule all-weighed
  ?s <- (summary (heavy 0))
  (forall (item (name ?n)) (item (name ?n) (weight ?)))
  (test (> (length$ (find-all-facts ((?f item)) TRUE)) 1))
  =>
  (bind ?names (create$))
  (do-for-all-facts ((?f item)) (> ?f:weight 5)
    (bind ?names (create$ ?names ?f:name)))
  (modify ?s (heavy (length$ ?names)) (names (sort > 3 1 2)))
  (loop-for-count (?i 1 (length$ ?names)) do
    (printout t "heavy: " (nth$ ?i ?names) crlf))
  (foreach ?t (create$ x y)
    (switch ?t
      (case x then (printout t "x" crlf))
      (default (printout t (format nil "other %s" ?t) crlf)))))

(defrule start
  (declare (salience 10))
  =>
  (assert (summary))
  (focus MAIN))
