//! Monte Carlo studies (Section 6, Tables 2-3, Figures 2-3).
//!
//! A study plays `games` engagements between two tactics from random initial
//! conditions and counts wins of each aircraft and draws. Game `g` uses draw `g / 2`;
//! odd games replay the same draw with the two aircraft's starting states swapped (the
//! paper's symmetrisation), so `games` counts games, as `M_s` does. Every game's
//! randomness comes from seeds derived from `(study seed, draw, swapped)`, so a study's
//! results do not depend on the number of threads, the order in which games run, or how
//! it is split into shards. Proportions come with Wilson 95% intervals.

use serde::{Deserialize, Serialize};

use crate::engine::game::Player;
use crate::engine::rng::{Rng, derive_seed};
use crate::engine::search::{Clock, NoClock, PlayoutPolicy};
use crate::error::{Error, Result};
use crate::model::aircraft::{AircraftParams, AircraftState};
use crate::model::dogfight::Dogfight;
use crate::model::rules::{Rules, TerminalCheck};
use crate::play::runner::{self, InitialConditions, K_GAME_PAPER, Outcome, PlayOptions, streams};
use crate::play::tactics::Tactic;

pub use crate::engine::stats::wilson;

/// Largest number of games in one study.
pub const MAX_GAMES: u32 = 100_000_000;

/// Allowed numbers of games `M_s`.
pub const GAMES: crate::error::Range = crate::error::Range::integers(1, MAX_GAMES as u64);

/// Everything that defines a study.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct StudyConfig {
    /// Aircraft 1's and 2's parameters.
    pub aircraft: [AircraftParams; 2],
    /// Win sets, check mode, shaping.
    pub rules: Rules,
    /// Aircraft 1's and 2's tactics.
    pub tactics: [Tactic; 2],
    /// Distribution of the initial conditions.
    #[serde(default)]
    pub initial: InitialConditions,
    /// Game length `K_game`, maneuvers.
    #[serde(default = "default_k_game")]
    pub k_game: u32,
    /// Number of games `M_s` (draws are played twice, the second time swapped).
    pub games: u32,
    /// Study seed.
    pub seed: u64,
}

fn default_k_game() -> u32 {
    K_GAME_PAPER
}

/// The paper's cases (Table 3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Case {
    /// MG vs MG.
    I,
    /// SMCTS-M vs MG.
    II,
    /// SMCTS-M vs MG, aircraft 2 rolls at 22.5 deg/s.
    III,
    /// SMCTS-M vs MG, aircraft 1 rolls at 22.5 deg/s.
    IV,
}

impl Case {
    /// All four cases.
    pub const ALL: [Case; 4] = [Case::I, Case::II, Case::III, Case::IV];

    /// `"I"` to `"IV"`.
    pub fn name(self) -> &'static str {
        match self {
            Case::I => "I",
            Case::II => "II",
            Case::III => "III",
            Case::IV => "IV",
        }
    }

    /// What the paper reports for the case (docs/model.md, "Monte Carlo studies").
    pub fn paper_finding(self) -> &'static str {
        match self {
            Case::I => "similar win rates for both aircraft",
            Case::II => {
                "aircraft 2's wins mostly become draws; aircraft 1 wins slightly less than in I"
            }
            Case::III => "aircraft 1 wins about 70%",
            Case::IV => "aircraft 1 turns most of its losses into draws despite the slower roll",
        }
    }

    /// The paper's case that `cfg` plays, if it is one: its tactics, aircraft and
    /// everything else as [`Case::config`] makes them (a custom setup that happens to
    /// equal a case is that case).
    pub fn of(cfg: &StudyConfig) -> Option<Case> {
        Case::ALL
            .into_iter()
            .find(|c| c.config(cfg.games, cfg.seed, cfg.rules.check) == *cfg)
    }

    /// The case as a study.
    pub fn config(self, games: u32, seed: u64, check: TerminalCheck) -> StudyConfig {
        let (tactics, aircraft) = self.setup();
        StudyConfig {
            aircraft,
            ..StudyConfig::paper(tactics, games, seed, check)
        }
    }

    /// The case's tactics and aircraft.
    fn setup(self) -> ([Tactic; 2], [AircraftParams; 2]) {
        let smcts_m = Tactic::smcts(PlayoutPolicy::Matrix);
        match self {
            Case::I => ([Tactic::Mg, Tactic::Mg], [AircraftParams::PAPER; 2]),
            Case::II => ([smcts_m, Tactic::Mg], [AircraftParams::PAPER; 2]),
            Case::III => (
                [smcts_m, Tactic::Mg],
                [AircraftParams::PAPER, AircraftParams::PAPER_SLOW_ROLL],
            ),
            Case::IV => (
                [smcts_m, Tactic::Mg],
                [AircraftParams::PAPER_SLOW_ROLL, AircraftParams::PAPER],
            ),
        }
    }
}

/// Whether a study's measurement bears out what the paper reports of its case.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    /// The paper's figure lies inside the 95% interval, or the direction it states is
    /// not contradicted.
    Agrees,
    /// The measurement is significantly on the other side of the paper's figure or
    /// direction.
    Differs,
}

