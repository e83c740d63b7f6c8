;;; kb/learned/learned-approach-grasp.clp: diagnosis rules of the built-in KB for approach-grasp.
;;; Made by examples/scripts/regenerate-learned.sh (cellsup demo --train-only --seed 0
;;; --episodes 60 --nominal-runs 12 --stop R1.2 --transform R5.2 --partition binary):
;;; SKIL on the simulated cell's training.
;;; Generated: never edit by hand; run the script again to change them.
;;; Every rule first matches (deviation (episode ?e) (operation approach-grasp)): it classifies
;;; only deviations of approach-grasp.
;;; learned-approach-grasp.clp: rules learned by cellsup (Skil: stop=R1.2, transform_features=R5.2, partition=binary, confidence=0.975).
;;; Generated file: never edit by hand; relearn with `cellsup learn`.
;;; 13 rules, 12 decisions, 25 tree nodes.
;;; operation approach-grasp: 60 examples from (demo --out)/examples.db

(defrule learned-approach-grasp-1
  "leaf 1: support 2, training error 0.50; mean_Fz_2of3 in ]-inf, 8.6[; mean_Fx_3of3 in ]-inf, -43.4["
  (deviation (episode ?e) (operation approach-grasp))
  (feature (episode ?e) (name mean_Fz_2of3) (value ?v1&:(< ?v1 8.6)))
  (feature (episode ?e) (name mean_Fx_3of3) (value ?v2&:(< ?v2 -43.4)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-approach-grasp-1) (support 2) (error 0.0)))
  (assert (classification (episode ?e) (attribute failure_type) (value obstruction)
                          (rule learned-approach-grasp-1) (support 2) (error 0.0)))
  (assert (classification (episode ?e) (attribute affected_body) (value tool_tubes)
                          (rule learned-approach-grasp-1) (support 2) (error 0.0)))
  (assert (classification (episode ?e) (attribute obj_size) (value small)
                          (rule learned-approach-grasp-1) (support 2) (error 0.0)))
  (assert (classification (episode ?e) (attribute obj_hardness) (value soft)
                          (rule learned-approach-grasp-1) (support 2) (error 0.5)))
  (assert (classification (episode ?e) (attribute obj_weight) (value high)
                          (rule learned-approach-grasp-1) (support 2) (error 0.5))))

(defrule learned-approach-grasp-2
  "leaf 2: support 10, training error 0.90; mean_Fz_2of3 in ]-inf, 8.6[; mean_Fx_3of3 in [-43.4, +inf[; mean_Fz_3of3 in ]-inf, -64.3["
  (deviation (episode ?e) (operation approach-grasp))
  (feature (episode ?e) (name mean_Fz_2of3) (value ?v1&:(< ?v1 8.6)))
  (feature (episode ?e) (name mean_Fx_3of3) (value ?v2&:(>= ?v2 -43.4)))
  (feature (episode ?e) (name mean_Fz_3of3) (value ?v3&:(< ?v3 -64.3)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-approach-grasp-2) (support 10) (error 0.0)))
  (assert (classification (episode ?e) (attribute failure_type) (value obstruction)
                          (rule learned-approach-grasp-2) (support 10) (error 0.0)))
  (assert (classification (episode ?e) (attribute affected_body) (value fingers)
                          (rule learned-approach-grasp-2) (support 10) (error 0.3)))
  (assert (classification (episode ?e) (attribute fingers_region) (value right)
                          (rule learned-approach-grasp-2) (support 10) (error 0.5714)))
  (assert (classification (episode ?e) (attribute obj_size) (value large)
                          (rule learned-approach-grasp-2) (support 10) (error 0.4)))
  (assert (classification (episode ?e) (attribute obj_hardness) (value soft)
                          (rule learned-approach-grasp-2) (support 10) (error 0.4)))
  (assert (classification (episode ?e) (attribute obj_weight) (value high)
                          (rule learned-approach-grasp-2) (support 10) (error 0.4))))

