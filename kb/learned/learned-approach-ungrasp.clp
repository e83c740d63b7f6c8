;;; kb/learned/learned-approach-ungrasp.clp: diagnosis rules of the built-in KB for approach-ungrasp.
;;; Made by examples/scripts/regenerate-learned.sh (cellsup demo --train-only --seed 0
;;; --episodes 60 --nominal-runs 12 --stop R1.2 --transform R5.2 --partition binary):
;;; SKIL on the simulated cell's training.
;;; Generated: never edit by hand; run the script again to change them.
;;; Every rule first matches (deviation (episode ?e) (operation approach-ungrasp)): it classifies
;;; only deviations of approach-ungrasp.
;;; learned-approach-ungrasp.clp: rules learned by cellsup (Skil: stop=R1.2, transform_features=R5.2, partition=binary, confidence=0.975).
;;; Generated file: never edit by hand; relearn with `cellsup learn`.
;;; 8 rules, 7 decisions, 15 tree nodes.
;;; operation approach-ungrasp: 60 examples from (demo --out)/examples.db

(defrule learned-approach-ungrasp-1
  "leaf 1: support 20, training error 0.00; slope_Fz in ]-inf, -6.25[; mean_Tz_2of3 in ]-inf, 0.284["
  (deviation (episode ?e) (operation approach-ungrasp))
  (feature (episode ?e) (name slope_Fz) (value ?v1&:(< ?v1 -6.25)))
  (feature (episode ?e) (name mean_Tz_2of3) (value ?v2&:(< ?v2 0.284)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-approach-ungrasp-1) (support 20) (error 0.0)))
  (assert (classification (episode ?e) (attribute part_status) (value moved)
                          (rule learned-approach-ungrasp-1) (support 20) (error 0.0)))
  (assert (classification (episode ?e) (attribute failure_type) (value obstruction)
                          (rule learned-approach-ungrasp-1) (support 20) (error 0.0))))

(defrule learned-approach-ungrasp-2
  "leaf 2: support 5, training error 0.40; slope_Fz in [-6.25, -1.82857[; mean_Tz_2of3 in ]-inf, 0.284["
  (deviation (episode ?e) (operation approach-ungrasp))
  (feature (episode ?e) (name slope_Fz) (value ?v1&:(>= ?v1 -6.25)&:(< ?v1 -1.8285714285714285)))
  (feature (episode ?e) (name mean_Tz_2of3) (value ?v2&:(< ?v2 0.284)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-approach-ungrasp-2) (support 5) (error 0.0)))
  (assert (classification (episode ?e) (attribute part_status) (value moved)
                          (rule learned-approach-ungrasp-2) (support 5) (error 0.4)))
  (assert (classification (episode ?e) (attribute failure_type) (value obstruction)
                          (rule learned-approach-ungrasp-2) (support 5) (error 0.2))))

(defrule learned-approach-ungrasp-3
  "leaf 3: support 5, training error 0.60; slope_Fz in ]-inf, -1.82857[; mean_Tz_2of3 in [0.284, +inf[; slope_Tz in ]-inf, 0.0552679["
  (deviation (episode ?e) (operation approach-ungrasp))
  (feature (episode ?e) (name slope_Fz) (value ?v1&:(< ?v1 -1.8285714285714285)))
  (feature (episode ?e) (name mean_Tz_2of3) (value ?v2&:(>= ?v2 0.284)))
  (feature (episode ?e) (name slope_Tz) (value ?v3&:(< ?v3 0.055267857142857146)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-approach-ungrasp-3) (support 5) (error 0.0)))
  (assert (classification (episode ?e) (attribute part_status) (value lost)
                          (rule learned-approach-ungrasp-3) (support 5) (error 0.0)))
  (assert (classification (episode ?e) (attribute failure_type) (value collision)
                          (rule learned-approach-ungrasp-3) (support 5) (error 0.4)))
  (assert (classification (episode ?e) (attribute collision_type) (value part)
                          (rule learned-approach-ungrasp-3) (support 5) (error 0.3333))))

(defrule learned-approach-ungrasp-4
  "leaf 4: support 3, training error 0.33; slope_Fz in ]-inf, -1.82857[; mean_Tz_2of3 in [0.284, +inf[; slope_Tz in [0.0552679, +inf["
  (deviation (episode ?e) (operation approach-ungrasp))
  (feature (episode ?e) (name slope_Fz) (value ?v1&:(< ?v1 -1.8285714285714285)))
  (feature (episode ?e) (name mean_Tz_2of3) (value ?v2&:(>= ?v2 0.284)))
  (feature (episode ?e) (name slope_Tz) (value ?v3&:(>= ?v3 0.055267857142857146)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-approach-ungrasp-4) (support 3) (error 0.0)))
  (assert (classification (episode ?e) (attribute part_status) (value moved)
                          (rule learned-approach-ungrasp-4) (support 3) (error 0.0)))
  (assert (classification (episode ?e) (attribute failure_type) (value obstruction)
                          (rule learned-approach-ungrasp-4) (support 3) (error 0.3333))))