/// The paper's finding of a case set beside a study of it: the finding, the figure the
/// verdict reads it as, the measured shares with their intervals, the verdict and why
/// (docs/results.md, "Verdicts on the page", states the rule).
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PaperComparison {
    /// `"I"` to `"IV"`.
    pub case: &'static str,
    /// What the paper reports, in its words ([`Case::paper_finding`]).
    pub finding: &'static str,
    /// The figure or direction the verdict checks.
    pub claim: String,
    /// The measured shares with their Wilson 95% intervals (and Case I's, where the
    /// claim is relative to it).
    pub measured: String,
    /// Agrees or differs.
    pub verdict: Verdict,
    /// Why, in one or two sentences.
    pub reason: String,
    /// Where docs/results.md explains it: a path from the repository's root with its
    /// anchor.
    pub doc: &'static str,
}

/// The paper's Case III figure: aircraft 1 wins "about 70%".
pub const PAPER_CASE_III_P_W1: f64 = 0.70;

/// Where docs/results.md sets the agreeing cases beside the paper.
const DOC_AGREES: &str = "docs/results.md#where-it-agrees";
/// Where docs/results.md explains Case II.
const DOC_CASE_II: &str = "docs/results.md#case-ii-smcts-m-exploits-mg";
/// Where docs/results.md explains Case III.
const DOC_CASE_III: &str = "docs/results.md#case-iii-the-check-mode";

/// `a` lies significantly above `b`: its interval starts above the other's end.
fn above(a: [f64; 2], b: [f64; 2]) -> bool {
    a[0] > b[1]
}

/// A share with its interval: "blue 57.0% (47.2–66.3%)".
fn share_text(who: &str, p: f64, ci: [f64; 2]) -> String {
    format!(
        "{who} {:.1}% ({:.1}\u{2013}{:.1}%)",
        100.0 * p,
        100.0 * ci[0],
        100.0 * ci[1]
    )
}

/// Both aircraft's win shares of a summary.
fn wins_text(s: &Summary) -> String {
    let [blue, red] = crate::play::explain::PLAYER_NAMES;
    format!(
        "{}, {}",
        share_text(blue, s.p_w1, s.ci.p_w1),
        share_text(red, s.p_w2, s.ci.p_w2)
    )
}

/// Why Case II's SMCTS-M beats MG by far: the reason docs/results.md gives.
const EXPLOITS_MG: &str = "With the paper's M_tree = 9 the search never selects but rates each of the nine joint maneuvers by one 10-maneuver playout against MG, so it exploits MG; a bigger tree makes it the conservative player the paper describes.";

