#!/bin/sh
# Regenerate kb/learned/learned-<operation>.clp, the diagnosis rules the built-in
# KB ships: SKIL rules learned from the simulated cell's training alone (nominal
# runs for the bands, provoked-error episodes per operation), as `cellsup demo`
# learns them before its supervised runs, but with SKIL's fixed settings of the
# paper (R1.2 stop rule, R5.2 qualitative values, binary partition) where the
# demo lets SKIL choose its own by cross-validation: one readable tree per
# operation. Same seed, same rules.
#
#   sh examples/scripts/regenerate-learned.sh [SEED] [EPISODES] [NOMINAL_RUNS]
#
# Run from the repository root. The files are generated: never edit them by hand.
set -eu
SEED=${1:-0}
EPISODES=${2:-60}
NOMINAL=${3:-12}
CELLSUP=${CELLSUP:-cellsup}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
"$CELLSUP" demo --train-only --seed "$SEED" --episodes "$EPISODES" --nominal-runs "$NOMINAL" \
    --stop R1.2 --transform R5.2 --partition binary --out "$TMP"
mkdir -p kb/learned
for OP in approach-grasp transfer approach-ungrasp; do
    {
        echo ";;; kb/learned/learned-$OP.clp: diagnosis rules of the built-in KB for $OP."
        echo ";;; Made by examples/scripts/regenerate-learned.sh (cellsup demo --train-only --seed $SEED"
        echo ";;; --episodes $EPISODES --nominal-runs $NOMINAL --stop R1.2 --transform R5.2 --partition binary):"
        echo ";;; SKIL on the simulated cell's training."
        echo ";;; Generated: never edit by hand; run the script again to change them."
        echo ";;; Every rule first matches (deviation (episode ?e) (operation $OP)): it classifies"
        echo ";;; only deviations of $OP."
        sed "s|$TMP/|(demo --out)/|g" "$TMP/learned/learned-$OP.clp"
    } > "kb/learned/learned-$OP.clp"
    echo "kb/learned/learned-$OP.clp"
done
