//! Studies: many games played (`runGames`), one replayed, their summary and CSV.

use super::*;

/// A study from JS, its search tactics within this instance's tree ceiling.
pub(super) fn study_of(v: JsValue) -> Result<crate::play::study::StudyConfig, JsValue> {
    let mut cfg = decode::study(&json_of("study", &v)?).map_err(js_err)?;
    cfg.tactics = cfg.tactics.map(within_tree_ceiling);
    Ok(cfg)
}

/// Most games one `runGames` call plays: its results stay a few MB.
pub const MAX_GAMES_PER_CALL: u32 = 100_000;

/// Plays games `[from, to)` of a study (a worker's slice) and returns their results.
/// `study`: `{ case?: "I" | "II" | "III" | "IV", p1?, p2?, aircraft1?, aircraft2?,
/// winSet?, shaping?, check?, initialConditions?, kGame?, games, seed? }`; at most
/// [`MAX_GAMES_PER_CALL`] games a call. `heartbeat`, if given, is called at least every
/// few hundred ms of work (between search chunks, maneuvers and games) so that a
/// watchdog can tell a long game from a hung one, with the joint maneuvers the game in
/// play has flown so far (progress within a long game). Results do not depend on how a
/// study is sliced: game seeds derive from (seed, game index).
#[wasm_bindgen(js_name = runGames, unchecked_return_type = "GameResult[]")]
pub fn run_games(
    #[wasm_bindgen(unchecked_param_type = "StudyConfig")] study: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] from: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] to: JsValue,
    heartbeat: Option<GamesHeartbeatArg>,
) -> Result<JsValue, JsValue> {
    let heartbeat = given(heartbeat);
    let cfg = study_of(study)?;
    let games = u64::from(cfg.games);
    let from = integer_of("from", &from, 0, games)? as u32;
    let to = integer_of("to", &to, u64::from(from), games)? as u32;
    if to - from > MAX_GAMES_PER_CALL {
        return Err(fail_value(
            "to - from",
            to - from,
            &format!("at most {MAX_GAMES_PER_CALL} games a call"),
        ));
    }
    let _beat = Heartbeat::set("heartbeat", heartbeat)?;
    let game = cfg.validate().map_err(js_err)?;
    let results: Result<Vec<_>, _> = (from..to)
        .map(|g| {
            FLOWN.set(Some(0));
            beat();
            crate::play::study::play_game_observed(
                &cfg,
                &game,
                g,
                &|| Box::new(JsClock),
                &mut |k| {
                    FLOWN.set(Some(k));
                    beat();
                },
            )
        })
        .collect();
    to_js(&results.map_err(js_err)?)
}

/// The full trajectory of game `index` of a study, for replaying it: `{ frames,
/// frameStride, maneuvers, outcome, winTime, initial }` where `frames` is a
/// `Float64Array` laid out as `Engagement.snapshot()` (from the initial state to the
/// end) and `maneuvers` the joint maneuvers flown. Every substep is a frame
/// (`frameStride` 1) unless the game could fly more than 200,000 substeps; then every
/// `frameStride`-th substep and the last one. Bit-identical to the game `runGames`
/// played. `heartbeat` as in `runGames`.
#[wasm_bindgen(js_name = replayGame, unchecked_return_type = "GameReplay")]
pub fn replay_game(
    #[wasm_bindgen(unchecked_param_type = "StudyConfig")] study: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] index: JsValue,
    heartbeat: Option<HeartbeatArg>,
) -> Result<JsValue, JsValue> {
    let heartbeat = given(heartbeat);
    let cfg = study_of(study)?;
    let index = integer_of("index", &index, 0, u64::from(cfg.games) - 1)? as u32;
    let _beat = Heartbeat::set("heartbeat", heartbeat)?;
    let rec =
        crate::play::study::replay_frames(&cfg, index, &|| Box::new(JsClock)).map_err(js_err)?;
    /// A replay without its frames (added as a `Float64Array`).
    #[derive(Serialize, tsify::Tsify)]
    #[serde(rename_all = "camelCase")]
    struct GameReplayData<'a> {
        #[tsify(type = "[Maneuver, Maneuver][]")]
        maneuvers: Vec<[&'static str; 2]>,
        #[tsify(type = "FinalOutcome")]
        outcome: crate::play::runner::Outcome,
        win_time: Option<f64>,
        initial: [AircraftState; 2],
        frame_stride: u32,
        /// The evaluation of the initial state.
        start_evaluation: f64,
        /// The move list, one row per maneuver.
        moves: &'a [crate::play::evaluation::MoveRow],
    }
    let out = to_js(&GameReplayData {
        maneuvers: rec
            .maneuvers
            .iter()
            .map(|[a, b]| [a.name(), b.name()])
            .collect(),
        outcome: rec.outcome,
        win_time: rec.win_time,
        initial: rec.initial.aircraft,
        frame_stride: rec.stride,
        start_evaluation: rec.start_evaluation,
        moves: &rec.moves,
    })?;
    let dt = cfg.aircraft[0].dt;
    let mut flat = Vec::with_capacity(rec.frames.len() * SNAPSHOT_STRIDE);
    for (tick, s) in &rec.frames {
        flat.push(f64::from(*tick) * dt);
        for a in s {
            flat.extend_from_slice(&[a.x, a.y, a.heading, a.bank]);
        }
    }
    js_sys::Reflect::set(
        &out,
        &"frames".into(),
        &js_sys::Float64Array::from(&flat[..]),
    )
    .map_err(|_| js_sys::Error::new("replay: cannot build the result"))?;
    Ok(out)
}