impl Case {
    /// The paper's finding of this case beside `summary`, a study of it with wins
    /// checked as `check`; `case_i`, Case I's summary from the same run (same games,
    /// seed and check mode), where Cases II and IV are set against it.
    ///
    /// The rule: Case I agrees when the two aircraft's intervals overlap; Case III when
    /// the paper's 70% lies inside aircraft 1's interval; Cases II and IV when the share
    /// the paper says falls against Case I (aircraft 1's wins in II, both aircraft's
    /// wins in II, aircraft 1's losses in IV) is not significantly above Case I's (its
    /// interval starts at or below the end of Case I's). Without Case I they are set
    /// against one half, the most either aircraft can win in Case I, where both win
    /// alike.
    pub fn compare(
        self,
        check: TerminalCheck,
        summary: &Summary,
        case_i: Option<&Summary>,
    ) -> PaperComparison {
        let s = summary;
        let half = [0.5, 0.5];
        let with_i = |text: String| match case_i {
            Some(i) => format!("{text}; Case I: {}", wins_text(i)),
            None => text,
        };
        let (claim, measured, agrees, reason, doc): (String, String, bool, String, &str) =
            match self {
                Case::I => {
                    let agrees = !above(s.ci.p_w1, s.ci.p_w2) && !above(s.ci.p_w2, s.ci.p_w1);
                    let reason = if agrees {
                        "Both aircraft fly MG from the same starts (each played both ways round), so their shares differ only by chance: the two 95% intervals overlap."
                    } else {
                        "The two 95% intervals do not overlap, yet both aircraft fly MG from the same starts (each played both ways round): chance, or too few games."
                    };
                    (
                        "blue and red win alike (their 95% intervals overlap)".into(),
                        wins_text(s),
                        agrees,
                        reason.into(),
                        DOC_AGREES,
                    )
                }
                Case::II => {
                    let (w1, w2) = match case_i {
                        Some(i) => (i.ci.p_w1, i.ci.p_w2),
                        None => (half, half),
                    };
                    let more1 = above(s.ci.p_w1, w1);
                    let more2 = above(s.ci.p_w2, w2);
                    let reason = match (more1, more2, case_i.is_some()) {
                        (true, _, true) => format!(
                            "Blue wins significantly more than in Case I, not slightly less. {EXPLOITS_MG}"
                        ),
                        (true, _, false) => format!(
                            "Blue wins more than half the games, more than either aircraft can win in Case I (both win alike there). {EXPLOITS_MG}"
                        ),
                        (false, true, _) => "Red (MG) wins significantly more than against MG in Case I, where the paper has its wins turn into draws: chance, or too few games.".into(),
                        (false, false, true) => "Neither aircraft wins significantly more than in Case I, as the paper says. With the paper's M_tree = 9 blue usually wins far more: with few games the intervals are wide.".into(),
                        (false, false, false) => "Blue wins at most half the games, no more than either aircraft can win in Case I; run Cases I\u{2013}IV side by side to set it against Case I itself.".into(),
                    };
                    (
                        match case_i {
                            Some(_) => "blue and red win no more than in Case I (their intervals start at or below Case I's ends)".into(),
                            None => "blue wins no more than in Case I, so at most half the games (its interval starts at or below 50%)".into(),
                        },
                        with_i(wins_text(s)),
                        !more1 && !more2,
                        reason,
                        DOC_CASE_II,
                    )
                }
                Case::III => {
                    let p = PAPER_CASE_III_P_W1;
                    let [lo, hi] = s.ci.p_w1;
                    let agrees = lo <= p && p <= hi;
                    let [blue, _] = crate::play::explain::PLAYER_NAMES;
                    let reason = match (agrees, lo > p, check) {
                        (true, _, _) => "The paper's 70% lies inside blue's 95% interval.".into(),
                        (false, true, TerminalCheck::Substep) => "Wins are checked after every substep here; the paper checks only between maneuvers and so misses the wins flown through between two checks. With checks between maneuvers blue wins less than 70%: the paper's figure lies between the two check modes.".into(),
                        (false, false, TerminalCheck::Decision) => "Wins are checked between maneuvers only, as in the paper, which misses the wins flown through between two checks; with checks after every substep blue wins more than 70%: the paper's figure lies between the two check modes.".into(),
                        (false, _, _) => "The paper's 70% lies outside blue's 95% interval, on the side the check mode does not explain: chance, or too few games.".into(),
                    };
                    (
                        format!(
                            "{blue} wins about {:.0}% (inside its 95% interval)",
                            100.0 * p
                        ),
                        share_text(blue, s.p_w1, s.ci.p_w1),
                        agrees,
                        reason,
                        DOC_CASE_III,
                    )
                }
                Case::IV => {
                    let w2 = case_i.map_or(half, |i| i.ci.p_w2);
                    let more = above(s.ci.p_w2, w2);
                    let reason = match (more, case_i.is_some()) {
                        (false, true) => {
                            "Blue rolls at half the rate and still loses no more often than in Case I: its search turns the losses into draws."
                        }
                        (false, false) => {
                            "Blue loses at most half the games, all that can be judged without Case I (both aircraft win alike there, at most half each); run Cases I\u{2013}IV side by side to set it against Case I itself."
                        }
                        (true, true) => {
                            "Blue loses significantly more often than in Case I, where docs/results.md finds it losing less: chance, or too few games."
                        }
                        (true, false) => {
                            "Blue loses more than half the games, more than either aircraft loses in Case I (both win alike there): chance, or too few games."
                        }
                    };
                    (
                        match case_i {
                            Some(_) => "red wins no more than in Case I (its interval starts at or below Case I's end)".into(),
                            None => "red wins no more than in Case I, so at most half the games (its interval starts at or below 50%)".into(),
                        },
                        with_i(wins_text(s)),
                        !more,
                        reason.into(),
                        DOC_AGREES,
                    )
                }
            };
        PaperComparison {
            case: self.name(),
            finding: self.paper_finding(),
            claim,
            measured,
            verdict: if agrees {
                Verdict::Agrees
            } else {
                Verdict::Differs
            },
            reason,
            doc,
        }
    }
}

impl core::str::FromStr for Case {
    type Err = Error;
    fn from_str(s: &str) -> Result<Case> {
        match s.trim().to_ascii_uppercase().as_str() {
            "I" | "1" => Ok(Case::I),
            "II" | "2" => Ok(Case::II),
            "III" | "3" => Ok(Case::III),
            "IV" | "4" => Ok(Case::IV),
            _ => Err(Error::parse("case", s, "I, II, III or IV")),
        }
    }
}

impl StudyConfig {
    /// A study of `tactics` with the paper's aircraft, win set, shaping, start
    /// distribution and K_game, wins checked as `check` (a custom study's base).
    pub fn paper(tactics: [Tactic; 2], games: u32, seed: u64, check: TerminalCheck) -> StudyConfig {
        StudyConfig {
            aircraft: [AircraftParams::PAPER; 2],
            rules: Rules {
                check,
                ..Rules::PAPER
            },
            tactics,
            initial: InitialConditions::DEFAULT,
            k_game: K_GAME_PAPER,
            games,
            seed,
        }
    }

    /// A study's base from what a user names: a paper case (its tactics and aircraft),
    /// or else a pair of tactics (MG where none is named) with the paper's aircraft. A
    /// case fixes both tactics, so naming one as well is refused. The CLI's flags and the
    /// JS decoder both start here.
    pub fn named(
        case: Option<&str>,
        tactics: [Option<Tactic>; 2],
        games: u32,
        seed: u64,
        check: TerminalCheck,
    ) -> Result<StudyConfig> {
        match case {
            Some(c) => {
                if tactics.iter().any(Option::is_some) {
                    return Err(Error::Inconsistent {
                        field: "p1/p2".into(),
                        rule: "a case fixes both tactics; leave out p1/p2 or the case".into(),
                    });
                }
                Ok(c.parse::<Case>()?.config(games, seed, check))
            }
            None => Ok(StudyConfig::paper(
                tactics.map(|t| t.unwrap_or(Tactic::Mg)),
                games,
                seed,
                check,
            )),
        }
    }

