;;; kb/learned/learned-transfer.clp: diagnosis rules of the built-in KB for transfer.
;;; Made by examples/scripts/regenerate-learned.sh (cellsup demo --train-only --seed 0
;;; --episodes 60 --nominal-runs 12 --stop R1.2 --transform R5.2 --partition binary):
;;; SKIL on the simulated cell's training.
;;; Generated: never edit by hand; run the script again to change them.
;;; Every rule first matches (deviation (episode ?e) (operation transfer)): it classifies
;;; only deviations of transfer.
;;; learned-transfer.clp: rules learned by cellsup (Skil: stop=R1.2, transform_features=R5.2, partition=binary, confidence=0.975).
;;; Generated file: never edit by hand; relearn with `cellsup learn`.
;;; 7 rules, 6 decisions, 13 tree nodes.
;;; operation transfer: 60 examples from (demo --out)/examples.db

(defrule learned-transfer-1
  "leaf 1: support 3, training error 0.33; mean_Fx_1of3 in ]-inf, -27.8[; mean_Fx_3of3 in ]-inf, -28.6[; mean_Tx_1of3 in ]-inf, -8.842[; slope_Fx in ]-inf, -1.06429["
  (deviation (episode ?e) (operation transfer))
  (feature (episode ?e) (name mean_Fx_1of3) (value ?v1&:(< ?v1 -27.8)))
  (feature (episode ?e) (name mean_Fx_3of3) (value ?v2&:(< ?v2 -28.6)))
  (feature (episode ?e) (name mean_Tx_1of3) (value ?v3&:(< ?v3 -8.842)))
  (feature (episode ?e) (name slope_Fx) (value ?v4&:(< ?v4 -1.0642857142857143)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-transfer-1) (support 3) (error 0.0)))
  (assert (classification (episode ?e) (attribute part_status) (value moved)
                          (rule learned-transfer-1) (support 3) (error 0.0)))
  (assert (classification (episode ?e) (attribute failure_type) (value obstruction)
                          (rule learned-transfer-1) (support 3) (error 0.0)))
  (assert (classification (episode ?e) (attribute affected_body) (value part)
                          (rule learned-transfer-1) (support 3) (error 0.0)))
  (assert (classification (episode ?e) (attribute obj_size) (value small)
                          (rule learned-transfer-1) (support 3) (error 0.0)))
  (assert (classification (episode ?e) (attribute obj_hardness) (value soft)
                          (rule learned-transfer-1) (support 3) (error 0.3333)))
  (assert (classification (episode ?e) (attribute obj_weight) (value high)
                          (rule learned-transfer-1) (support 3) (error 0.0))))

(defrule learned-transfer-2
  "leaf 2: support 3, training error 0.33; mean_Fx_1of3 in ]-inf, -27.8[; mean_Fx_3of3 in ]-inf, -28.6[; mean_Tx_1of3 in ]-inf, -8.842[; slope_Fx in [-1.06429, +inf["
  (deviation (episode ?e) (operation transfer))
  (feature (episode ?e) (name mean_Fx_1of3) (value ?v1&:(< ?v1 -27.8)))
  (feature (episode ?e) (name mean_Fx_3of3) (value ?v2&:(< ?v2 -28.6)))
  (feature (episode ?e) (name mean_Tx_1of3) (value ?v3&:(< ?v3 -8.842)))
  (feature (episode ?e) (name slope_Fx) (value ?v4&:(>= ?v4 -1.0642857142857143)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-transfer-2) (support 3) (error 0.0)))
  (assert (classification (episode ?e) (attribute part_status) (value moved)
                          (rule learned-transfer-2) (support 3) (error 0.3333)))
  (assert (classification (episode ?e) (attribute failure_type) (value obstruction)
                          (rule learned-transfer-2) (support 3) (error 0.0)))
  (assert (classification (episode ?e) (attribute affected_body) (value part)
                          (rule learned-transfer-2) (support 3) (error 0.3333)))
  (assert (classification (episode ?e) (attribute obj_size) (value large)
                          (rule learned-transfer-2) (support 3) (error 0.0)))
  (assert (classification (episode ?e) (attribute obj_hardness) (value soft)
                          (rule learned-transfer-2) (support 3) (error 0.3333)))
  (assert (classification (episode ?e) (attribute obj_weight) (value high)
                          (rule learned-transfer-2) (support 3) (error 0.0))))

(defrule learned-transfer-3
  "leaf 3: support 6, training error 0.83; mean_Fx_1of3 in ]-inf, -27.8[; mean_Fx_3of3 in ]-inf, -28.6[; mean_Tx_1of3 in [-8.842, +inf["
  (deviation (episode ?e) (operation transfer))
  (feature (episode ?e) (name mean_Fx_1of3) (value ?v1&:(< ?v1 -27.8)))
  (feature (episode ?e) (name mean_Fx_3of3) (value ?v2&:(< ?v2 -28.6)))
  (feature (episode ?e) (name mean_Tx_1of3) (value ?v3&:(>= ?v3 -8.842)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-transfer-3) (support 6) (error 0.0)))
  (assert (classification (episode ?e) (attribute part_status) (value ok)
                          (rule learned-transfer-3) (support 6) (error 0.1667)))
  (assert (classification (episode ?e) (attribute failure_type) (value obstruction)
                          (rule learned-transfer-3) (support 6) (error 0.1667)))
  (assert (classification (episode ?e) (attribute affected_body) (value tool)
                          (rule learned-transfer-3) (support 6) (error 0.0)))
  (assert (classification (episode ?e) (attribute tool_region) (value right)
                          (rule learned-transfer-3) (support 6) (error 0.6667)))
  (assert (classification (episode ?e) (attribute obj_size) (value large)
                          (rule learned-transfer-3) (support 6) (error 0.3333)))
  (assert (classification (episode ?e) (attribute obj_hardness) (value soft)
                          (rule learned-transfer-3) (support 6) (error 0.5)))
  (assert (classification (episode ?e) (attribute obj_weight) (value high)
                          (rule learned-transfer-3) (support 6) (error 0.1667))))