(defrule learned-approach-grasp-3
  "leaf 3: support 5, training error 0.80; mean_Fz_2of3 in ]-inf, 8.6[; mean_Fx_3of3 in [-43.4, +inf[; mean_Fz_3of3 in [-64.3, +inf["
  (deviation (episode ?e) (operation approach-grasp))
  (feature (episode ?e) (name mean_Fz_2of3) (value ?v1&:(< ?v1 8.6)))
  (feature (episode ?e) (name mean_Fx_3of3) (value ?v2&:(>= ?v2 -43.4)))
  (feature (episode ?e) (name mean_Fz_3of3) (value ?v3&:(>= ?v3 -64.3)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-approach-grasp-3) (support 5) (error 0.0)))
  (assert (classification (episode ?e) (attribute failure_type) (value fr_collision)
                          (rule learned-approach-grasp-3) (support 5) (error 0.0)))
  (assert (classification (episode ?e) (attribute affected_body) (value tool)
                          (rule learned-approach-grasp-3) (support 5) (error 0.4)))
  (assert (classification (episode ?e) (attribute tool_region) (value bottom)
                          (rule learned-approach-grasp-3) (support 5) (error 0.0)))
  (assert (classification (episode ?e) (attribute bottom_subregion) (value front)
                          (rule learned-approach-grasp-3) (support 5) (error 0.6667)))
  (assert (classification (episode ?e) (attribute obj_size) (value small)
                          (rule learned-approach-grasp-3) (support 5) (error 0.4)))
  (assert (classification (episode ?e) (attribute obj_hardness) (value hard)
                          (rule learned-approach-grasp-3) (support 5) (error 0.2)))
  (assert (classification (episode ?e) (attribute obj_weight) (value low)
                          (rule learned-approach-grasp-3) (support 5) (error 0.2))))

(defrule learned-approach-grasp-4
  "leaf 4: support 4, training error 0.75; mean_Fz_2of3 in [8.6, +inf[; slope_Ty in ]-inf, -0.0202143[; mean_Fz_3of3 in ]-inf, 14.9["
  (deviation (episode ?e) (operation approach-grasp))
  (feature (episode ?e) (name mean_Fz_2of3) (value ?v1&:(>= ?v1 8.6)))
  (feature (episode ?e) (name slope_Ty) (value ?v2&:(< ?v2 -0.020214285714285705)))
  (feature (episode ?e) (name mean_Fz_3of3) (value ?v3&:(< ?v3 14.9)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-approach-grasp-4) (support 4) (error 0.0)))
  (assert (classification (episode ?e) (attribute failure_type) (value collision)
                          (rule learned-approach-grasp-4) (support 4) (error 0.0)))
  (assert (classification (episode ?e) (attribute affected_body) (value fingers)
                          (rule learned-approach-grasp-4) (support 4) (error 0.25)))
  (assert (classification (episode ?e) (attribute fingers_region) (value left)
                          (rule learned-approach-grasp-4) (support 4) (error 0.0)))
  (assert (classification (episode ?e) (attribute obj_size) (value large)
                          (rule learned-approach-grasp-4) (support 4) (error 0.5)))
  (assert (classification (episode ?e) (attribute obj_hardness) (value soft)
                          (rule learned-approach-grasp-4) (support 4) (error 0.5)))
  (assert (classification (episode ?e) (attribute obj_weight) (value low)
                          (rule learned-approach-grasp-4) (support 4) (error 0.5))))

(defrule learned-approach-grasp-5
  "leaf 5: support 4, training error 0.75; mean_Fz_2of3 in [8.6, +inf[; slope_Ty in ]-inf, -0.0202143[; mean_Fz_3of3 in [14.9, +inf["
  (deviation (episode ?e) (operation approach-grasp))
  (feature (episode ?e) (name mean_Fz_2of3) (value ?v1&:(>= ?v1 8.6)))
  (feature (episode ?e) (name slope_Ty) (value ?v2&:(< ?v2 -0.020214285714285705)))
  (feature (episode ?e) (name mean_Fz_3of3) (value ?v3&:(>= ?v3 14.9)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-approach-grasp-5) (support 4) (error 0.0)))
  (assert (classification (episode ?e) (attribute failure_type) (value collision)
                          (rule learned-approach-grasp-5) (support 4) (error 0.5)))
  (assert (classification (episode ?e) (attribute affected_body) (value tool)
                          (rule learned-approach-grasp-5) (support 4) (error 0.0)))
  (assert (classification (episode ?e) (attribute tool_region) (value front)
                          (rule learned-approach-grasp-5) (support 4) (error 0.25)))
  (assert (classification (episode ?e) (attribute obj_size) (value large)
                          (rule learned-approach-grasp-5) (support 4) (error 0.0)))
  (assert (classification (episode ?e) (attribute obj_hardness) (value soft)
                          (rule learned-approach-grasp-5) (support 4) (error 0.25)))
  (assert (classification (episode ?e) (attribute obj_weight) (value low)
                          (rule learned-approach-grasp-5) (support 4) (error 0.25))))