    /// Checks every part and builds the engagement.
    pub fn validate(&self) -> Result<Dogfight> {
        GAMES.check_int("games", u64::from(self.games))?;
        crate::input::SEED.check_int("seed", self.seed)?;
        crate::play::engagement::check_k_game("k_game", self.k_game)?;
        self.tactics[0].validate().map_err(|e| e.within("p1"))?;
        self.tactics[1].validate().map_err(|e| e.within("p2"))?;
        self.initial.validate().map_err(|e| e.within("initial"))?;
        Dogfight::new(self.aircraft, self.rules)
    }

    /// Games `[from, to)` of shard `k` (1-based) of `n`: disjoint, contiguous, covering
    /// all games.
    pub fn shard(&self, k: u32, n: u32) -> Result<(u32, u32)> {
        if n == 0 || k == 0 || k > n {
            return Err(Error::Inconsistent {
                field: "shard".into(),
                rule: format!("K/N needs 1 <= K <= N (got {k}/{n})"),
            });
        }
        let m = u64::from(self.games);
        let from = (m * u64::from(k - 1) / u64::from(n)) as u32;
        let to = (m * u64::from(k) / u64::from(n)) as u32;
        Ok((from, to))
    }
}

/// One game of a study.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct GameResult {
    /// Game index `g` in the study.
    pub index: u32,
    /// Draw of initial conditions (`g / 2`).
    pub draw: u32,
    /// True for the replay with the aircraft's starting states swapped.
    pub swapped: bool,
    /// Win of an aircraft, or draw.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "FinalOutcome"))]
    pub outcome: Outcome,
    /// Time of the win, s.
    pub win_time: Option<f64>,
    /// Joint maneuvers flown (each is two decisions).
    pub maneuvers: u32,
    /// The initial states of aircraft 1 and 2.
    pub initial: [AircraftState; 2],
}

/// The initial state and tactic seed of game `index`.
fn setup(
    cfg: &StudyConfig,
    game: &Dogfight,
    index: u32,
) -> Result<(crate::model::dogfight::DogfightState, u64)> {
    let draw = index / 2;
    let swapped = index % 2 == 1;
    let draw_seed = derive_seed(cfg.seed, u64::from(draw));
    let s = cfg
        .initial
        .draw(game, &mut Rng::stream(draw_seed, streams::INITIAL))?;
    let s = if swapped {
        game.initial_state(s.aircraft[1], s.aircraft[0])?
    } else {
        s
    };
    Ok((s, derive_seed(draw_seed, 1 + u64::from(swapped))))
}

/// Plays game `index` of the study (time budgets read `clock`).
pub fn play_game_with_clock(
    cfg: &StudyConfig,
    game: &Dogfight,
    index: u32,
    clock: &dyn Fn() -> Box<dyn Clock + Send>,
) -> Result<GameResult> {
    play_game_observed(cfg, game, index, clock, &mut |_| {})
}

/// Plays game `index` of the study as [`play_game_with_clock`] does, telling
/// `on_maneuver` the joint maneuvers flown after each one (a page's progress within a
/// long game). The same game, draw for draw.
pub fn play_game_observed(
    cfg: &StudyConfig,
    game: &Dogfight,
    index: u32,
    clock: &dyn Fn() -> Box<dyn Clock + Send>,
    on_maneuver: &mut dyn FnMut(u32),
) -> Result<GameResult> {
    let (start, seed) = setup(cfg, game, index)?;
    let mut p1 = cfg.tactics[0].pilot(clock()).map_err(|e| e.within("p1"))?;
    let mut p2 = cfg.tactics[1].pilot(clock()).map_err(|e| e.within("p2"))?;
    // A tick per maneuver as well as the searches' own: a long game of quick decisions
    // (MG, the paper's nine-node search) then still shows it is alive.
    let ticker = clock();
    let mut maneuvers = 0u32;
    let (outcome, win_time) = runner::play_observed(
        game,
        start,
        [&mut *p1, &mut *p2],
        seed,
        PlayOptions {
            k_game: cfg.k_game,
            record_substeps: false,
            record_reports: false,
        },
        &mut |f| {
            maneuvers = f.k;
            on_maneuver(f.k);
            ticker.tick();
            Ok(())
        },
    )?;
    Ok(GameResult {
        index,
        draw: index / 2,
        swapped: index % 2 == 1,
        outcome,
        win_time,
        maneuvers,
        initial: start.aircraft,
    })
}

/// Plays game `index` of the study (no clock: time budgets are refused).
pub fn play_game(cfg: &StudyConfig, game: &Dogfight, index: u32) -> Result<GameResult> {
    play_game_with_clock(cfg, game, index, &|| Box::new(NoClock))
}

/// Most frames a [`Replay`] holds (about 17 MB): the paper's 70-maneuver game has
/// 1,400 substeps, all kept; a longer one is thinned to every `stride`-th substep.
pub const MAX_REPLAY_FRAMES: u64 = 200_000;

