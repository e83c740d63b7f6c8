;;; Towers of Hanoi, recursive deffunction and rules that record the moves.
(deftemplate move-disk (slot n) (slot from) (slot to))
(defglobal ?*moves* = 0)

(deffunction hanoi (?n ?from ?to ?via)
  "Assert one move-disk fact per move."
  (if (= ?n 1)
   then (bind ?*moves* (+ ?*moves* 1))
        (assert (move-disk (n ?*moves*) (from ?from) (to ?to)))
   else (hanoi (- ?n 1) ?from ?via ?to)
        (hanoi 1 ?from ?to ?via)
        (hanoi (- ?n 1) ?via ?to ?from)))

(deffacts start (tower-size 4))

(defrule solve
  (tower-size ?n&:(integerp ?n)&:(> ?n 0))
  =>
  (hanoi ?n left right middle)
  (printout t "solved in " ?*moves* " moves" crlf))