(defrule learned-approach-grasp-6
  "leaf 6: support 4, training error 0.75; mean_Fz_2of3 in [8.6, +inf[; slope_Ty in [-0.0202143, +inf[; mean_Tx_2of3 in ]-inf, -0.102["
  (deviation (episode ?e) (operation approach-grasp))
  (feature (episode ?e) (name mean_Fz_2of3) (value ?v1&:(>= ?v1 8.6)))
  (feature (episode ?e) (name slope_Ty) (value ?v2&:(>= ?v2 -0.020214285714285705)))
  (feature (episode ?e) (name mean_Tx_2of3) (value ?v3&:(< ?v3 -0.10200000000000001)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-approach-grasp-6) (support 4) (error 0.0)))
  (assert (classification (episode ?e) (attribute failure_type) (value collision)
                          (rule learned-approach-grasp-6) (support 4) (error 0.0)))
  (assert (classification (episode ?e) (attribute affected_body) (value fingers)
                          (rule learned-approach-grasp-6) (support 4) (error 0.25)))
  (assert (classification (episode ?e) (attribute fingers_region) (value right)
                          (rule learned-approach-grasp-6) (support 4) (error 0.0)))
  (assert (classification (episode ?e) (attribute obj_size) (value small)
                          (rule learned-approach-grasp-6) (support 4) (error 0.5)))
  (assert (classification (episode ?e) (attribute obj_hardness) (value soft)
                          (rule learned-approach-grasp-6) (support 4) (error 0.75)))
  (assert (classification (episode ?e) (attribute obj_weight) (value low)
                          (rule learned-approach-grasp-6) (support 4) (error 0.0))))

(defrule learned-approach-grasp-7
  "leaf 7: support 3, training error 0.00; mean_Fz_2of3 in [8.6, +inf[; slope_Ty in [-0.0202143, +inf[; mean_Tx_2of3 in [-0.102, +inf[; mean_Fx_1of3 in ]-inf, -0.4[; mono_Fz in ]-inf, 0.142857[; mono_Tz in ]-inf, 0.142857[; mono_Ty in ]-inf, -0.0714286["
  (deviation (episode ?e) (operation approach-grasp))
  (feature (episode ?e) (name mean_Fz_2of3) (value ?v1&:(>= ?v1 8.6)))
  (feature (episode ?e) (name slope_Ty) (value ?v2&:(>= ?v2 -0.020214285714285705)))
  (feature (episode ?e) (name mean_Tx_2of3) (value ?v3&:(>= ?v3 -0.10200000000000001)))
  (feature (episode ?e) (name mean_Fx_1of3) (value ?v4&:(< ?v4 -0.4)))
  (feature (episode ?e) (name mono_Fz) (value ?v5&:(< ?v5 0.14285714285714285)))
  (feature (episode ?e) (name mono_Tz) (value ?v6&:(< ?v6 0.14285714242857142)))
  (feature (episode ?e) (name mono_Ty) (value ?v7&:(< ?v7 -0.07142857142857142)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value normal)
                          (rule learned-approach-grasp-7) (support 3) (error 0.0)))
  (assert (classification (episode ?e) (attribute phase) (value middle)
                          (rule learned-approach-grasp-7) (support 3) (error 0.0))))

(defrule learned-approach-grasp-8
  "leaf 8: support 10, training error 0.20; mean_Fz_2of3 in [8.6, +inf[; slope_Ty in [-0.0202143, +inf[; mean_Tx_2of3 in [-0.102, +inf[; mean_Fx_1of3 in ]-inf, -0.4[; mono_Fz in ]-inf, 0.142857[; mono_Tz in ]-inf, 0.142857[; mono_Ty in [-0.0714286, +inf["
  (deviation (episode ?e) (operation approach-grasp))
  (feature (episode ?e) (name mean_Fz_2of3) (value ?v1&:(>= ?v1 8.6)))
  (feature (episode ?e) (name slope_Ty) (value ?v2&:(>= ?v2 -0.020214285714285705)))
  (feature (episode ?e) (name mean_Tx_2of3) (value ?v3&:(>= ?v3 -0.10200000000000001)))
  (feature (episode ?e) (name mean_Fx_1of3) (value ?v4&:(< ?v4 -0.4)))
  (feature (episode ?e) (name mono_Fz) (value ?v5&:(< ?v5 0.14285714285714285)))
  (feature (episode ?e) (name mono_Tz) (value ?v6&:(< ?v6 0.14285714242857142)))
  (feature (episode ?e) (name mono_Ty) (value ?v7&:(>= ?v7 -0.07142857142857142)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value normal)
                          (rule learned-approach-grasp-8) (support 10) (error 0.0)))
  (assert (classification (episode ?e) (attribute phase) (value initial)
                          (rule learned-approach-grasp-8) (support 10) (error 0.2))))

