#!/usr/bin/env bash
# Regenerates docs/benchmarks.md and docs/figures/benchmarks_*.svg: the search's
# convergence (NashConv of the strategy it leaves) on biased RPS, Oshi-Zumo(10, 3, 1) and
# Goofspiel(5) next to the published figures, and online round robins on Goofspiel(13)
# and Oshi-Zumo(50, 3, 1). Runs one search at a time (the speeds are one core's).
#
# Scale (environment):
#   SECONDS_PER_CURVE    seconds per Oshi-Zumo / Goofspiel curve, its search and best
#                        responses together (default 50: 4 policies x 2 games x 50 s =
#                        about 7 minutes; the whole script takes about 45 minutes)
#   BRPS_ITERATIONS      iterations per biased RPS curve (default 1000000)
#   GAMES                games per round-robin pairing (default 200, seats swapped)
#   ITERATIONS_PER_MOVE  iterations of each search at every move (default 10000; about
#                        0.25 s per game, 10 minutes for the 12 pairings)
#   LONG_SECONDS         seconds of the long Oshi-Zumo(10, 3, 1) curves of UCB1, EXP3 and
#                        RM, best responses included (default 500, the published figures'
#                        time of search: 25 minutes; the search gets what the best
#                        responses leave, its last checkpoint's seconds)
#   PARTS                what to run: "curves long tournaments" (default), or some of
#                        them; the other parts' JSON in OUT_DIR is kept (the round robins
#                        are seeded and do not depend on the machine's load, the curves'
#                        seconds do)
#   QUICK=1              a smoke run of a few seconds (0.2 s curves, 1e4 RPS iterations,
#                        2 games of 100 iterations per move); writes to target/ only
#   OUT_DIR              where the runs' JSON goes (default target/benchmarks)
#   REPORT_ONLY=1        rewrite the doc and figures from the JSON already in OUT_DIR
#   DOGFIGHT             a dogfight binary to use instead of building one
set -euo pipefail
cd "$(dirname "$0")/.."

if [[ "${QUICK:-0}" == 1 ]]; then
  : "${SECONDS_PER_CURVE:=0.2}" "${BRPS_ITERATIONS:=10000}" "${GAMES:=2}" "${ITERATIONS_PER_MOVE:=100}" "${LONG_SECONDS:=0.4}"
  : "${OUT_DIR:=target/benchmarks-quick}"
  DOC="$OUT_DIR/doc/benchmarks.md"
else
  : "${SECONDS_PER_CURVE:=50}" "${BRPS_ITERATIONS:=1000000}" "${GAMES:=200}" "${ITERATIONS_PER_MOVE:=10000}" "${LONG_SECONDS:=500}"
  : "${OUT_DIR:=target/benchmarks}"
  DOC=docs/benchmarks.md
fi
mkdir -p "$OUT_DIR" "$(dirname "$DOC")"
if [[ -z "${DOGFIGHT:-}" ]]; then
  cargo build --release --bin dogfight
  DOGFIGHT="${CARGO_TARGET_DIR:-target}/release/dogfight"
fi
: "${PARTS:=curves long tournaments}"
part() { [[ " $PARTS " == *" $1 "* ]]; }
load() { cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown; }
COMMAND="bash scripts/benchmarks.sh"
[[ "${QUICK:-0}" == 1 ]] && COMMAND="QUICK=1 $COMMAND"

# The policies of the curves: UCB1 (DUCT) deterministic and with the published tie
# window, EXP3 and regret matching, each at the engine's game defaults.
POLICIES=(ucb1 ucb1-ties exp3 rm)
tactic() {
  case "$1" in
    ucb1) echo "smcts:policy=ucb1,c=0.2" ;;
    ucb1-ties) echo "smcts:policy=ucb1,c=0.2,ties=0.01" ;;
    exp3) echo "smcts:policy=exp3" ;;
    rm) echo "smcts:policy=rm" ;;
  esac
}

