//! The matrix games of the matrix tab and the benchmark games (`solveGame`,
//! `exploitability`, `gameSearch`, `GameMatch`, the Goofspiel widget).

use super::*;

/// Solves a zero-sum matrix game given as the row player's payoff rows
/// (`number[][]`, 1 to 9 rows of equal length 1 to 9, finite entries).
/// Returns `{ value, row, col }`: the game's value and both maxmin mixed strategies.
#[wasm_bindgen(js_name = solveMatrixGame, unchecked_return_type = "MatrixSolution")]
pub fn solve_matrix_game(
    #[wasm_bindgen(unchecked_param_type = "number[][]")] matrix: JsValue,
) -> Result<JsValue, JsValue> {
    let rows: Vec<Vec<f64>> = from_js("matrix", matrix)?;
    let sol = crate::engine::solver::solve_rows(&rows).map_err(js_err)?;
    to_js(&sol.to_mixed())
}

/// A payoff matrix checked as `solveMatrixGame` and `matrixSearch` check it (1 to 9
/// rows of equal length 1 to 9, finite entries), returned as a copy; or the refusal
/// naming what is wrong. Lets a page refuse a bad game before it starts a search.
#[wasm_bindgen(js_name = checkMatrix, unchecked_return_type = "number[][]")]
pub fn check_matrix(
    #[wasm_bindgen(unchecked_param_type = "number[][]")] matrix: JsValue,
) -> Result<JsValue, JsValue> {
    let rows: Vec<Vec<f64>> = from_js("matrix", matrix)?;
    crate::engine::solver::check_rows(&rows).map_err(js_err)?;
    to_js(&rows)
}

/// The note a page shows beside a payoff matrix, worked out by the core from the
/// matrix itself (checked as `solveMatrixGame` checks it): `{ value, row, col,
/// symmetric, pure, text }`, `text` one sentence on its symmetry, value and how its
/// equilibrium mixes.
#[wasm_bindgen(js_name = matrixNote, unchecked_return_type = "MatrixNote")]
pub fn matrix_note(
    #[wasm_bindgen(unchecked_param_type = "number[][]")] matrix: JsValue,
) -> Result<JsValue, JsValue> {
    let rows: Vec<Vec<f64>> = from_js("matrix", matrix)?;
    to_js(&crate::games::matrix_search::matrix_note(&rows).map_err(js_err)?)
}

/// Runs the SMCTS engine on a one-shot matrix game (teaching demo): `options` is
/// `{ policy?: "ucb1" | "thompson" | "ucb1-tuned" | "exp3" | "rm", iterations?,
/// final?, seed? }`; returns `{ row, col, exploitability, value, nashRow, nashCol,
/// iterations }`.
#[wasm_bindgen(js_name = matrixSearch, unchecked_return_type = "MatrixSearchResult")]
pub fn matrix_search(
    #[wasm_bindgen(unchecked_param_type = "number[][]")] matrix: JsValue,
    options: Option<MatrixSearchOptionsArg>,
) -> Result<JsValue, JsValue> {
    let options = given(options);
    let (rows, config, seed) =
        decode::matrix_search(&json_of("matrix", &matrix)?, &json_of("options", &options)?)
            .map_err(js_err)?;
    let r = crate::games::matrix_search::matrix_search(&rows, &config, seed).map_err(js_err)?;
    to_js(&r)
}

/// The Goofspiel widget's game and the computer's search from its attributes
/// (`{ cards, returns, p2 }`, each a string, `null` or left out), read and checked by
/// the core: `{ spec, cards, tactic, maxCards, maxIterations, maxTimeMs }`, or the
/// refusal naming the attribute (`cards`, `returns`, `p2`, `p2.iterations`). The game
/// is Goofspiel with the point cards in descending order, 5 cards and the point
/// difference unless said otherwise, at most `maxCards`; the computer's tactic is a
/// game search tactic (as `GameMatch.search` reads it) within `maxIterations` and
/// `maxTimeMs` a turn.
#[wasm_bindgen(js_name = goofspielWidget, unchecked_return_type = "WidgetGame")]
pub fn goofspiel_widget(
    #[wasm_bindgen(unchecked_param_type = "WidgetAttributes")] attributes: JsValue,
) -> Result<JsValue, JsValue> {
    let a: Option<crate::boundary::page::WidgetAttributes> = from_js("attributes", attributes)?;
    to_js(&crate::boundary::page::goofspiel_widget(&a.unwrap_or_default()).map_err(js_err)?)
}

// --- Matrix mode (the hands-on matrix games of the playground's matrix tab) ---

/// The matrix games of the teaching pages, in picker order: `{ key, label, rows,
/// cols, matrix, note }[]`, `matrix` the row player's payoffs (the column player gets
/// their negative).
#[wasm_bindgen(js_name = matrixPresets, unchecked_return_type = "MatrixPreset[]")]
pub fn matrix_presets() -> Result<JsValue, JsValue> {
    to_js(&crate::games::matrix_search::PRESETS)
}

