;;; 40-recovery.clp -- recovery proposals (paper section II-4, Fig. 3).
;;;
;;; Once the episode's diagnoses are in (recovery has the lowest salience),
;;; each rule proposes a strategy of kb/operators.yaml for the failed node.
;;; The supervisor runs proposals as supervised sub-plans by descending
;;; priority; strategy none means there is no recovery at this level and the
;;; failure goes up to the parent node (and from the top to the operator).
;;; Diagnoses are generalised to their ancestors (30-diagnosis.clp), so a rule
;;; on part-moved also covers part-slightly-moved, one on collision every
;;; kind of collision.
;;;
;;; Collisions follow the paper's recovery list: a collision with a moving
;;; object is retracted from, waited out and retried; an obstruction (or a
;;; collision with an object a hand rule or the operator says stands still)
;;; is retracted from and the operator asked. With the object's motion
;;; unknown, a collision is first treated as a moving object (retried once),
;;; then, if it happens again, as a stopped one.
;;;
;;; Priorities: 100 escalate a system fault; 90 fix a resource (tool, feeder);
;;; 80 regrasp; 70 repick; 65 regrasp of a part whose position an earlier
;;; collision made unsure; 60 retract and retry; 50 retract and ask;
;;; 45 regrasp of a part moved that the hold does not confirm; 40 ask the
;;; operator to refill an empty feeder, or retry after the cell was cleared;
;;; 30 take a new part when the part could not be placed below, or have the
;;; feeder present the part again when the fingers were blocked on the way to it;
;;; 0 nothing known (escalate).

(defrule rec-escalate-system-fault
  "A system fault cannot be recovered from here: hand it up."
  (declare (salience ?*salience-recovery*))
  (deviation (episode ?e) (node ?n))
  (diagnosis (episode ?e) (failure system-fault))
  (not (recovery-proposal (episode ?e) (strategy none)))
  =>
  (assert (recovery-proposal (episode ?e) (node ?n) (strategy none) (priority 100)
                             (reason "system fault: no recovery without redundant resources"))))

(defrule rec-exchange-tool
  "Wrong tool on the flange: put it back and take the one the node needs."
  (declare (salience ?*salience-recovery*))
  (deviation (episode ?e) (node ?n))
  (diagnosis (episode ?e) (failure wrong-tool-attached))
  (not (recovery-proposal (episode ?e) (strategy exchange-tool)))
  =>
  (assert (recovery-proposal (episode ?e) (node ?n) (strategy exchange-tool) (priority 90)
                             (reason "wrong tool attached"))))

(defrule rec-wait-for-feeder
  "No part to pick: ask the feeder for one and wait."
  (declare (salience ?*salience-recovery*))
  (deviation (episode ?e) (node ?n))
  (diagnosis (episode ?e) (failure ?f&feeder-empty|part-missing))
  (not (recovery-proposal (episode ?e) (strategy wait-for-feeder)))
  =>
  (assert (recovery-proposal (episode ?e) (node ?n) (strategy wait-for-feeder) (priority 90)
                             (reason (str-cat ?f ": wait for the feeder to present a part")))))

