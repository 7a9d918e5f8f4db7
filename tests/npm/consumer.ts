// Type-checks against the installed package's declarations (node16 resolution).
import { Engagement, type Decision, type Summary, runGames, summarize } from "smcts-dogfight";

const e = new Engagement({ seed: 1, rules: { check: "decision" } });
const d: Decision = e.decide(1, { kind: "smcts-m", iterations: 100, policy: "thompson" });
e.step(d.action, "hold");
const s: Summary = summarize(runGames({ case: "II", games: 2 }, 0, 2));
// @ts-expect-error: not a maneuver
e.step("up", "hold");
export const total: number = s.games + e.state().time;