#[wasm_bindgen(typescript_custom_section)]
pub(super) const MATRIX_PRESET_TS: &'static str = r#"
/** A matrix game of `matrixPresets()`: row-player payoffs, action names, a teaching note. */
export interface MatrixPreset { key: string; label: string; rows: string[]; cols: string[]; matrix: number[][]; note: string; }
"#;

/// A game spec (`"goofspiel:cards=5"`, `"oshi-zumo:coins=10,size=3,min-bid=1"`) from
/// a JS value, parsed by the core.
pub(super) fn game_spec_of(v: &JsValue) -> Result<crate::games::GameSpec, JsValue> {
    string_of("spec", v)?.parse().map_err(js_err)
}

/// A game search's configuration from a tactic string, as `dogfight game` reads it
/// (the games' defaults first), a time budget allowed: the wasm has a clock.
pub(super) fn game_search_config_of(v: &JsValue) -> Result<SearchConfig, JsValue> {
    crate::play::game_search::search_config_timed("tactic", &string_of("tactic", v)?)
        .map_err(js_err)
}

/// What `gameSearch` gives.
#[derive(Serialize, tsify::Tsify)]
#[serde(rename_all = "camelCase")]
pub(super) struct GameSearchResult {
    /// The canonical spec.
    spec: String,
    /// The search's canonical tactic, every option spelled out.
    tactic: String,
    /// Iterations run.
    iterations: u64,
    /// Tree nodes below the root.
    nodes: u64,
    /// Did the tree stop growing at its memory ceiling?
    ceiling_reached: bool,
    /// NashConv of the strategy the search leaves (its mean strategy at every tree
    /// node, uniform off the tree), by exact best response.
    nash_conv: f64,
    /// NashConv / 2.
    exploitability: f64,
}

/// Searches a game from its initial state with a search `tactic` string (as
/// `GameMatch.search` reads it), seeded by `seed`, and measures the strategy it leaves
/// exactly: `{ spec, tactic, iterations, nodes, ceilingReached, nashConv,
/// exploitability }`, the numbers of `dogfight game exploitability SPEC --policy
/// TACTIC`. The best response is bounded as `solveGame`.
#[wasm_bindgen(js_name = gameSearch, unchecked_return_type = "GameSearchResult")]
pub fn game_search(
    #[wasm_bindgen(unchecked_param_type = "string")] spec: JsValue,
    #[wasm_bindgen(unchecked_param_type = "string")] tactic: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
) -> Result<JsValue, JsValue> {
    let spec = game_spec_of(&spec)?;
    let config = within_page(game_search_config_of(&tactic)?);
    let seed = seed_arg(&seed)?;
    let m = crate::games::tasks::search_nash_conv_of(&spec, &config, seed, &JsClock, &JsClock)
        .map_err(js_err)?;
    to_js(&GameSearchResult {
        spec: spec.to_string(),
        tactic: crate::play::tactics::Tactic::Smcts(config).name(),
        iterations: m.iterations,
        nodes: m.nodes,
        ceiling_reached: m.ceiling_reached,
        nash_conv: m.nash_conv.nash_conv,
        exploitability: m.nash_conv.exploitability(),
    })
}

/// What `solveGame` gives.
#[derive(Serialize, tsify::Tsify)]
#[serde(rename_all = "camelCase")]
pub(super) struct GameSolution {
    /// The canonical spec, every option spelled out.
    spec: String,
    /// The game's value to player 1.
    value: f64,
    /// Non-terminal game-tree nodes (histories) per depth, as numbers (exact up to
    /// 2^53; larger counts are rounded).
    nodes_per_depth: Vec<f64>,
    /// Those of them whose stage game has no pure saddle point.
    no_saddle_per_depth: Vec<f64>,
    /// Distinct non-terminal states solved.
    states: usize,
}

/// Solves a game exactly by backward induction: `spec` is a game spec string.
/// Returns `{ spec, value, nodesPerDepth, noSaddlePerDepth, states }`. Refused (a
/// `DogfightError` with path `game`) when the game has more than a million distinct
/// states or needs more than the solver's work or visit limits (a few seconds):
/// Goofspiel(5) takes about a millisecond, Oshi-Zumo(10, 3, 1) well under a second.
#[wasm_bindgen(js_name = solveGame, unchecked_return_type = "GameSolution")]
pub fn solve_game(
    #[wasm_bindgen(unchecked_param_type = "string")] spec: JsValue,
) -> Result<JsValue, JsValue> {
    let spec = game_spec_of(&spec)?;
    let s = crate::games::tasks::solve(&spec).map_err(js_err)?;
    let numbers = |v: Vec<u128>| v.into_iter().map(|n| n as f64).collect();
    to_js(&GameSolution {
        spec: spec.to_string(),
        value: s.value,
        nodes_per_depth: numbers(s.nodes_per_depth),
        no_saddle_per_depth: numbers(s.no_saddle_per_depth),
        states: s.states,
    })
}