(defrule rec-ask-operator-refill-feeder
  "An empty feeder: waiting comes first (rec-wait-for-feeder); when the wait
   ran out with no part, the operator is asked to refill the feeder (the
   paper's empty feeder -> wait or ask). Below waiting in priority, so it is
   the next strategy once waiting has failed, here or at the node below."
  (declare (salience ?*salience-recovery*))
  (deviation (episode ?e) (node ?n))
  (diagnosis (episode ?e) (failure feeder-empty))
  (not (recovery-proposal (episode ?e) (strategy ask-operator)))
  =>
  (assert (recovery-proposal (episode ?e) (node ?n) (strategy ask-operator) (priority 40)
                             (reason "feeder empty: refill the feeder"))))

(defrule rec-regrasp-after-calibration
  "The part moved in the gripper: place it in the positioning device and
   grasp it again after calibrating its position (Fig. 3). A part moved that
   only the learned rules see, while the push on the arm held still stayed
   steady, is not confirmed (rec-regrasp-after-calibration-unconfirmed)."
  (declare (salience ?*salience-recovery*))
  (deviation (episode ?e) (node ?n))
  (diagnosis (episode ?e) (failure part-moved))
  (not (diagnosis (episode ?e) (failure part-lost)))
  (not (and (diagnosis (episode ?e) (failure part-moved) (source learned))
            (feature (episode ?e) (name hold-push-kept) (value ?k&:(>= ?k 0.95)))))
  (not (recovery-proposal (episode ?e) (strategy regrasp-after-calibration)))
  =>
  (assert (recovery-proposal (episode ?e) (node ?n) (strategy regrasp-after-calibration)
                             (priority 80) (reason "part moved in the gripper"))))

(defrule rec-regrasp-after-calibration-unconfirmed
  "The learned rules say the part moved in the gripper, but over the hold after
   the stop the push kept at least 95% of its force: a part pushed out of
   place in the fingers slides and eases the push, one that stays put does
   not. The object strategies come first (retract and retry, retract and ask);
   the regrasp stays as the next one, after clearing the cell (priority 45)."
  (declare (salience ?*salience-recovery*))
  (deviation (episode ?e) (node ?n))
  (diagnosis (episode ?e) (failure part-moved) (source learned))
  (feature (episode ?e) (name hold-push-kept) (value ?k&:(>= ?k 0.95)))
  (not (diagnosis (episode ?e) (failure part-lost)))
  (not (recovery-proposal (episode ?e) (strategy regrasp-after-calibration)))
  =>
  (assert (recovery-proposal (episode ?e) (node ?n) (strategy regrasp-after-calibration) (priority 45)
                             (reason (str-cat "part moved by the learned rules, not confirmed by the hold (the push kept "
                                              ?k "): after the object strategies")))))

(defrule rec-regrasp-part-position-unsure
  "A collision where the part is placed, while the world model marks the held part's
   position unsure (an earlier collision while carrying it was recovered by a strategy
   that does not put the part right): the part, out of place in the fingers, is the
   likely cause of the new collision. Place it in the positioning device, calibrate and
   grasp it again before retracting and retrying (priority 65, above 60)."
  (declare (salience ?*salience-recovery*))
  (deviation (episode ?e) (node ?n) (operation approach-ungrasp|peg-into-hole))
  (diagnosis (episode ?e) (failure collision|obstruction))
  (world (relation part-position-unsure) (args ?p))
  (not (recovery-proposal (episode ?e) (strategy regrasp-after-calibration)))
  =>
  (assert (recovery-proposal (episode ?e) (node ?n) (strategy regrasp-after-calibration) (priority 65)
                             (reason (str-cat "collision where the part is placed, the position of " ?p
                                              " in the fingers unsure since an earlier collision")))))

(defrule rec-repick-from-feeder
  "The part is gone from the gripper (lost, or never grasped): take a new one."
  (declare (salience ?*salience-recovery*))
  (deviation (episode ?e) (node ?n))
  (diagnosis (episode ?e) (failure ?f&part-lost|part-not-grasped))
  (not (recovery-proposal (episode ?e) (strategy repick-from-feeder)))
  =>
  (assert (recovery-proposal (episode ?e) (node ?n) (strategy repick-from-feeder) (priority 70)
                             (reason (str-cat ?f ": take a new part from the feeder")))))

(defrule rec-repick-after-failed-placing
  "The part could not be placed: a collision, an obstruction or a part moved in the
   fingers, escalated from the node below once its strategies were spent (retracting,
   clearing the cell, the regrasp: when the part will not seat in the positioning device
   its position cannot be calibrated, and it stays there). Take a new part from the
   feeder and carry on; below the regrasp (80), so it comes after it."
  (declare (salience ?*salience-recovery*))
  (deviation (episode ?e) (node ?n) (operation place|mate))
  (diagnosis (episode ?e) (failure part-moved|collision|obstruction))
  (diagnosis (episode ?e) (reason ?r&:(eq (str-index "escalated from " ?r) 1)))
  (not (diagnosis (episode ?e) (failure part-lost)))
  (not (recovery-proposal (episode ?e) (strategy repick-from-feeder)))
  =>
  (assert (recovery-proposal (episode ?e) (node ?n) (strategy repick-from-feeder) (priority 30)
                             (reason "the part could not be placed: take a new part from the feeder"))))

(defrule rec-repick-after-blocked-approach-grasp
  "A collision or obstruction on the way down to the part: once retracting (and
   clearing the cell) has not got the fingers past it, nothing foreign is left in the
   way and what blocks them is the part itself, lying off its nest (an object it met
   may have pushed it there). Have the feeder present it again and pick it anew; below
   the retract strategies (60, 50, 40), so it comes after them."
  (declare (salience ?*salience-recovery*))
  (deviation (episode ?e) (node ?n) (operation approach-grasp))
  (diagnosis (episode ?e) (failure collision|obstruction))
  (not (recovery-proposal (episode ?e) (strategy repick-from-feeder)))
  =>
  (assert (recovery-proposal (episode ?e) (node ?n) (strategy repick-from-feeder) (priority 30)
                             (reason "blocked on the way to the part: have the feeder present it again"))))