(defrule learned-approach-grasp-9
  "leaf 9: support 4, training error 0.50; mean_Fz_2of3 in [8.6, +inf[; slope_Ty in [-0.0202143, +inf[; mean_Tx_2of3 in [-0.102, +inf[; mean_Fx_1of3 in ]-inf, -0.4[; mono_Fz in ]-inf, 0.142857[; mono_Tz in [0.142857, +inf["
  (deviation (episode ?e) (operation approach-grasp))
  (feature (episode ?e) (name mean_Fz_2of3) (value ?v1&:(>= ?v1 8.6)))
  (feature (episode ?e) (name slope_Ty) (value ?v2&:(>= ?v2 -0.020214285714285705)))
  (feature (episode ?e) (name mean_Tx_2of3) (value ?v3&:(>= ?v3 -0.10200000000000001)))
  (feature (episode ?e) (name mean_Fx_1of3) (value ?v4&:(< ?v4 -0.4)))
  (feature (episode ?e) (name mono_Fz) (value ?v5&:(< ?v5 0.14285714285714285)))
  (feature (episode ?e) (name mono_Tz) (value ?v6&:(>= ?v6 0.14285714242857142)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value normal)
                          (rule learned-approach-grasp-9) (support 4) (error 0.0)))
  (assert (classification (episode ?e) (attribute phase) (value initial)
                          (rule learned-approach-grasp-9) (support 4) (error 0.5))))

(defrule learned-approach-grasp-10
  "leaf 10: support 4, training error 0.25; mean_Fz_2of3 in [8.6, +inf[; slope_Ty in [-0.0202143, +inf[; mean_Tx_2of3 in [-0.102, +inf[; mean_Fx_1of3 in ]-inf, -0.4[; mono_Fz in [0.142857, +inf["
  (deviation (episode ?e) (operation approach-grasp))
  (feature (episode ?e) (name mean_Fz_2of3) (value ?v1&:(>= ?v1 8.6)))
  (feature (episode ?e) (name slope_Ty) (value ?v2&:(>= ?v2 -0.020214285714285705)))
  (feature (episode ?e) (name mean_Tx_2of3) (value ?v3&:(>= ?v3 -0.10200000000000001)))
  (feature (episode ?e) (name mean_Fx_1of3) (value ?v4&:(< ?v4 -0.4)))
  (feature (episode ?e) (name mono_Fz) (value ?v5&:(>= ?v5 0.14285714285714285)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value normal)
                          (rule learned-approach-grasp-10) (support 4) (error 0.0)))
  (assert (classification (episode ?e) (attribute phase) (value terminal)
                          (rule learned-approach-grasp-10) (support 4) (error 0.25))))

(defrule learned-approach-grasp-11
  "leaf 11: support 2, training error 0.50; mean_Fz_2of3 in [8.6, +inf[; slope_Ty in [-0.0202143, +inf[; mean_Tx_2of3 in [-0.102, +inf[; mean_Fx_1of3 in [-0.4, +inf[; mean_Fx_2of3 in ]-inf, -0.8["
  (deviation (episode ?e) (operation approach-grasp))
  (feature (episode ?e) (name mean_Fz_2of3) (value ?v1&:(>= ?v1 8.6)))
  (feature (episode ?e) (name slope_Ty) (value ?v2&:(>= ?v2 -0.020214285714285705)))
  (feature (episode ?e) (name mean_Tx_2of3) (value ?v3&:(>= ?v3 -0.10200000000000001)))
  (feature (episode ?e) (name mean_Fx_1of3) (value ?v4&:(>= ?v4 -0.4)))
  (feature (episode ?e) (name mean_Fx_2of3) (value ?v5&:(< ?v5 -0.8)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-approach-grasp-11) (support 2) (error 0.0)))
  (assert (classification (episode ?e) (attribute failure_type) (value collision)
                          (rule learned-approach-grasp-11) (support 2) (error 0.0)))
  (assert (classification (episode ?e) (attribute affected_body) (value tool)
                          (rule learned-approach-grasp-11) (support 2) (error 0.5)))
  (assert (classification (episode ?e) (attribute tool_region) (value left)
                          (rule learned-approach-grasp-11) (support 2) (error 0.0)))
  (assert (classification (episode ?e) (attribute obj_size) (value large)
                          (rule learned-approach-grasp-11) (support 2) (error 0.5)))
  (assert (classification (episode ?e) (attribute obj_hardness) (value hard)
                          (rule learned-approach-grasp-11) (support 2) (error 0.5)))
  (assert (classification (episode ?e) (attribute obj_weight) (value low)
                          (rule learned-approach-grasp-11) (support 2) (error 0.0))))