/// One game of a study flown again, with its frames (for a replay or a plot): bounded
/// in size whatever the game's length, see [`MAX_REPLAY_FRAMES`].
#[derive(Clone, Debug, PartialEq)]
pub struct Replay {
    /// The joint maneuver flown at each decision.
    pub maneuvers: Vec<[crate::model::aircraft::Maneuver; 2]>,
    /// Win of an aircraft, or draw.
    pub outcome: Outcome,
    /// Time of the win, s.
    pub win_time: Option<f64>,
    /// The initial state.
    pub initial: crate::model::dogfight::DogfightState,
    /// Substeps per frame: 1 (every substep) unless the game could be longer than
    /// [`MAX_REPLAY_FRAMES`] substeps.
    pub stride: u32,
    /// `(tick, both aircraft)`: the initial state, every `stride`-th substep and the
    /// last one.
    pub frames: Vec<(u32, [AircraftState; 2])>,
    /// The evaluation of the initial state ([`crate::play::evaluation`]).
    pub start_evaluation: f64,
    /// The move list: one row per maneuver.
    pub moves: Vec<crate::play::evaluation::MoveRow>,
}

/// Substeps per frame so that a game of `k_game` maneuvers of `substeps` substeps has
/// at most `max_frames` frames (plus the last).
pub fn frame_stride(k_game: u32, substeps: u32, max_frames: u64) -> u32 {
    let n = u64::from(k_game) * u64::from(substeps);
    n.div_ceil(max_frames.max(1)).clamp(1, u64::from(u32::MAX)) as u32
}

/// Game `index` of the study flown again with its frames, in memory bounded by
/// [`MAX_REPLAY_FRAMES`] (time budgets read `clock`). The same game as
/// [`play_game_with_clock`] plays.
pub fn replay_frames(
    cfg: &StudyConfig,
    index: u32,
    clock: &dyn Fn() -> Box<dyn Clock + Send>,
) -> Result<Replay> {
    let game = cfg.validate()?;
    if index >= cfg.games {
        return Err(Error::range(
            "game",
            f64::from(index),
            format!("must be a game index in [0, {})", cfg.games),
        ));
    }
    let (start, seed) = setup(cfg, &game, index)?;
    let mut p1 = cfg.tactics[0].pilot(clock()).map_err(|e| e.within("p1"))?;
    let mut p2 = cfg.tactics[1].pilot(clock()).map_err(|e| e.within("p2"))?;
    let stride = frame_stride(cfg.k_game, cfg.aircraft[0].substeps, MAX_REPLAY_FRAMES);
    let ticker = clock();
    let mut frames = vec![(start.tick, start.aircraft)];
    let mut maneuvers = Vec::new();
    let (outcome, win_time) = runner::play_observed(
        &game,
        start,
        [&mut *p1, &mut *p2],
        seed,
        PlayOptions {
            k_game: cfg.k_game,
            record_substeps: true,
            record_reports: false,
        },
        &mut |f| {
            ticker.tick();
            maneuvers.push(f.joint);
            let first = f.state.tick + 1 - f.substeps.len() as u32;
            let last = f.substeps.len().saturating_sub(1);
            for (j, a) in f.substeps.iter().enumerate() {
                let tick = first + j as u32;
                let end = j == last && (f.state.status.is_terminal() || f.k == cfg.k_game);
                if tick.is_multiple_of(stride) || end {
                    frames.push((tick, *a));
                }
            }
            Ok(())
        },
    )?;
    let (start_evaluation, moves) = crate::play::evaluation::move_rows(&game, &start, &maneuvers);
    Ok(Replay {
        start_evaluation,
        moves,
        maneuvers,
        outcome,
        win_time,
        initial: start,
        stride,
        frames,
    })
}

/// Plays games `[from, to)` in order on this thread.
pub fn run_range(cfg: &StudyConfig, from: u32, to: u32) -> Result<Vec<GameResult>> {
    let game = cfg.validate()?;
    (from..to.min(cfg.games))
        .map(|g| play_game(cfg, &game, g))
        .collect()
}

/// The 95% intervals of the three proportions.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Intervals {
    /// Of `P_w1`.
    pub p_w1: [f64; 2],
    /// Of `P_w2`.
    pub p_w2: [f64; 2],
    /// Of `P_d`.
    pub p_d: [f64; 2],
}

/// What a study found.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Summary {
    /// Games played.
    pub games: u64,
    /// Wins of aircraft 1.
    pub wins1: u64,
    /// Wins of aircraft 2.
    pub wins2: u64,
    /// Draws.
    pub draws: u64,
    /// `P_w1 = M_w1 / M_s`.
    pub p_w1: f64,
    /// `P_w2`.
    pub p_w2: f64,
    /// `P_d`.
    pub p_d: f64,
    /// Wilson 95% intervals.
    pub ci: Intervals,
    /// Mean time to win of aircraft 1's wins, s.
    pub mean_win_time1: Option<f64>,
    /// Mean time to win of aircraft 2's wins, s.
    pub mean_win_time2: Option<f64>,
    /// Mean time to win over all wins, s.
    pub mean_win_time: Option<f64>,
    /// Decisions taken (two per joint maneuver).
    pub decisions: u64,
}

/// A running count of game results: what a study keeps in memory however many games
/// it plays (the rows themselves can be streamed to a file).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Tally {
    games: u64,
    wins: [u64; 2],
    time: [f64; 2],
    decisions: u64,
}

