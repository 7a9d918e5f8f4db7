// Type-checks the widget's declarations as a browser app would use them (DOM lib).
import "smcts-dogfight/widget";
import type { SmctsDogfightElement, WidgetStudy } from "smcts-dogfight/widget";

export async function lesson(): Promise<number> {
  const w: SmctsDogfightElement = document.createElement("smcts-dogfight");
  w.setAttribute("case", "II");
  document.body.append(w);
  await w.ready;
  w.play();
  w.addEventListener("decision", (e) => console.log(e.detail.player, e.detail.action, e.detail.report?.iterations));
  w.addEventListener("outcome", (e) => console.log(e.detail.outcome === "win1", e.detail.time));
  const study: WidgetStudy | null = await w.runStudy(20);
  // @ts-expect-error: a study needs a number of games, not a string
  await w.runStudy("20");
  return (study?.summary.pW1 ?? 0) + w.setup.length;
}