if [[ "${REPORT_ONLY:-0}" != 1 ]] && part curves; then
rm -f "$OUT_DIR"/converge-*.json "$OUT_DIR"/note-curves.md
LOAD_START=$(load)
STARTED=$(date -u '+%Y-%m-%d %H:%M UTC')
for p in "${POLICIES[@]}"; do
  echo "biased RPS, $p" >&2
  "$DOGFIGHT" game converge brps --policy "$(tactic "$p")" \
    --iterations "$BRPS_ITERATIONS" --seed 1 --json >"$OUT_DIR/converge-brps-$p.json"
  for game in oshi-zumo:coins=10,size=3,min-bid=1,utility=wtl goofspiel:cards=5,order=descending,returns=wl; do
    echo "${game%%:*}, $p, $SECONDS_PER_CURVE s" >&2
    # 1 GB keeps the tree off the memory ceiling (Oshi-Zumo(10, 3, 1) has 258,000
    # non-terminal histories).
    "$DOGFIGHT" game converge "$game" --policy "$(tactic "$p"),memory-mb=1024" \
      --seconds "$SECONDS_PER_CURVE" --seed 1 --json >"$OUT_DIR/converge-${game%%:*}-$p.json"
  done
done
echo "Curves: \`SECONDS_PER_CURVE=$SECONDS_PER_CURVE BRPS_ITERATIONS=$BRPS_ITERATIONS PARTS=curves $COMMAND\`, started $STARTED on $(nproc) core(s), one search at a time; load average (1, 5, 15 min) $LOAD_START at the start and $(load) at the end." >"$OUT_DIR/note-curves.md"
fi

if [[ "${REPORT_ONLY:-0}" != 1 ]] && part long; then
rm -f "$OUT_DIR"/converge-oshi-zumo-long-*.json "$OUT_DIR"/note-long.md
LOAD_START=$(load)
STARTED=$(date -u '+%Y-%m-%d %H:%M UTC')
# The published Oshi-Zumo figures are after 500 s: the same seeded searches run ten
# times longer (their first 50 s are the short curves' iterations).
for p in ucb1 exp3 rm; do
  echo "oshi-zumo, $p, $LONG_SECONDS s" >&2
  "$DOGFIGHT" game converge oshi-zumo:coins=10,size=3,min-bid=1,utility=wtl \
    --policy "$(tactic "$p"),memory-mb=1024" --seconds "$LONG_SECONDS" --seed 1 --json \
    >"$OUT_DIR/converge-oshi-zumo-long-$p.json"
done
echo "Long curves: \`LONG_SECONDS=$LONG_SECONDS PARTS=long $COMMAND\`, started $STARTED, one search at a time; load average $LOAD_START at the start and $(load) at the end." >"$OUT_DIR/note-long.md"
fi

if [[ "${REPORT_ONLY:-0}" != 1 ]] && part tournaments; then
rm -f "$OUT_DIR"/tournament-*.json "$OUT_DIR"/note-tournaments.md
LOAD_START=$(load)
STARTED=$(date -u '+%Y-%m-%d %H:%M UTC')
for game in goofspiel:cards=13,order=descending,returns=wl oshi-zumo:coins=50,size=3,min-bid=1,utility=wtl; do
  for ((i = 0; i < ${#POLICIES[@]}; i++)); do
    for ((j = i + 1; j < ${#POLICIES[@]}; j++)); do
      a=${POLICIES[i]} b=${POLICIES[j]}
      echo "${game%%:*} round robin: $a against $b, $GAMES games" >&2
      "$DOGFIGHT" game tournament "$game" --p1 "$(tactic "$a")" --p2 "$(tactic "$b")" \
        --games "$GAMES" --iterations-per-move "$ITERATIONS_PER_MOVE" --seed 1 --json \
        >"$OUT_DIR/tournament-${game%%:*}-$a-$b.json"
    done
  done
done
echo "Round robins: \`GAMES=$GAMES ITERATIONS_PER_MOVE=$ITERATIONS_PER_MOVE PARTS=tournaments $COMMAND\`, started $STARTED; load average $LOAD_START at the start and $(load) at the end (seeded: only the seconds per game depend on the load)." >"$OUT_DIR/note-tournaments.md"
fi

# The note describes the runs, so a REPORT_ONLY rewrite keeps it.
NOTE="Generated by \`$COMMAND\` (its parts as below; the JSON of the runs is in \`$OUT_DIR\`)."
for n in curves long tournaments; do
  [[ -f "$OUT_DIR/note-$n.md" ]] && NOTE="$NOTE $(cat "$OUT_DIR/note-$n.md")"
done
"$DOGFIGHT" game report --dir "$OUT_DIR" --out "$DOC" --figures figures --note "$NOTE"