/// Game results (the concatenated outputs of `runGames`) as CSV: one row per game with
/// the initial states, the same file `dogfight study --csv` writes.
#[wasm_bindgen(js_name = studyCsv)]
pub fn study_csv(
    #[wasm_bindgen(unchecked_param_type = "GameResult[]")] results: JsValue,
) -> Result<String, JsValue> {
    let r: Vec<crate::play::study::GameResult> = from_js("results", results)?;
    Ok(crate::play::study::to_csv(&r))
}

/// Counts, shares with Wilson 95% intervals and mean times to win of game results (the
/// concatenated outputs of `runGames`).
#[wasm_bindgen(unchecked_return_type = "Summary")]
pub fn summarize(
    #[wasm_bindgen(unchecked_param_type = "GameResult[]")] results: JsValue,
) -> Result<JsValue, JsValue> {
    let r: Vec<crate::play::study::GameResult> = from_js("results", results)?;
    to_js(&crate::play::study::summarize(&r))
}

/// The core's verdict on a whole study, playing nothing: returns its number of games,
/// or throws what `runGames` would throw for it (lets a page check a study before
/// handing its slices to workers).
#[wasm_bindgen(js_name = checkStudy)]
pub fn check_study(
    #[wasm_bindgen(unchecked_param_type = "StudyConfig")] study: JsValue,
) -> Result<u32, JsValue> {
    let cfg = study_of(study)?;
    cfg.validate().map_err(js_err)?;
    Ok(cfg.games)
}

/// What the paper reports of the case a study plays, beside the study's summary: `{
/// case, finding, claim, measured, verdict: "agrees" | "differs", reason, doc }`
/// (`doc`: where docs/results.md explains it, from the repository's root, its base in
/// `describe().docsBase`), or `null` for a study that is not one of the paper's cases.
/// `caseI`, Case I's summary of the same run, is what Cases II and IV are set against;
/// without it, the half that bounds Case I's shares.
#[wasm_bindgen(js_name = comparePaper, unchecked_return_type = "PaperComparison | null")]
pub fn compare_paper(
    #[wasm_bindgen(unchecked_param_type = "StudyConfig")] study: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Summary")] summary: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Summary | null | undefined")] case_i: JsValue,
) -> Result<JsValue, JsValue> {
    let cfg = decode::study(&json_of("study", &study)?).map_err(js_err)?;
    let summary: crate::play::study::Summary = from_js("summary", summary)?;
    let case_i: Option<crate::play::study::Summary> = if case_i.is_undefined() || case_i.is_null() {
        None
    } else {
        Some(from_js("caseI", case_i)?)
    };
    match crate::play::study::Case::of(&cfg) {
        Some(c) => to_js(&c.compare(cfg.rules.check, &summary, case_i.as_ref())),
        None => Ok(JsValue::NULL),
    }
}
