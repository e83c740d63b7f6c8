;;; A question-and-answer advisor in the style of CLIPS's classic expert
;;; examples (wine, animal, auto): modules that export and import, a
;;; deffunction asking the terminal with (read), certainty factors combined
;;; with fact duplication on, and a formatted report.

(defmodule MAIN (export ?ALL))

(deffunction MAIN::ask (?question $?allowed)
   (printout t ?question " " ?allowed " ")
   (bind ?answer (read))
   (if (lexemep ?answer) then (bind ?answer (lowcase ?answer)))
   (while (not (member$ ?answer ?allowed)) do
      (printout t ?question " ")
      (bind ?answer (read t))
      (if (lexemep ?answer) then (bind ?answer (lowcase ?answer))))
   ?answer)

(deffunction MAIN::ask-line (?question)
   (printout t ?question " ")
   (readline stdin))

(deftemplate MAIN::belief
   (slot name)
   (slot value)
   (slot certainty (default 100.0)))

(defrule MAIN::begin
   (declare (salience 10000))
   =>
   (set-fact-duplication TRUE)
   (set-strategy depth)
   (focus ASKING CHOOSING REPORTING))

(defrule MAIN::combine ""
   (declare (salience 100) (auto-focus TRUE))
   ?a <- (belief (name ?n) (value ?v) (certainty ?c1))
   ?b <- (belief (name ?n) (value ?v) (certainty ?c2))
   (test (neq ?a ?b))
   =>
   (retract ?a)
   (modify ?b (certainty (/ (- (* 100 (+ ?c1 ?c2)) (* ?c1 ?c2)) 100))))

(defmodule ASKING (import MAIN ?ALL) (export ?ALL))

(deftemplate ASKING::question
   (slot about (default ?NONE))
   (slot text (default ?NONE))
   (multislot answers (default ?NONE))
   (slot asked (default FALSE))
   (multislot unless (default ?DERIVE)))

(deffacts ASKING::questions
   (question (about dish) (text "Is the dish meat, fish or greens?") (answers meat fish greens))
   (question (about spice) (unless dish is greens) (text "Is it spicy?") (answers yes no)))

(defrule ASKING::ask-it
   ?q <- (question (asked FALSE) (unless) (text ?t) (about ?a) (answers $?ok))
   =>
   (modify ?q (asked TRUE))
   (assert (belief (name ?a) (value (ask ?t ?ok)))))

(defrule ASKING::skip-it
   ?q <- (question (asked FALSE) (unless ?n is ?v $?rest))
   (belief (name ?n) (value ~?v))
   =>
   (modify ?q (unless ?rest)))

(defrule ASKING::drop-it
   ?q <- (question (asked FALSE) (unless ?n is ?v $?))
   (belief (name ?n) (value ?v))
   =>
   (retract ?q))

(defmodule CHOOSING (import MAIN ?ALL))

(defrule CHOOSING::drink
   (belief (name dish) (value ?d&meat|fish))
   =>
   (assert (belief (name drink) (value (if (eq ?d meat) then red else white)) (certainty 80.0))))

(defmodule REPORTING (import MAIN ?ALL))

(defrule REPORTING::show ""
   ?b <- (belief (name drink) (value ?v) (certainty ?c&:(> ?c 20)))
   =>
   (retract ?b)
   (format t " %-12s %3d%%%n" ?v (integer ?c)))