impl Tally {
    /// Counts one game.
    pub fn add(&mut self, r: &GameResult) {
        self.games += 1;
        self.decisions += 2 * u64::from(r.maneuvers);
        if let Outcome::Win(p) = r.outcome {
            self.wins[p.index()] += 1;
            self.time[p.index()] += r.win_time.unwrap_or(0.0);
        }
    }

    /// Games counted.
    pub fn games(&self) -> u64 {
        self.games
    }

    /// Counts, proportions and intervals so far.
    pub fn summary(&self) -> Summary {
        let n = self.games;
        let wins = self.wins;
        let time = self.time;
        let draws = n - wins[0] - wins[1];
        let frac = |k: u64| if n == 0 { 0.0 } else { k as f64 / n as f64 };
        let mean = |t: f64, k: u64| (k > 0).then(|| t / k as f64);
        Summary {
            games: n,
            wins1: wins[0],
            wins2: wins[1],
            draws,
            p_w1: frac(wins[0]),
            p_w2: frac(wins[1]),
            p_d: frac(draws),
            ci: Intervals {
                p_w1: wilson(wins[0], n),
                p_w2: wilson(wins[1], n),
                p_d: wilson(draws, n),
            },
            mean_win_time1: mean(time[0], wins[0]),
            mean_win_time2: mean(time[1], wins[1]),
            mean_win_time: mean(time[0] + time[1], wins[0] + wins[1]),
            decisions: self.decisions,
        }
    }
}

/// Counts, proportions and intervals of a set of game results.
pub fn summarize(results: &[GameResult]) -> Summary {
    let mut t = Tally::default();
    for r in results {
        t.add(r);
    }
    t.summary()
}

/// A shard's (or a whole study's) results with the configuration that made them:
/// what `dogfight study --shard` writes and `dogfight merge` combines.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Partial {
    /// Format version: 3 ([`PARTIAL_VERSION`]), the first whose rows carry checksums;
    /// older files are refused (their rows cannot be checked).
    pub version: u32,
    /// The study.
    pub config: StudyConfig,
    /// Games `[from, to)`.
    pub range: [u32; 2],
    /// One row per game, in index order.
    pub results: Vec<ShardRow>,
}

impl Partial {
    /// The partial result of games `[from, to)` of `config`, each row with its
    /// checksum.
    ///
    /// # Errors
    ///
    /// When the configuration is invalid.
    pub fn new(config: &StudyConfig, range: [u32; 2], results: &[GameResult]) -> Result<Partial> {
        let check = ShardCheck::new(config)?;
        Ok(Partial {
            version: PARTIAL_VERSION,
            config: config.clone(),
            range,
            results: results.iter().map(|r| check.row(r)).collect(),
        })
    }
}

/// One game's row in a shard file: the result and its checksum
/// ([`ShardCheck::checksum`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ShardRow {
    /// The game's result.
    #[serde(flatten)]
    pub result: GameResult,
    /// Its checksum: 16 hexadecimal digits.
    pub check: String,
}

/// FNV-1a, 64 bits: a checksum any language recomputes in a few lines, the same on
/// every platform (bytes in, integer arithmetic only).
#[derive(Clone, Copy)]
struct Fnv(u64);

impl Fnv {
    const START: Fnv = Fnv(0xcbf2_9ce4_8422_2325);

    fn bytes(mut self, data: &[u8]) -> Fnv {
        for &b in data {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
        }
        self
    }

    fn f64(self, x: f64) -> Fnv {
        self.bytes(&x.to_bits().to_le_bytes())
    }
}

/// Checks the rows of a shard against their study, and writes their checksums.
///
/// What a row claims is checked as far as it can be without replaying the game: the
/// start follows from (study seed, index) and is recomputed exactly; the maneuvers fit
/// `K_game`, a draw lasted all of them and a win ended the game, at a substep time
/// (`tick * dt`) within its last maneuver (at its end when wins are checked per
/// decision). The outcome, the win time and the maneuvers are what only a replay could
/// confirm: they are protected by the row's checksum, FNV-1a over the study's
/// configuration (its JSON as the core writes it) and the row's fields, so that a row
/// edited by hand, or moved from another study, is refused. It is a checksum, not a
/// signature: it catches edits and corruption, not a forger who recomputes it.
pub struct ShardCheck {
    config: StudyConfig,
    game: Dogfight,
    study: Fnv,
}

impl ShardCheck {
    /// The checker of `config`'s rows.
    ///
    /// # Errors
    ///
    /// When the configuration is invalid.
    pub fn new(config: &StudyConfig) -> Result<ShardCheck> {
        let game = config.validate()?;
        let json = serde_json::to_string(config).map_err(|e| Error::Inconsistent {
            field: "config".into(),
            rule: format!("cannot be written as JSON: {e}"),
        })?;
        Ok(ShardCheck {
            config: config.clone(),
            game,
            study: Fnv::START.bytes(json.as_bytes()),
        })
    }

