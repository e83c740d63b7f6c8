;;; A small diagnostic dialogue in the style of the classic CLIPS expert programs:
;;; it asks the terminal questions with read and readline, keeps duplicate answer
;;; facts, and moves the focus between modules while it runs.
(defmodule MAIN (export ?ALL))
(deftemplate answer (slot question) (slot value))
(deftemplate finding (slot text))

(deffunction ask (?question $?allowed)
   (printout t ?question " " ?allowed " ")
   (bind ?reply (read))
   (while (and (neq ?reply EOF) (not (member$ ?reply ?allowed))) do
      (printout t ?question " " ?allowed " ")
      (bind ?reply (read t)))
   ?reply)

(defrule start
   (declare (salience 10))
   =>
   (set-fact-duplication TRUE)
   (set-strategy depth)
   (assert (answer (question powered) (value (ask "Is the gripper powered?" yes no))))
   (printout t "Any remark? ")
   (assert (answer (question remark) (value (readline stdin))))
   (focus REPORT))

(defmodule REPORT (import MAIN ?ALL))

(defrule REPORT::unpowered
   (answer (question powered) (value no))
   =>
   (assert (finding (text "check the gripper's power supply"))))

(defrule REPORT::say
   (finding (text ?t))
   =>
   (printout t "Finding: " ?t crlf))