(defrule learned-transfer-4
  "leaf 4: support 4, training error 0.75; mean_Fx_1of3 in [-27.8, -4.2[; mean_Fx_3of3 in ]-inf, -28.6["
  (deviation (episode ?e) (operation transfer))
  (feature (episode ?e) (name mean_Fx_1of3) (value ?v1&:(>= ?v1 -27.8)&:(< ?v1 -4.2)))
  (feature (episode ?e) (name mean_Fx_3of3) (value ?v2&:(< ?v2 -28.6)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-transfer-4) (support 4) (error 0.0)))
  (assert (classification (episode ?e) (attribute part_status) (value moved)
                          (rule learned-transfer-4) (support 4) (error 0.5)))
  (assert (classification (episode ?e) (attribute failure_type) (value obstruction)
                          (rule learned-transfer-4) (support 4) (error 0.5)))
  (assert (classification (episode ?e) (attribute affected_body) (value fingers)
                          (rule learned-transfer-4) (support 4) (error 0.25)))
  (assert (classification (episode ?e) (attribute fingers_region) (value right)
                          (rule learned-transfer-4) (support 4) (error 0.0)))
  (assert (classification (episode ?e) (attribute obj_size) (value large)
                          (rule learned-transfer-4) (support 4) (error 0.25)))
  (assert (classification (episode ?e) (attribute obj_hardness) (value soft)
                          (rule learned-transfer-4) (support 4) (error 0.0)))
  (assert (classification (episode ?e) (attribute obj_weight) (value high)
                          (rule learned-transfer-4) (support 4) (error 0.25))))

(defrule learned-transfer-5
  "leaf 5: support 6, training error 0.83; mean_Fx_1of3 in ]-inf, -4.2[; mean_Fx_3of3 in [-28.6, +inf["
  (deviation (episode ?e) (operation transfer))
  (feature (episode ?e) (name mean_Fx_1of3) (value ?v1&:(< ?v1 -4.2)))
  (feature (episode ?e) (name mean_Fx_3of3) (value ?v2&:(>= ?v2 -28.6)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-transfer-5) (support 6) (error 0.0)))
  (assert (classification (episode ?e) (attribute part_status) (value lost)
                          (rule learned-transfer-5) (support 6) (error 0.3333)))
  (assert (classification (episode ?e) (attribute failure_type) (value fr_collision)
                          (rule learned-transfer-5) (support 6) (error 0.1667)))
  (assert (classification (episode ?e) (attribute affected_body) (value part)
                          (rule learned-transfer-5) (support 6) (error 0.5)))
  (assert (classification (episode ?e) (attribute obj_size) (value small)
                          (rule learned-transfer-5) (support 6) (error 0.6667)))
  (assert (classification (episode ?e) (attribute obj_hardness) (value hard)
                          (rule learned-transfer-5) (support 6) (error 0.3333)))
  (assert (classification (episode ?e) (attribute obj_weight) (value high)
                          (rule learned-transfer-5) (support 6) (error 0.1667))))

(defrule learned-transfer-6
  "leaf 6: support 33, training error 0.00; mean_Fx_1of3 in [-4.2, 20["
  (deviation (episode ?e) (operation transfer))
  (feature (episode ?e) (name mean_Fx_1of3) (value ?v1&:(>= ?v1 -4.2)&:(< ?v1 20.0)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value normal)
                          (rule learned-transfer-6) (support 33) (error 0.0)))
  (assert (classification (episode ?e) (attribute part_status) (value ok)
                          (rule learned-transfer-6) (support 33) (error 0.0))))

(defrule learned-transfer-7
  "leaf 7: support 5, training error 0.80; mean_Fx_1of3 in [20, +inf["
  (deviation (episode ?e) (operation transfer))
  (feature (episode ?e) (name mean_Fx_1of3) (value ?v1&:(>= ?v1 20.0)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-transfer-7) (support 5) (error 0.0)))
  (assert (classification (episode ?e) (attribute part_status) (value ok)
                          (rule learned-transfer-7) (support 5) (error 0.4)))
  (assert (classification (episode ?e) (attribute failure_type) (value collision)
                          (rule learned-transfer-7) (support 5) (error 0.4)))
  (assert (classification (episode ?e) (attribute affected_body) (value part)
                          (rule learned-transfer-7) (support 5) (error 0.6)))
  (assert (classification (episode ?e) (attribute obj_size) (value small)
                          (rule learned-transfer-7) (support 5) (error 0.6)))
  (assert (classification (episode ?e) (attribute obj_hardness) (value hard)
                          (rule learned-transfer-7) (support 5) (error 0.4)))
  (assert (classification (episode ?e) (attribute obj_weight) (value low)
                          (rule learned-transfer-7) (support 5) (error 0.6))))