    /// The checksum of a row of this study: 16 hexadecimal digits of FNV-1a over the
    /// configuration's JSON, then the index, the outcome's code, the win time (a 0
    /// byte for none, else 1 and its bits), the maneuvers and both initial states'
    /// five numbers (integers and bits little-endian).
    pub fn checksum(&self, r: &GameResult) -> String {
        let mut h = self
            .study
            .bytes(&r.index.to_le_bytes())
            .bytes(r.outcome.code().as_bytes());
        h = match r.win_time {
            None => h.bytes(&[0]),
            Some(t) => h.bytes(&[1]).f64(t),
        };
        h = h.bytes(&r.maneuvers.to_le_bytes());
        for a in &r.initial {
            for x in [a.x, a.y, a.v, a.heading, a.bank] {
                h = h.f64(x);
            }
        }
        format!("{:016x}", h.0)
    }

    /// A result as the row a shard file holds.
    pub fn row(&self, r: &GameResult) -> ShardRow {
        ShardRow {
            check: self.checksum(r),
            result: r.clone(),
        }
    }

    /// Checks a row read from a shard file (see [`ShardCheck`]); the error names the
    /// row and what is wrong with it.
    ///
    /// # Errors
    ///
    /// When any check fails.
    pub fn verify(&self, row: &ShardRow) -> Result<()> {
        let r = &row.result;
        let cfg = &self.config;
        r.validate(cfg)?;
        let bad = |rule: String| Error::Inconsistent {
            field: format!("results[{}]", r.index),
            rule,
        };
        let (start, _) = setup(cfg, &self.game, r.index)?;
        if start.aircraft != r.initial {
            return Err(bad(format!(
                "its initial states are not the ones seed {} draws for game {}",
                cfg.seed, r.index
            )));
        }
        let substeps = cfg.aircraft[0].substeps;
        let dt = cfg.aircraft[0].dt;
        match r.win_time {
            None if r.maneuvers != cfg.k_game => {
                return Err(bad(format!(
                    "a draw lasts all kGame = {} maneuvers, not {}",
                    cfg.k_game, r.maneuvers
                )));
            }
            None => {}
            Some(t) => {
                let last = u64::from(r.maneuvers) * u64::from(substeps);
                let first = match cfg.rules.check {
                    TerminalCheck::Substep => last - u64::from(substeps) + 1,
                    TerminalCheck::Decision => last,
                };
                let tick = (t / dt).round();
                let on_grid = (first as f64..=last as f64).contains(&tick) && tick * dt == t;
                if !on_grid {
                    return Err(bad(format!(
                        "a win at {t} s does not end maneuver {} (substeps of {dt} s from {:.2} s to {:.2} s)",
                        r.maneuvers,
                        first as f64 * dt,
                        last as f64 * dt
                    )));
                }
            }
        }
        if row.check != self.checksum(r) {
            return Err(bad(
                "its checksum does not match the row: it was changed after the study wrote it, or belongs to another study".into(),
            ));
        }
        Ok(())
    }
}

impl GameResult {
    /// Checks a result read from outside (a shard file) against its study: the index
    /// in range with its draw and swap, the maneuvers within `K_game`, a win time for a
    /// win only (finite, within the game), valid initial states.
    pub fn validate(&self, cfg: &StudyConfig) -> Result<()> {
        let bad = |rule: String| Error::Inconsistent {
            field: format!("results[{}]", self.index),
            rule,
        };
        if self.index >= cfg.games {
            return Err(bad(format!("index must be below games ({})", cfg.games)));
        }
        if self.draw != self.index / 2 || self.swapped != (self.index % 2 == 1) {
            return Err(bad("draw must be index / 2 and swapped index odd".into()));
        }
        if self.maneuvers > cfg.k_game {
            return Err(bad(format!(
                "maneuvers ({}) must be at most kGame ({})",
                self.maneuvers, cfg.k_game
            )));
        }
        let longest = f64::from(self.maneuvers) * cfg.aircraft[0].maneuver_time();
        match (self.outcome, self.win_time) {
            (Outcome::Win(_), Some(t))
                if t.is_finite() && t > 0.0 && t <= longest * (1.0 + 1e-12) => {}
            (Outcome::Draw, None) => {}
            _ => {
                return Err(bad(
                    "a win needs a win time within the game, a draw none".into()
                ));
            }
        }
        for (i, s) in self.initial.iter().enumerate() {
            s.validate(&cfg.aircraft[i])
                .map_err(|e| e.within(&format!("results[{}].initial[{i}]", self.index)))?;
        }
        Ok(())
    }
}

/// The format version of partial results written now (and the only one read): the
/// first whose rows carry checksums.
pub const PARTIAL_VERSION: u32 = 3;

/// Refuses a partial result's format version other than [`PARTIAL_VERSION`].
///
/// # Errors
///
/// For any other version, saying why.
pub fn check_version(version: u32) -> Result<()> {
    if version == PARTIAL_VERSION {
        return Ok(());
    }
    Err(Error::Inconsistent {
        field: "version".into(),
        rule: if version < PARTIAL_VERSION {
            format!(
                "format {version} has no row checksums, so its rows cannot be checked: run the shard again with this dogfight (format {PARTIAL_VERSION})"
            )
        } else {
            format!("format {version} is newer than this dogfight's ({PARTIAL_VERSION})")
        },
    })
}

