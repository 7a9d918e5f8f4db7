// Types of the <smcts-dogfight> custom element (www/widget.js): importing the module
// defines the element and gives `document.createElement("smcts-dogfight")` this type.
import type { Summary, GameResult, StudyConfig, SearchReport, Maneuver, Outcome } from "./pkg/smcts_dogfight.js";

/** What `runStudy` resolves with. */
export interface WidgetStudy { config: StudyConfig; summary: Summary; results: GameResult[]; wallSeconds: number; }

/** `detail` of the widget's events. */
export interface WidgetEventMap {
  outcome: CustomEvent<{ outcome: Exclude<Outcome, "ongoing">; time: number; maneuvers: number }>;
  decision: CustomEvent<{ player: 1 | 2; action: Maneuver; report: SearchReport | null; elapsedMs: number; workers: number; maneuver: number }>;
  /** `worth`: games finished plus the share of `kGame` maneuvers flown by those in play. */
  studyprogress: CustomEvent<{ done: number; games: number; worth: number; elapsedMs: number }>;
  studydone: CustomEvent<{ config: StudyConfig; summary: Summary; wallSeconds: number }>;
}

/** `<smcts-dogfight case="II" seed="3" autoplay controls="minimal" show="arena,insight">`. */
export class SmctsDogfightElement extends HTMLElement {
  static readonly observedAttributes: string[];
  /** Resolves when the wasm is loaded and the workers are up. */
  readonly ready: Promise<void>;
  /** The current setup as a setup string (the playground's URL-hash syntax). */
  readonly setup: string;
  /** Starts or resumes the engagement. */
  play(): void;
  /** Pauses it. */
  pause(): void;
  /** Back to the start. */
  reset(): void;
  /** A Monte Carlo study of `games` games of the widget's setup (null if cancelled). */
  runStudy(games?: number): Promise<WidgetStudy | null>;
  addEventListener<K extends keyof WidgetEventMap>(type: K, listener: (this: SmctsDogfightElement, ev: WidgetEventMap[K]) => unknown, options?: boolean | AddEventListenerOptions): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | AddEventListenerOptions): void;
}

/** The setup string that a widget's attributes describe. */
export function setupFromAttributes(get: (name: string) => string | null): string;

declare global {
  interface HTMLElementTagNameMap { "smcts-dogfight": SmctsDogfightElement; }
}