(defrule learned-approach-grasp-12
  "leaf 12: support 1, training error 0.00; mean_Fz_2of3 in [8.6, +inf[; slope_Ty in [-0.0202143, +inf[; mean_Tx_2of3 in [-0.102, +inf[; mean_Fx_1of3 in [-0.4, -0.3[; mean_Fx_2of3 in [-0.8, +inf["
  (deviation (episode ?e) (operation approach-grasp))
  (feature (episode ?e) (name mean_Fz_2of3) (value ?v1&:(>= ?v1 8.6)))
  (feature (episode ?e) (name slope_Ty) (value ?v2&:(>= ?v2 -0.020214285714285705)))
  (feature (episode ?e) (name mean_Tx_2of3) (value ?v3&:(>= ?v3 -0.10200000000000001)))
  (feature (episode ?e) (name mean_Fx_1of3) (value ?v4&:(>= ?v4 -0.4)&:(< ?v4 -0.2999999995)))
  (feature (episode ?e) (name mean_Fx_2of3) (value ?v5&:(>= ?v5 -0.8)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-approach-grasp-12) (support 1) (error 0.0)))
  (assert (classification (episode ?e) (attribute failure_type) (value obstruction)
                          (rule learned-approach-grasp-12) (support 1) (error 0.0)))
  (assert (classification (episode ?e) (attribute affected_body) (value tool)
                          (rule learned-approach-grasp-12) (support 1) (error 0.0)))
  (assert (classification (episode ?e) (attribute tool_region) (value bottom)
                          (rule learned-approach-grasp-12) (support 1) (error 0.0)))
  (assert (classification (episode ?e) (attribute bottom_subregion) (value middle)
                          (rule learned-approach-grasp-12) (support 1) (error 0.0)))
  (assert (classification (episode ?e) (attribute obj_size) (value large)
                          (rule learned-approach-grasp-12) (support 1) (error 0.0)))
  (assert (classification (episode ?e) (attribute obj_hardness) (value hard)
                          (rule learned-approach-grasp-12) (support 1) (error 0.0)))
  (assert (classification (episode ?e) (attribute obj_weight) (value low)
                          (rule learned-approach-grasp-12) (support 1) (error 0.0))))

(defrule learned-approach-grasp-13
  "leaf 13: support 7, training error 0.43; mean_Fz_2of3 in [8.6, +inf[; slope_Ty in [-0.0202143, +inf[; mean_Tx_2of3 in [-0.102, +inf[; mean_Fx_1of3 in [-0.3, +inf[; mean_Fx_2of3 in [-0.8, +inf["
  (deviation (episode ?e) (operation approach-grasp))
  (feature (episode ?e) (name mean_Fz_2of3) (value ?v1&:(>= ?v1 8.6)))
  (feature (episode ?e) (name slope_Ty) (value ?v2&:(>= ?v2 -0.020214285714285705)))
  (feature (episode ?e) (name mean_Tx_2of3) (value ?v3&:(>= ?v3 -0.10200000000000001)))
  (feature (episode ?e) (name mean_Fx_1of3) (value ?v4&:(>= ?v4 -0.2999999995)))
  (feature (episode ?e) (name mean_Fx_2of3) (value ?v5&:(>= ?v5 -0.8)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value normal)
                          (rule learned-approach-grasp-13) (support 7) (error 0.0)))
  (assert (classification (episode ?e) (attribute phase) (value terminal)
                          (rule learned-approach-grasp-13) (support 7) (error 0.4286))))
