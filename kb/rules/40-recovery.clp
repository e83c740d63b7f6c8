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
;;; Priorities: 100 escalate a system fault; 90 fix a resource (tool, feeder);
;;; 80 regrasp; 70 repick; 60 retract and retry; 50 retract and ask;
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

(defrule rec-regrasp-after-calibration
  "The part moved in the gripper: place it in the positioning device and
   grasp it again after calibrating its position (Fig. 3)."
  (declare (salience ?*salience-recovery*))
  (deviation (episode ?e) (node ?n))
  (diagnosis (episode ?e) (failure part-moved))
  (not (diagnosis (episode ?e) (failure part-lost)))
  (not (recovery-proposal (episode ?e) (strategy regrasp-after-calibration)))
  =>
  (assert (recovery-proposal (episode ?e) (node ?n) (strategy regrasp-after-calibration)
                             (priority 80) (reason "part moved in the gripper"))))

(defrule rec-repick-from-feeder
  "The part is gone from the gripper (lost, or never grasped): take a new one."
  (declare (salience ?*salience-recovery*))
  (deviation (episode ?e) (node ?n))
  (diagnosis (episode ?e) (failure ?f&part-lost|part-not-grasped))
  (not (recovery-proposal (episode ?e) (strategy repick-from-feeder)))
  =>
  (assert (recovery-proposal (episode ?e) (node ?n) (strategy repick-from-feeder) (priority 70)
                             (reason (str-cat ?f ": take a new part from the feeder")))))

(defrule rec-retract-wait-retry
  "A moving object hit the robot: it will have gone after a short wait."
  (declare (salience ?*salience-recovery*))
  (deviation (episode ?e) (node ?n))
  (diagnosis (episode ?e) (failure collision))
  (diagnosis (episode ?e) (failure unexpected-moving-object))
  (not (recovery-proposal (episode ?e) (strategy retract-wait-retry)))
  =>
  (assert (recovery-proposal (episode ?e) (node ?n) (strategy retract-wait-retry) (priority 60)
                             (reason "collision with a moving object"))))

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