/// Combines partial results of one study exactly: same configuration, disjoint ranges,
/// together covering every game, every row checked ([`ShardCheck::verify`]). Returns
/// the results in game order.
pub fn merge(parts: &[Partial]) -> Result<(StudyConfig, Vec<GameResult>)> {
    let Some(first) = parts.first() else {
        return Err(Error::Inconsistent {
            field: "merge".into(),
            rule: "needs at least one partial result".into(),
        });
    };
    let check = ShardCheck::new(&first.config)?;
    for (i, p) in parts.iter().enumerate() {
        check_version(p.version).map_err(|e| e.within(&format!("merge: file {}", i + 1)))?;
        if p.config != first.config {
            return Err(Error::Inconsistent {
                field: format!("merge: file {}", i + 1),
                rule: "is a shard of a different study (its configuration differs from the first file's)".into(),
            });
        }
        let [from, to] = p.range;
        let ok = p.results.len() == (to.saturating_sub(from)) as usize
            && p.results
                .iter()
                .zip(from..to)
                .all(|(r, g)| r.result.index == g);
        if !ok {
            return Err(Error::Inconsistent {
                field: format!("merge: file {}", i + 1),
                rule: format!("its results do not match its range [{from}, {to})"),
            });
        }
    }
    let mut ordered: Vec<&Partial> = parts.iter().collect();
    ordered.sort_by_key(|p| p.range[0]);
    let mut next = 0u32;
    for p in &ordered {
        if p.range[0] != next {
            return Err(Error::Inconsistent {
                field: "merge".into(),
                rule: if p.range[0] < next {
                    format!("shards overlap at game {}", p.range[0])
                } else {
                    format!("games [{next}, {}) are missing", p.range[0])
                },
            });
        }
        next = p.range[1];
    }
    if next != first.config.games {
        return Err(Error::Inconsistent {
            field: "merge".into(),
            rule: format!("games [{next}, {}) are missing", first.config.games),
        });
    }
    let mut results = Vec::with_capacity(first.config.games as usize);
    for row in ordered.iter().flat_map(|p| &p.results) {
        check.verify(row)?;
        results.push(row.result.clone());
    }
    Ok((first.config.clone(), results))
}

/// Mirror check used by tests and docs: the outcome seen from the other aircraft.
pub fn swap_outcome(o: Outcome) -> Outcome {
    match o {
        Outcome::Win(p) => Outcome::Win(p.other()),
        Outcome::Draw => Outcome::Draw,
    }
}

/// The player of an outcome, if a win.
pub fn winner(o: Outcome) -> Option<Player> {
    match o {
        Outcome::Win(p) => Some(p),
        Outcome::Draw => None,
    }
}

/// The CSV header of [`to_csv`].
pub const CSV_HEADER: &str =
    "index,draw,swapped,outcome,win_time,maneuvers,x1,y1,v1,heading1,bank1,x2,y2,v2,heading2,bank2";

/// Per-game results as CSV (one row per game; floats in shortest round-trip form, so
/// [`from_csv`] reads back exactly the same results).
pub fn to_csv(results: &[GameResult]) -> String {
    let mut out = String::with_capacity(64 + results.len() * 160);
    out.push_str(CSV_HEADER);
    out.push('\n');
    for r in results {
        out.push_str(&csv_row(r));
    }
    out
}

/// One game's CSV row, with its line end (the rows of [`to_csv`], for streaming).
pub fn csv_row(r: &GameResult) -> String {
    let [a, b] = &r.initial;
    format!(
        "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
        r.index,
        r.draw,
        r.swapped,
        r.outcome.code(),
        r.win_time.map(|t| t.to_string()).unwrap_or_default(),
        r.maneuvers,
        a.x,
        a.y,
        a.v,
        a.heading,
        a.bank,
        b.x,
        b.y,
        b.v,
        b.heading,
        b.bank
    )
}

/// Reads the CSV written by [`to_csv`].
pub fn from_csv(text: &str) -> Result<Vec<GameResult>> {
    let mut lines = text.lines();
    if lines.next().map(str::trim) != Some(CSV_HEADER) {
        return Err(Error::parse(
            "csv",
            text.lines().next().unwrap_or(""),
            CSV_HEADER,
        ));
    }
    let mut out = Vec::new();
    for (n, line) in lines.enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        let row = n + 2;
        let f: Vec<&str> = line.split(',').collect();
        let bad = |what: &str| Error::parse(format!("csv line {row}"), line, what.to_string());
        if f.len() != 16 {
            return Err(bad("16 comma-separated fields"));
        }
        let num = |i: usize| f[i].parse::<f64>().map_err(|_| bad("a number"));
        let int = |i: usize| f[i].parse::<u32>().map_err(|_| bad("an integer"));
        let outcome = match f[3] {
            "win1" => Outcome::Win(Player::One),
            "win2" => Outcome::Win(Player::Two),
            "draw" => Outcome::Draw,
            _ => return Err(bad("win1, win2 or draw")),
        };
        let state = |i: usize| -> Result<AircraftState> {
            Ok(AircraftState {
                x: num(i)?,
                y: num(i + 1)?,
                v: num(i + 2)?,
                heading: num(i + 3)?,
                bank: num(i + 4)?,
            })
        };
        out.push(GameResult {
            index: int(0)?,
            draw: int(1)?,
            swapped: f[2].parse::<bool>().map_err(|_| bad("true or false"))?,
            outcome,
            win_time: if f[4].is_empty() { None } else { Some(num(4)?) },
            maneuvers: int(5)?,
            initial: [state(6)?, state(11)?],
        });
    }
    Ok(out)
}
