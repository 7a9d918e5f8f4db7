// Generated from the tactic and option tables (src/play/tactics.rs,
// src/engine/search/options.rs) by `describe::typescript()`: do not edit.
// `DOGFIGHT_BLESS=1 cargo test --test describe` writes it anew.

/** A tactic's name, optionally with options: "smcts-m:policy=rm,iterations=500". */
export type TacticName = "hold" | "random" | "greedy" | "mg" | "mg2" | "mg3" | "smcts" | "smcts-g" | "smcts-m" | "smcts-eg" | (string & {});

/** A tactic as an object: its kind and any SMCTS options by their object keys. */
export interface TacticOptions {
  /** The tactic's name ("smcts-m"). */
  kind: TacticName;
  /** Selection policy: How each player picks its action at a tree node from its own statistics (the paper: UCB1). */
  policy?: "ucb1" | "thompson" | "ucb1-tuned" | "exp3" | "rm";
  /** Exploration c: UCB1's exploration constant on rewards in [0, 1] (the paper's 0.2); UCB1-Tuned's multiplier (1). */
  c?: number;
  /** Tie window: UCB1 and UCB1-Tuned: actions whose index is within this of the best (rewards in [0, 1]) count as tied and one is drawn at random; 0, the paper's, breaks only exact ties. */
  ties?: number;
  /** Prior c1: First Beta prior parameter of Thompson sampling. */
  c1?: number;
  /** Prior c2: Second Beta prior parameter of Thompson sampling. */
  c2?: number;
  /** Exploration gamma: Probability of a uniformly random action mixed into EXP3 or regret matching. */
  explore?: number;
  /** Playout: How a playout picks moves; it also names the kind (smcts, smcts-eg, smcts-g, smcts-m). */
  playout?: "random" | "epsilon-greedy" | "greedy" | "matrix";
  /** Epsilon: Probability of a random move instead of the greedy one in a playout. */
  epsilon?: number;
  /** Final move: How the root's statistics become the move (the paper: max child). */
  final?: "max" | "robust" | "robust-max" | "secure" | "mixed" | "nash";
  /** Secure width a: The secure child maximises q - a / sqrt(n). */
  a?: number;
  /** Iterations: Iteration budget per decision (empty: not set). */
  iterations?: number;
  /** Time: Wall-time budget per decision (empty: not set); results then depend on the machine. */
  timeMs?: number;
  /** Nodes (M_tree): Tree size cap below the root. With every budget empty the paper's M_tree = 9 applies; setting any budget replaces it. */
  nodes?: number;
  /** Discount gamma: Playout discount per maneuver (the paper's 0.8). */
  discount?: number;
  /** Horizon K_sim: Playout length (the paper's 10). */
  horizon?: number;
  /** Reuse tree: Keep the subtree of the joint maneuver flown as the next root. */
  reuse?: boolean;
  /** Memory ceiling: The tree stops growing at this size and the search goes on without expanding. */
  memoryMb?: number;
}