(defrule learned-approach-ungrasp-5
  "leaf 5: support 5, training error 0.40; slope_Fz in [-1.82857, +inf[; slope_Fx in ]-inf, 4.55603[; mean_Fx_1of3 in ]-inf, -3.6["
  (deviation (episode ?e) (operation approach-ungrasp))
  (feature (episode ?e) (name slope_Fz) (value ?v1&:(>= ?v1 -1.8285714285714285)))
  (feature (episode ?e) (name slope_Fx) (value ?v2&:(< ?v2 4.556034862917283)))
  (feature (episode ?e) (name mean_Fx_1of3) (value ?v3&:(< ?v3 -3.6)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-approach-ungrasp-5) (support 5) (error 0.0)))
  (assert (classification (episode ?e) (attribute part_status) (value ok)
                          (rule learned-approach-ungrasp-5) (support 5) (error 0.0)))
  (assert (classification (episode ?e) (attribute failure_type) (value collision)
                          (rule learned-approach-ungrasp-5) (support 5) (error 0.0)))
  (assert (classification (episode ?e) (attribute collision_type) (value tool)
                          (rule learned-approach-ungrasp-5) (support 5) (error 0.4))))

(defrule learned-approach-ungrasp-6
  "leaf 6: support 16, training error 0.00; slope_Fz in [-1.82857, +inf[; slope_Fx in ]-inf, 4.55603[; mean_Fx_1of3 in [-3.6, +inf[; mean_Fy_2of3 in ]-inf, 2.9["
  (deviation (episode ?e) (operation approach-ungrasp))
  (feature (episode ?e) (name slope_Fz) (value ?v1&:(>= ?v1 -1.8285714285714285)))
  (feature (episode ?e) (name slope_Fx) (value ?v2&:(< ?v2 4.556034862917283)))
  (feature (episode ?e) (name mean_Fx_1of3) (value ?v3&:(>= ?v3 -3.6)))
  (feature (episode ?e) (name mean_Fy_2of3) (value ?v4&:(< ?v4 2.9000000000000004)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value normal)
                          (rule learned-approach-ungrasp-6) (support 16) (error 0.0)))
  (assert (classification (episode ?e) (attribute part_status) (value ok)
                          (rule learned-approach-ungrasp-6) (support 16) (error 0.0))))

(defrule learned-approach-ungrasp-7
  "leaf 7: support 3, training error 0.67; slope_Fz in [-1.82857, +inf[; slope_Fx in ]-inf, 4.55603[; mean_Fx_1of3 in [-3.6, +inf[; mean_Fy_2of3 in [2.9, +inf["
  (deviation (episode ?e) (operation approach-ungrasp))
  (feature (episode ?e) (name slope_Fz) (value ?v1&:(>= ?v1 -1.8285714285714285)))
  (feature (episode ?e) (name slope_Fx) (value ?v2&:(< ?v2 4.556034862917283)))
  (feature (episode ?e) (name mean_Fx_1of3) (value ?v3&:(>= ?v3 -3.6)))
  (feature (episode ?e) (name mean_Fy_2of3) (value ?v4&:(>= ?v4 2.9000000000000004)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-approach-ungrasp-7) (support 3) (error 0.0)))
  (assert (classification (episode ?e) (attribute part_status) (value ok)
                          (rule learned-approach-ungrasp-7) (support 3) (error 0.3333)))
  (assert (classification (episode ?e) (attribute failure_type) (value collision)
                          (rule learned-approach-ungrasp-7) (support 3) (error 0.3333)))
  (assert (classification (episode ?e) (attribute collision_type) (value part)
                          (rule learned-approach-ungrasp-7) (support 3) (error 0.5))))

(defrule learned-approach-ungrasp-8
  "leaf 8: support 3, training error 0.33; slope_Fz in [-1.82857, +inf[; slope_Fx in [4.55603, +inf["
  (deviation (episode ?e) (operation approach-ungrasp))
  (feature (episode ?e) (name slope_Fz) (value ?v1&:(>= ?v1 -1.8285714285714285)))
  (feature (episode ?e) (name slope_Fx) (value ?v2&:(>= ?v2 4.556034862917283)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-approach-ungrasp-8) (support 3) (error 0.0)))
  (assert (classification (episode ?e) (attribute part_status) (value lost)
                          (rule learned-approach-ungrasp-8) (support 3) (error 0.0)))
  (assert (classification (episode ?e) (attribute failure_type) (value collision)
                          (rule learned-approach-ungrasp-8) (support 3) (error 0.0)))
  (assert (classification (episode ?e) (attribute collision_type) (value part)
                          (rule learned-approach-ungrasp-8) (support 3) (error 0.3333))))