/// What `exploitability` gives.
#[derive(Serialize, tsify::Tsify)]
#[serde(rename_all = "camelCase")]
pub(super) struct GameExploitability {
    /// Both players' best-response gains summed (OpenSpiel's `nash_conv`).
    nash_conv: f64,
    /// NashConv / 2.
    exploitability: f64,
}

/// NashConv and exploitability (NashConv / 2) of a strategy in a game, by exact best
/// response: `policy` is `"uniform"`, `"first"` (each player's first action) or
/// `"solved"` (the exact solution's). Bounded as `solveGame`.
#[wasm_bindgen(unchecked_return_type = "GameExploitability")]
pub fn exploitability(
    #[wasm_bindgen(unchecked_param_type = "string")] spec: JsValue,
    #[wasm_bindgen(unchecked_param_type = "\"uniform\" | \"first\" | \"solved\"")] policy: JsValue,
) -> Result<JsValue, JsValue> {
    use crate::games::exact::Baseline;
    let spec = game_spec_of(&spec)?;
    let name = string_of("policy", &policy)?;
    let baseline = Baseline::from_name(&name).ok_or_else(|| {
        fail_value(
            "policy",
            format!("{:?}", crate::error::excerpt(&name)),
            &format!("must be one of {}", Baseline::NAMES.join(", ")),
        )
    })?;
    let nc = crate::games::tasks::baseline_nash_conv(&spec, baseline).map_err(js_err)?;
    to_js(&GameExploitability {
        nash_conv: nc.nash_conv,
        exploitability: nc.exploitability(),
    })
}

/// A match of any game spec, played joint action by joint action, with the exact
/// solution at hand (solved once, on the first `value()` or `solution()`) and the
/// search to choose a player's move: the browser's Goofspiel mode.
#[wasm_bindgen]
pub struct GameMatch {
    inner: Box<dyn crate::games::session::GameSession>,
}

#[wasm_bindgen]
impl GameMatch {
    /// A match of `spec` (a game spec string) from the game's initial state.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "string")] spec: JsValue,
    ) -> Result<GameMatch, JsValue> {
        Ok(GameMatch {
            inner: crate::games::session::new_session(&game_spec_of(&spec)?),
        })
    }

    /// Where the match stands: `{ spec, turn, terminal, actions: [p1, p2] (each
    /// `{ index, name }`), position (Goofspiel: `{ game, pointCard, pointCardsLater,
    /// hands }`), tricks, points, result }`.
    #[wasm_bindgen(unchecked_return_type = "SessionState")]
    pub fn state(&self) -> Result<JsValue, JsValue> {
        to_js(&self.inner.state())
    }

    /// Plays player 1's action `a1` and player 2's `a2` (indices into
    /// `state().actions`) at once; returns the new state.
    #[wasm_bindgen(unchecked_return_type = "SessionState")]
    pub fn play(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] a1: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] a2: JsValue,
    ) -> Result<JsValue, JsValue> {
        let max = crate::engine::game::MAX_ACTIONS as u64 - 1;
        let a1 = integer_of("a1", &a1, 0, max)? as usize;
        let a2 = integer_of("a2", &a2, 0, max)? as usize;
        self.inner.play(a1, a2).map_err(js_err)?;
        self.state()
    }

    /// The exact value to player 1 of the current position (its return at the end).
    pub fn value(&mut self) -> Result<f64, JsValue> {
        self.inner.value().map_err(js_err)
    }

    /// The solved stage game of the current position: `{ value, row, col, matrix }`
    /// (both players' Nash mixed strategies by action index, and each joint action's
    /// successor value); `null` once the match is over.
    #[wasm_bindgen(unchecked_return_type = "StageView | null")]
    pub fn solution(&mut self) -> Result<JsValue, JsValue> {
        to_js(&self.inner.solution().map_err(js_err)?)
    }

    /// Searches the current position for `player` (1 or 2) with a search `tactic`
    /// string read as `dogfight game` reads it, over the games' defaults (random
    /// playouts to the end without discount, the mixed final move):
    /// `"smcts:policy=rm,iterations=5000"`; a time budget (`time-ms=`) reads
    /// `performance.now()`. Seeded by `seed`: `{ player, action, name, report }`, the
    /// report's action names those of the position. `heartbeat`, if given, is called
    /// at least every few hundred ms of the search (as in `runGames`).
    #[wasm_bindgen(unchecked_return_type = "SessionSearch")]
    pub fn search(
        &self,
        #[wasm_bindgen(unchecked_param_type = "1 | 2")] player: JsValue,
        #[wasm_bindgen(unchecked_param_type = "string")] tactic: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
        heartbeat: Option<HeartbeatArg>,
    ) -> Result<JsValue, JsValue> {
        let heartbeat = given(heartbeat);
        let player = player_of(&player)?;
        let config = within_page(game_search_config_of(&tactic)?);
        let seed = seed_arg(&seed)?;
        let _beat = Heartbeat::set("heartbeat", heartbeat)?;
        let r = self
            .inner
            .search(player, config, seed, &JsClock)
            .map_err(js_err)?;
        to_js(&r)
    }
}