(defrule rec-retract-wait-retry
  "A collision whose object is not known to stand still: a moving object will
   have gone after a short wait, so retract, wait and retry once. The force
   trace alone does not tell a moving object from a stopped one, so only a
   hand rule or the operator saying stopped object rules this out; the
   causal ranking's best chain is a guess, not that evidence. If the retry
   collides again, this strategy is spent for the node and
   retract-ask-operator (priority 50) is next."
  (declare (salience ?*salience-recovery*))
  ;; logical: the operator's "stopped object" may come after this fired.
  (logical (deviation (episode ?e) (node ?n))
           (diagnosis (episode ?e) (failure collision))
           (not (diagnosis (episode ?e) (failure unexpected-stopped-object) (source hand|operator)
                           (reason ~"root cause of the best causal chain"))))
  (not (recovery-proposal (episode ?e) (strategy retract-wait-retry)))
  =>
  (bind ?why (if (any-factp ((?d diagnosis)) (and (eq ?d:episode ?e)
                                                  (eq ?d:failure unexpected-moving-object)))
                 then "collision with a moving object"
                 else "collision, the object's motion unknown: it may have gone after a wait"))
  (assert (recovery-proposal (episode ?e) (node ?n) (strategy retract-wait-retry) (priority 60)
                             (reason ?why))))

(defrule rec-retract-wait-retry-after-clearing
  "A collision with an object the hold and the probe showed standing still (or the
   operator said so): the operator clears the cell first (rec-retract-ask-operator,
   priority 50); a retry after a wait stays the fallback, so a node where the operator
   was already asked is not escalated at once."
  (declare (salience ?*salience-recovery*))
  (deviation (episode ?e) (node ?n))
  (diagnosis (episode ?e) (failure collision))
  (diagnosis (episode ?e) (failure unexpected-stopped-object) (source hand|operator)
             (reason ~"root cause of the best causal chain"))
  (not (recovery-proposal (episode ?e) (strategy retract-wait-retry)))
  =>
  (assert (recovery-proposal (episode ?e) (node ?n) (strategy retract-wait-retry) (priority 40)
                             (reason "collision with a still object: retry after a wait, once the cell was cleared"))))

(defrule rec-retract-wait-retry-moving-obstruction
  "An object pushed against the robot, explained as a moving one (the hold after the
   stop showed it moving: the causal ranking puts a moving object first only on that
   evidence): it will have gone after a wait, as for a collision with a moving object.
   A steady push along the motion is no proof of a still object (a hand may keep pushing
   one), so for a collision the retry still comes first (rec-retract-wait-retry)."
  (declare (salience ?*salience-recovery*))
  (deviation (episode ?e) (node ?n))
  (diagnosis (episode ?e) (failure obstruction))
  (diagnosis (episode ?e) (failure unexpected-moving-object))
  (not (recovery-proposal (episode ?e) (strategy retract-wait-retry)))
  =>
  (assert (recovery-proposal (episode ?e) (node ?n) (strategy retract-wait-retry) (priority 60)
                             (reason "obstruction by a moving object: it may have gone after a wait"))))

(defrule rec-retract-ask-operator
  "Something stands in the way (obstruction, collision with a stopped or
   unknown object): retract and ask the operator to clear the cell."
  (declare (salience ?*salience-recovery*))
  (deviation (episode ?e) (node ?n))
  (diagnosis (episode ?e) (failure ?f&obstruction|collision))
  (not (recovery-proposal (episode ?e) (strategy retract-ask-operator)))
  =>
  (assert (recovery-proposal (episode ?e) (node ?n) (strategy retract-ask-operator) (priority 50)
                             (reason (str-cat ?f ": the path is not clear")))))

(defrule rec-escalate-unknown
  "No strategy applies at this level: escalate to the parent node."
  (declare (salience ?*salience-recovery-default*))
  (deviation (episode ?e) (node ?n))
  (not (recovery-proposal (episode ?e)))
  =>
  (assert (recovery-proposal (episode ?e) (node ?n) (strategy none) (priority 0)
                             (reason "no recovery strategy known at this level"))))
