//! wasm-bindgen tests of the core under Node (`wasm-pack test --node`): the same
//! seeded engagements as natively, bit for bit, and the bindings' basics.
#![allow(clippy::needless_range_loop)] // index loops read like the maths
#![cfg(target_arch = "wasm32")]

use wasm_bindgen_test::*;

const FIXTURE: &str = include_str!("../fixtures/engagements.json");

#[wasm_bindgen_test]
fn wasm_engagements_match_the_native_fixture_bit_for_bit() {
    let saved: serde_json::Value = serde_json::from_str(FIXTURE).unwrap();
    let now = crate::common::fixture::fingerprint();
    assert_eq!(
        saved["rng"], now["rng"],
        "PRNG draws differ between native and wasm"
    );
    let (a, b) = (
        saved["games"].as_array().unwrap(),
        now["games"].as_array().unwrap(),
    );
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(b) {
        assert_eq!(x, y, "engagement differs between native and wasm");
    }
}

#[wasm_bindgen_test]
fn solve_matrix_game_binding() {
    use wasm_bindgen::JsValue;
    let m = serde_wasm_bindgen::to_value(&vec![
        vec![0.0, -1.0, 1.0],
        vec![1.0, 0.0, -1.0],
        vec![-1.0, 1.0, 0.0],
    ])
    .unwrap();
    let out = smcts_dogfight::wasm::solve_matrix_game(m).unwrap();
    let value = js_sys_get(&out, "value");
    assert!(value.abs() < 1e-12);
    // Bad input is an error, not a panic, and the instance keeps working.
    assert!(smcts_dogfight::wasm::solve_matrix_game(JsValue::from_str("nope")).is_err());
    let nan = serde_wasm_bindgen::to_value(&vec![vec![f64::NAN]]).unwrap();
    assert!(smcts_dogfight::wasm::solve_matrix_game(nan).is_err());
    let ok = serde_wasm_bindgen::to_value(&vec![vec![2.0]]).unwrap();
    assert_eq!(
        js_sys_get(
            &smcts_dogfight::wasm::solve_matrix_game(ok).unwrap(),
            "value"
        ),
        2.0
    );
}

fn js_sys_get(obj: &wasm_bindgen::JsValue, key: &str) -> f64 {
    #[derive(serde::Deserialize)]
    struct V {
        value: f64,
    }
    assert_eq!(key, "value");
    serde_wasm_bindgen::from_value::<V>(obj.clone())
        .unwrap()
        .value
}

/// Conversions between serde_json values and JS values, shared by the API tests.
mod conv {
    use serde_json::Value;
    use smcts_dogfight::wasm::EngagementConfigJs;
    use wasm_bindgen::{JsCast, JsValue};

    pub fn js(v: Value) -> JsValue {
        serde::Serialize::serialize(&v, &serde_wasm_bindgen::Serializer::json_compatible()).unwrap()
    }

    pub fn rs(v: JsValue) -> Value {
        serde_wasm_bindgen::from_value(v).unwrap()
    }

    pub fn cfg(v: Value) -> Option<EngagementConfigJs> {
        Some(js(v).unchecked_into())
    }

    pub fn err_text(e: JsValue) -> String {
        js_sys::Error::from(e).message().into()
    }
}

mod api {
    use super::conv::{cfg, err_text, js, rs};
    use serde_json::{Value, json};
    use smcts_dogfight::wasm::{Engagement, matrix_search, paper_presets};
    use wasm_bindgen::JsCast;
    use wasm_bindgen::JsValue;
    use wasm_bindgen_test::*;

    #[wasm_bindgen_test]
    fn engagement_steps_snapshots_and_resets() {
        let mut e = Engagement::new(None).unwrap();
        let s0 = rs(e.state().unwrap());
        assert_eq!(s0["outcome"], "ongoing");
        assert_eq!(s0["aircraft"].as_array().unwrap().len(), 2);
        assert_eq!(e.snapshot().length(), 9, "the initial state");
        let out = e
            .step(JsValue::from("left"), JsValue::from("hold"))
            .unwrap();
        let n = e.snapshot().length();
        assert!(n.is_multiple_of(9) && (9..=20 * 9).contains(&n), "{n}");
        let s1 = rs(e.state().unwrap());
        assert_eq!(s1["maneuvers"], 1);
        assert_eq!(s1["outcome"], out.as_str());
        e.reset();
        assert_eq!(rs(e.state().unwrap()), s0);
        // Given starts: red 3.3 m ahead, both hold: a draw after kGame maneuvers.
        let mut e = Engagement::new(cfg(json!({
            "start1": {"x": 0.0, "y": 0.0, "heading": 0.0},
            "start2": {"x": 3.3, "y": 0.0, "heading": 0.0},
            "kGame": 5
        })))
        .unwrap();
        for _ in 0..5 {
            e.step(JsValue::from("hold"), JsValue::from("hold"))
                .unwrap();
        }
        assert_eq!(e.outcome(), "draw");
        assert_eq!(
            e.step(JsValue::from("left"), JsValue::from("left"))
                .unwrap(),
            "draw",
            "a finished engagement does not move"
        );
        let x = e.snapshot();
        assert_eq!(x.length(), 0);
    }

    #[wasm_bindgen_test]
    fn the_move_list_rows_and_the_evaluation_follow_the_steps() {
        // Blue 3.6 m behind red (out of range yet), both heading north: blue leads.
        let mut e = Engagement::new(cfg(json!({
            "start1": {"x": 0.0, "y": 0.0, "heading": 0.0},
            "start2": {"x": 3.6, "y": 0.2, "heading": 0.0},
            "kGame": 3
        })))
        .unwrap();
        let v0 = e.evaluation();
        assert!(v0 > 0.5 && v0 <= 1.0, "{v0}");
        assert!(e.last_move().unwrap().is_null(), "no row before a maneuver");
        e.step(JsValue::from("right"), JsValue::from("left"))
            .unwrap();
        let row = rs(e.last_move().unwrap());
        assert_eq!(row["k"], 1);
        assert_eq!(row["maneuvers"], json!(["right", "left"]));
        assert_eq!(row["evaluation"].as_f64().unwrap(), e.evaluation());
        let change = row["change"].as_f64().unwrap();
        assert!((change - (e.evaluation() - v0)).abs() < 1e-15);
        assert!(row["marks"].is_array());
        e.reset();
        assert!(e.last_move().unwrap().is_null());
        assert_eq!(e.evaluation(), v0, "the start's evaluation again");
    }

    #[wasm_bindgen_test]
    fn every_bad_input_is_a_clear_error_and_the_instance_survives() {
        for (config, word) in [
            (json!({"aircraft1": {"speed": -1.0}}), "aircraft1.speed"),
            (
                json!({"aircraft2": {"rollRate": 1e9}}),
                "aircraft2.rollRate",
            ),
            (json!({"rules": {"winSet": {"dMax": 0.0}}}), "dMax"),
            (
                json!({"rules": {"check": "sometimes"}}),
                "rules.check: unknown variant",
            ),
            (json!({"seed": -3}), "seed"),
            (json!({"seed": 1.5}), "seed"),
            (json!({"kGame": 0}), "kGame"),
            (json!({"start1": {"x": 0.0}}), "both or neither"),
            (json!({"start1": {"x": 1e9}, "start2": {}}), "x"),
            (json!({"bogus": 1}), "bogus"),
            (json!({"aircraft1": {"speed": "fast"}}), "aircraft1.speed"),
            (json!(7), "config"),
        ] {
            let e = match Engagement::new(cfg(config.clone())) {
                Ok(_) => panic!("{config} accepted"),
                Err(e) => err_text(e),
            };
            assert!(e.contains(word), "{config}: {e}");
        }
        let mut e = Engagement::new(cfg(json!({"seed": 3}))).unwrap();
        assert!(
            err_text(
                e.step(JsValue::from("sideways"), JsValue::from("left"))
                    .unwrap_err()
            )
            .contains("a1")
        );
        assert!(
            err_text(
                e.step(JsValue::from("left"), JsValue::from("up"))
                    .unwrap_err()
            )
            .contains("a2")
        );
        assert!(
            err_text(
                e.decide(JsValue::from(3.0), JsValue::from_str("mg"), None)
                    .unwrap_err()
            )
            .contains("player")
        );
        assert!(
            err_text(
                e.decide(JsValue::from(1.5), JsValue::from_str("mg"), None)
                    .unwrap_err()
            )
            .contains("player")
        );
        assert!(
            err_text(
                e.decide(JsValue::from(1.0), JsValue::from_str("alphago"), None)
                    .unwrap_err()
            )
            .contains("tactic")
        );
        assert!(
            err_text(
                e.decide(
                    JsValue::from(1.0),
                    js(json!({"kind": "smcts-m", "iterations": -1})),
                    None
                )
                .unwrap_err()
            )
            .contains("iterations")
        );
        assert!(
            err_text(
                e.decide(JsValue::from(1.0), js(json!({"iterations": 5})), None)
                    .unwrap_err()
            )
            .contains("kind")
        );
        assert!(
            err_text(
                e.decide(
                    JsValue::from(1.0),
                    js(json!({"kind": "mg", "nodes": 5})),
                    None
                )
                .unwrap_err()
            )
            .contains("no options")
        );
        // Still works.
        assert_eq!(
            rs(
                e.decide(JsValue::from(2.0), JsValue::from_str("hold"), None)
                    .unwrap()
            )["action"],
            "hold"
        );
        e.step(JsValue::from("left"), JsValue::from("right"))
            .unwrap();
    }

    #[wasm_bindgen_test]
    fn decide_runs_every_tactic_and_reports_searches() {
        let mut e = Engagement::new(cfg(json!({"seed": 11}))).unwrap();
        for t in [
            "hold", "random", "greedy", "mg", "mg2", "smcts", "smcts-g", "smcts-m",
        ] {
            let d = rs(e
                .decide(JsValue::from(1.0), JsValue::from_str(t), None)
                .unwrap());
            assert!(
                ["left", "hold", "right"].contains(&d["action"].as_str().unwrap()),
                "{t}"
            );
            assert_eq!(d["report"].is_null(), !t.starts_with("smcts"), "{t}");
        }
        let d = rs(e
            .decide(
                JsValue::from(2.0),
                js(json!({"kind": "smcts-m", "policy": "rm", "iterations": 300, "final": "mixed"})),
                None,
            )
            .unwrap());
        assert_eq!(d["report"]["iterations"], 300);
        assert_eq!(d["report"]["policy"], "rm");
        let d = rs(e
            .decide(
                JsValue::from(1.0),
                js(json!({"kind": "smcts", "timeMs": 5})),
                None,
            )
            .unwrap());
        assert!(d["report"]["iterations"].as_u64().unwrap() >= 1);
        let p = rs(paper_presets().unwrap());
        assert_eq!(p["kGame"], 70);
        assert_eq!(p["smctsM"]["budget"]["nodes"], 9);
        let r = rs(matrix_search(
            js(json!([[0, -1, 1], [1, 0, -1], [-1, 1, 0]])),
            Some(
                js(json!({"iterations": 50000, "seed": 2}))
                    .unchecked_into::<smcts_dogfight::wasm::MatrixSearchOptionsArg>(),
            ),
        )
        .unwrap());
        assert!(r["exploitability"].as_f64().unwrap() < 0.05, "{r}");
        assert!(matrix_search(js(json!([[1, 2], [3]])), None).is_err());
    }

    #[wasm_bindgen_test]
    fn the_api_reproduces_the_native_fixture_bit_for_bit() {
        // Fixture game 0: MG vs greedy, seed 5, drawn start, substep checks. The
        // engagement's tactic streams are the runner's, so stepping it through the API
        // with decide() must give the native trajectory exactly.
        let saved: Value = serde_json::from_str(super::FIXTURE).unwrap();
        let g = &saved["games"][0];
        assert_eq!(
            (g["p1"].as_str(), g["p2"].as_str(), g["seed"].as_u64()),
            (Some("mg"), Some("greedy"), Some(5))
        );
        let mut e = Engagement::new(cfg(json!({"seed": 5}))).unwrap();
        let hex = |v: &Value| format!("{:016x}", v.as_f64().unwrap().to_bits());
        let states = g["states"].as_array().unwrap();
        for (k, want) in states.iter().enumerate() {
            let s = rs(e.state().unwrap());
            let got: Vec<String> = s["aircraft"]
                .as_array()
                .unwrap()
                .iter()
                .flat_map(|a| ["x", "y", "heading", "bank"].map(|f| hex(&a[f])))
                .collect();
            assert_eq!(got.join(" "), want.as_str().unwrap(), "state {k}");
            if k + 1 < states.len() {
                let a1 = rs(e
                    .decide(JsValue::from(1.0), JsValue::from_str("mg"), None)
                    .unwrap())["action"]
                    .as_str()
                    .unwrap()
                    .to_string();
                let a2 = rs(e
                    .decide(JsValue::from(2.0), JsValue::from_str("greedy"), None)
                    .unwrap())["action"]
                    .as_str()
                    .unwrap()
                    .to_string();
                e.step(JsValue::from(a1.as_str()), JsValue::from(a2.as_str()))
                    .unwrap();
            }
        }
        assert_eq!(e.outcome(), g["outcome"].as_str().unwrap());
    }
}

mod api_search_study {
    use super::conv::{cfg, js, rs};
    use serde_json::{Value, json};
    use smcts_dogfight::wasm::{Engagement, Search, run_games, summarize};
    use wasm_bindgen::JsValue;
    use wasm_bindgen_test::*;

    #[wasm_bindgen_test]
    fn anytime_search_in_chunks_and_merge() {
        let e = Engagement::new(cfg(json!({"seed": 4}))).unwrap();
        let tactic = || js(json!({"kind": "smcts-m", "iterations": 400}));
        let mut a = Search::new(&e, JsValue::from(1.0), tactic(), JsValue::from(1.0)).unwrap();
        let mut last = 0;
        loop {
            let p = rs(a.run(JsValue::from(64.0)).unwrap());
            let n = p["iterations"].as_u64().unwrap();
            assert!(n >= last && n <= 400);
            last = n;
            if p["done"].as_bool().unwrap() {
                break;
            }
        }
        assert_eq!(last, 400);
        assert!(["left", "hold", "right"].contains(&a.best().as_str()));
        let mut b = Search::new(&e, JsValue::from(1.0), tactic(), JsValue::from(2.0)).unwrap();
        rs(b.run(JsValue::from(1000.0)).unwrap());
        let merged = rs(a.merge(b.report().unwrap()).unwrap());
        assert_eq!(merged["iterations"], 800);
        let va: u64 = rs(a.report().unwrap())["players"][0]["visits"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap())
            .sum();
        let vm: u64 = merged["players"][0]["visits"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap())
            .sum();
        assert_eq!(vm, 2 * va);
        assert!(
            Search::new(
                &e,
                JsValue::from(1.0),
                JsValue::from_str("mg"),
                JsValue::from(0.0)
            )
            .is_err()
        );
        assert!(Search::new(&e, JsValue::from(0.0), tactic(), JsValue::from(0.0)).is_err());
        assert!(a.merge(js(json!({"nope": 1}))).is_err());
    }

    #[wasm_bindgen_test]
    fn run_games_in_slices_and_summarize() {
        let study = || js(json!({"case": "II", "games": 12, "seed": 3}));
        let whole = rs(run_games(study(), JsValue::from(0), JsValue::from(12), None).unwrap());
        let a = rs(run_games(study(), JsValue::from(0), JsValue::from(5), None).unwrap());
        let b = rs(run_games(study(), JsValue::from(5), JsValue::from(12), None).unwrap());
        let mut joined = a.as_array().unwrap().clone();
        joined.extend(b.as_array().unwrap().iter().cloned());
        assert_eq!(
            Value::Array(joined.clone()),
            whole,
            "slices give the same games"
        );
        let s = rs(summarize(js(Value::Array(joined))).unwrap());
        assert_eq!(s["games"], 12);
        let total = s["wins1"].as_u64().unwrap()
            + s["wins2"].as_u64().unwrap()
            + s["draws"].as_u64().unwrap();
        assert_eq!(total, 12);
        // The same study natively (inside this wasm run, through the core) agrees.
        let native = smcts_dogfight::study::run_range(
            &smcts_dogfight::study::Case::II.config(
                12,
                3,
                smcts_dogfight::rules::TerminalCheck::Substep,
            ),
            0,
            12,
        )
        .unwrap();
        assert_eq!(
            s["wins1"].as_u64().unwrap(),
            smcts_dogfight::study::summarize(&native).wins1
        );
        let custom = rs(run_games(
            js(json!({"p1": "smcts:iterations=20", "p2": "greedy", "games": 2, "kGame": 5})),
            JsValue::from(0),
            JsValue::from(2),
            None,
        )
        .unwrap());
        assert_eq!(custom.as_array().unwrap().len(), 2);
        for (bad, word) in [
            (json!({"case": "V", "games": 2}), "case"),
            (json!({"games": 0}), "games"),
            (json!({"case": "I", "p1": "mg", "games": 2}), "fixes both"),
            (json!({"p1": "alphago", "games": 2}), "p1"),
            (json!({"games": 2, "extra": true}), "extra"),
        ] {
            let e =
                run_games(js(bad.clone()), JsValue::from(0), JsValue::from(1), None).unwrap_err();
            let msg: String = js_sys::Error::from(e).message().into();
            assert!(msg.contains(word), "{bad}: {msg}");
        }
        assert!(run_games(study(), JsValue::from(5), JsValue::from(3), None).is_err());
        assert!(run_games(study(), JsValue::from(0), JsValue::from(13), None).is_err());
        assert!(summarize(js(json!([{"bad": 1}]))).is_err());
    }
}

/// The pieces the browser playground's workers use: seeded decisions, previews of
/// principal lines, merging reports from several workers, tree reuse.
mod api_playground {
    use super::conv::{cfg, err_text, js, rs};
    use serde_json::{Value, json};
    use smcts_dogfight::wasm::{
        Engagement, Search, check_tactic, choose_move, merge_reports, replay_game, run_games,
        snapshot_stride,
    };
    use wasm_bindgen::JsCast;
    use wasm_bindgen::JsValue;
    use wasm_bindgen_test::*;

    #[wasm_bindgen_test]
    fn snapshots_carry_the_bank_and_previews_fly_a_line_without_moving() {
        let stride = snapshot_stride() as usize;
        assert_eq!(stride, 9);
        let mut e = Engagement::new(cfg(json!({"seed": 2}))).unwrap();
        e.step(JsValue::from("left"), JsValue::from("right"))
            .unwrap();
        let x = e.snapshot().to_vec();
        assert_eq!(x.len(), 20 * stride);
        let last = &x[x.len() - stride..];
        let s = rs(e.state().unwrap());
        assert_eq!(last[0], s["time"].as_f64().unwrap());
        assert_eq!(last[4], s["aircraft"][0]["bank"].as_f64().unwrap());
        assert_eq!(last[8], s["aircraft"][1]["bank"].as_f64().unwrap());
        assert!(
            last[4] < 0.0 && last[8] > 0.0,
            "left banks negative: {last:?}"
        );
        let before = rs(e.state().unwrap());
        let p = e
            .preview(js(json!([[0, 2], [1, 1], [2, 0]])))
            .unwrap()
            .to_vec();
        assert_eq!(rs(e.state().unwrap()), before, "a preview does not move");
        assert_eq!(&p[..stride], last, "starts at the current state");
        assert!(
            p.len() <= (1 + 60) * stride,
            "at most the 3 maneuvers of the line"
        );
        assert!(p.len() >= 2 * stride && p.len().is_multiple_of(stride));
        // The preview's first maneuver is exactly what step() would fly.
        let mut f = Engagement::new(cfg(json!({"seed": 2}))).unwrap();
        f.step(JsValue::from("left"), JsValue::from("right"))
            .unwrap();
        f.step(JsValue::from("left"), JsValue::from("right"))
            .unwrap();
        let flown = f.snapshot().to_vec();
        assert_eq!(
            &p[stride..stride + flown.len().min(p.len() - stride)],
            &flown[..flown.len().min(p.len() - stride)]
        );
        assert!(err_text(e.preview(js(json!([[0, 3]]))).unwrap_err()).contains("line[0]"));
        assert!(e.preview(js(json!("LR"))).is_err());
    }

    #[wasm_bindgen_test]
    fn seeded_decisions_are_reproducible_and_differ_between_seeds() {
        let mut e = Engagement::new(cfg(json!({"seed": 9}))).unwrap();
        let pick = |e: &mut Engagement, seed: f64| {
            rs(e.decide(
                JsValue::from(1.0),
                JsValue::from_str("random"),
                Some(JsValue::from(seed).unchecked_into::<smcts_dogfight::wasm::NumberArg>()),
            )
            .unwrap())["action"]
                .as_str()
                .unwrap()
                .to_string()
        };
        let a: Vec<String> = (0..24).map(|k| pick(&mut e, k as f64)).collect();
        let b: Vec<String> = (0..24).map(|k| pick(&mut e, k as f64)).collect();
        assert_eq!(a, b, "same seed, same choice");
        let kinds: std::collections::BTreeSet<&String> = a.iter().collect();
        assert!(
            kinds.len() > 1,
            "different seeds give different draws: {a:?}"
        );
        assert!(
            err_text(
                e.decide(
                    JsValue::from(1.0),
                    JsValue::from_str("mg"),
                    Some(JsValue::from(-1.0).unchecked_into::<smcts_dogfight::wasm::NumberArg>())
                )
                .unwrap_err()
            )
            .contains("seed")
        );
    }

    #[wasm_bindgen_test]
    fn reports_of_several_workers_merge_and_give_a_move() {
        let e = Engagement::new(cfg(json!({"seed": 4}))).unwrap();
        let tactic = || js(json!({"kind": "smcts-m", "iterations": 300}));
        let mut reports = Vec::new();
        let mut first = None;
        for seed in 1..=3 {
            let mut s =
                Search::new(&e, JsValue::from(1.0), tactic(), JsValue::from(seed as f64)).unwrap();
            rs(s.run(JsValue::from(1000.0)).unwrap());
            reports.push(rs(s.report().unwrap()));
            if first.is_none() {
                first = Some(s);
            }
        }
        let merged = rs(merge_reports(js(Value::Array(reports.clone())), tactic()).unwrap());
        assert_eq!(merged["iterations"], 900);
        // Same as merging pairwise through a Search.
        let a = first.unwrap();
        let ab = rs(a.merge(js(reports[1].clone())).unwrap());
        let two = rs(merge_reports(js(json!([reports[0], reports[1]])), tactic()).unwrap());
        assert_eq!(ab["players"], two["players"]);
        let m = choose_move(
            js(merged.clone()),
            JsValue::from(1.0),
            tactic(),
            JsValue::from(5.0),
        )
        .unwrap();
        assert!(["left", "hold", "right"].contains(&m.as_str()));
        assert_eq!(
            m,
            choose_move(
                js(merged.clone()),
                JsValue::from(1.0),
                tactic(),
                JsValue::from(5.0)
            )
            .unwrap()
        );
        assert!(
            err_text(merge_reports(js(json!([])), tactic()).unwrap_err()).contains("at least one")
        );
        assert!(
            err_text(merge_reports(js(json!([merged])), JsValue::from_str("mg")).unwrap_err())
                .contains("SMCTS")
        );
    }

    #[wasm_bindgen_test]
    fn tactics_check_and_trees_are_reused() {
        assert_eq!(
            check_tactic(js(
                json!({"kind": "smcts-m", "policy": "rm", "iterations": 500})
            ))
            .unwrap(),
            check_tactic(JsValue::from_str("smcts-m:policy=rm,iterations=500")).unwrap()
        );
        assert!(
            err_text(check_tactic(JsValue::from_str("smcts:policy=thompson,c=1")).unwrap_err())
                .contains('c')
        );
        let e = Engagement::new(cfg(json!({"seed": 4}))).unwrap();
        let mut s = Search::new(
            &e,
            JsValue::from(1.0),
            js(json!({"kind": "smcts", "iterations": 2000})),
            JsValue::from(1.0),
        )
        .unwrap();
        rs(s.run(JsValue::from(5000.0)).unwrap());
        assert!(
            s.advance(JsValue::from("hold"), JsValue::from("hold"))
                .unwrap(),
            "a visited child is kept"
        );
        let r = rs(s.report().unwrap());
        assert!(
            r["iterations"] == 0,
            "the budget restarts: {}",
            r["iterations"]
        );
        s.reseed(JsValue::from(7.0)).unwrap();
        let p = rs(s.run(JsValue::from(5000.0)).unwrap());
        assert_eq!(p["iterations"], 2000);
        assert!(
            s.advance(JsValue::from("up"), JsValue::from("hold"))
                .is_err()
        );
    }

    #[wasm_bindgen_test]
    fn a_study_game_replays_exactly() {
        let study = || js(json!({"case": "II", "games": 4, "seed": 8}));
        let games = rs(run_games(study(), JsValue::from(0), JsValue::from(4), None).unwrap());
        for k in 0..4u32 {
            let r = replay_game(study(), JsValue::from(k), None).unwrap();
            let frames: Vec<f64> =
                js_sys::Float64Array::from(js_sys::Reflect::get(&r, &"frames".into()).unwrap())
                    .to_vec();
            js_sys::Reflect::delete_property(&r.clone().into(), &"frames".into()).unwrap();
            let r = rs(r);
            let g = &games[k as usize];
            assert_eq!(r["outcome"], g["outcome"], "game {k}");
            assert_eq!(r["initial"], g["initial"], "game {k}");
            assert_eq!(
                r["maneuvers"].as_array().unwrap().len() as u64,
                g["maneuvers"].as_u64().unwrap()
            );
            assert_eq!(frames.len() % 9, 0);
            assert_eq!(frames[0], 0.0);
            assert_eq!(frames[1], g["initial"][0]["x"].as_f64().unwrap());
            assert_eq!(frames[6], g["initial"][1]["y"].as_f64().unwrap());
            if let Some(t) = g["winTime"].as_f64() {
                assert_eq!(frames[frames.len() - 9], t, "the replay ends at the win");
            }
        }
        assert!(
            err_text(replay_game(study(), JsValue::from(4), None).unwrap_err())
                .contains("index = 4 is not allowed")
        );
    }

    #[wasm_bindgen_test]
    fn studies_take_a_win_set() {
        let base = json!({"p1": "mg", "p2": "mg", "games": 6, "seed": 1});
        let mut wide = base.clone();
        wide["winSet"] = json!({"dMax": 6.0, "bearingMax": 1.2});
        let a = rs(run_games(js(base), JsValue::from(0), JsValue::from(6), None).unwrap());
        let b = rs(run_games(js(wide), JsValue::from(0), JsValue::from(6), None).unwrap());
        assert_ne!(a, b, "a wider win set changes the games");
        // w weighs the terminal reward against the shaping term: it changes searches
        // whose playouts reach wins.
        let mut search = json!({"p1": "smcts-m", "p2": "mg", "games": 6, "seed": 1});
        let plain =
            rs(run_games(js(search.clone()), JsValue::from(0), JsValue::from(6), None).unwrap());
        search["shaping"] = json!({"weight": 0.0});
        let unshaped =
            rs(run_games(js(search.clone()), JsValue::from(0), JsValue::from(6), None).unwrap());
        assert_ne!(
            plain, unshaped,
            "the shaping weight reaches the study's tactics"
        );
        search["shaping"] = json!({"weight": 2.0});
        assert!(
            err_text(run_games(js(search), JsValue::from(0), JsValue::from(6), None).unwrap_err())
                .contains("weight")
        );
        let mut bad = json!({"p1": "mg", "games": 2});
        bad["winSet"] = json!({"dMax": -1.0});
        assert!(
            err_text(run_games(js(bad), JsValue::from(0), JsValue::from(2), None).unwrap_err())
                .contains("dMax")
        );
    }
}

/// Every accepted input fits in memory, every bad one is refused by name and
/// leaves the instance usable.
mod api_bounds {
    use super::conv::{err_text, js, rs};
    use serde_json::json;
    use smcts_dogfight::wasm::{
        Engagement, Search, choose_move, merge_reports, replay_game, run_games,
    };
    use wasm_bindgen::{JsCast, JsValue};
    use wasm_bindgen_test::*;

    /// The instance's linear memory, bytes (it only ever grows).
    fn memory_bytes() -> f64 {
        let m: js_sys::WebAssembly::Memory = wasm_bindgen::memory().unchecked_into();
        m.buffer()
            .unchecked_into::<js_sys::ArrayBuffer>()
            .byte_length() as f64
    }

    #[wasm_bindgen_test]
    fn a_search_stops_growing_at_its_memory_ceiling_and_says_so() {
        let mut e = Engagement::new(None).unwrap();
        let before = memory_bytes();
        // 60,000 iterations with a node per iteration would need ~27 MB; the ceiling
        // is 2 MiB (about 4,500 nodes).
        let tactic = js(json!({"kind": "smcts", "iterations": 60000, "horizon": 1, "memoryMb": 2}));
        let d = rs(e.decide(JsValue::from(1), tactic, None).unwrap());
        let report = &d["report"];
        assert_eq!(
            report["iterations"], 60000,
            "iterations go on at the ceiling"
        );
        assert_eq!(report["ceilingReached"], true, "{report}");
        let nodes = report["nodes"].as_u64().unwrap();
        // A node costs 400 to 460 bytes (its state, nine child ids, six marginals).
        assert!(
            nodes > 4000 && nodes * 400 < 2 << 20,
            "{nodes} nodes in 2 MiB"
        );
        let grown = memory_bytes() - before;
        assert!(grown <= 4.0 * 1048576.0, "memory grew {grown} bytes");
        // Below the ceiling the report says so too.
        let small = js(json!({"kind": "smcts", "iterations": 50, "horizon": 1}));
        let d = rs(e.decide(JsValue::from(1), small, None).unwrap());
        assert_eq!(d["report"]["ceilingReached"], false);
        // The engagement is not poisoned.
        assert_eq!(rs(e.state().unwrap())["outcome"], "ongoing");
        // The ceiling has limits of its own, named as typed.
        let huge = js(json!({"kind": "smcts", "memoryMb": 1_000_000}));
        let msg = err_text(e.decide(JsValue::from(1), huge, None).unwrap_err());
        assert!(msg.contains("memoryMb") && msg.contains("1024"), "{msg}");
        // A Search's progress says it as it runs.
        let t = js(json!({"kind": "smcts", "iterations": 20000, "horizon": 1, "memoryMb": 1}));
        let mut s = Search::new(&e, JsValue::from(1), t, JsValue::from(3)).unwrap();
        let p = rs(s.run(JsValue::from(20000)).unwrap());
        assert_eq!(p["ceilingReached"], true, "{p}");
    }

    #[wasm_bindgen_test]
    fn previews_and_replays_are_bounded() {
        let e = Engagement::new(None).unwrap();
        let long: Vec<[u32; 2]> = vec![[0, 2]; 1_000_000];
        let msg = err_text(e.preview(js(json!(long))).unwrap_err());
        assert!(msg.contains("line") && msg.contains("too long"), "{msg}");
        let ok: Vec<[u32; 2]> = vec![[1, 1]; 10_000];
        assert_eq!(
            e.preview(js(json!(ok))).unwrap().length(),
            (10_000 * 20 + 1) * 9
        );
        // A game of up to a million substeps is replayed thinned to 200,000 frames.
        let study = json!({"p1": "hold", "p2": "hold", "games": 1, "kGame": 1000,
                           "aircraft1": {"substeps": 1000, "dt": 0.001},
                           "aircraft2": {"substeps": 1000, "dt": 0.001}});
        let r = replay_game(js(study), JsValue::from(0), None).unwrap();
        let frames =
            js_sys::Float64Array::from(js_sys::Reflect::get(&r, &"frames".into()).unwrap());
        let stride = js_sys::Reflect::get(&r, &"frameStride".into())
            .unwrap()
            .as_f64()
            .unwrap();
        assert_eq!(stride, 5.0);
        assert!(frames.length() <= 200_001 * 9, "{}", frames.length());
        let v = frames.to_vec();
        assert_eq!(
            v[v.len() - 9],
            1000.0 * 1000.0 * 0.001,
            "the last frame is the end"
        );
        // runGames calls are bounded too.
        let many = js(json!({"case": "I", "games": 1_000_000}));
        let msg = err_text(
            run_games(many, JsValue::from(0), JsValue::from(1_000_000), None).unwrap_err(),
        );
        assert!(msg.contains("at most 100000"), "{msg}");
    }

    #[wasm_bindgen_test]
    fn integers_are_refused_by_name_not_coerced() {
        let study = || js(json!({"case": "I", "games": 4}));
        for (from, to, word) in [
            (
                JsValue::from(0),
                JsValue::from(2f64.powi(32) + 2.0),
                "to = 4294967298",
            ),
            (JsValue::from(0.5), JsValue::from(2), "from = 0.5"),
            (JsValue::from(-1), JsValue::from(2), "from = -1"),
            (
                JsValue::from("0"),
                JsValue::from(2),
                "from: must be a number (got string)",
            ),
            (
                JsValue::from(0),
                JsValue::UNDEFINED,
                "to: must be a number (got undefined)",
            ),
            (JsValue::from(3), JsValue::from(2), "to = 2"),
        ] {
            let msg = err_text(run_games(study(), from, to, None).unwrap_err());
            assert!(msg.contains(word), "{msg}");
        }
        let msg = err_text(replay_game(study(), JsValue::from(1.9), None).unwrap_err());
        assert!(msg.contains("index = 1.9"), "{msg}");
        let msg = err_text(
            replay_game(
                study(),
                JsValue::from(0),
                Some(JsValue::from(5).unchecked_into::<smcts_dogfight::wasm::HeartbeatArg>()),
            )
            .unwrap_err(),
        );
        assert!(msg.contains("heartbeat: must be a function"), "{msg}");
        // A heartbeat is called while a long call works.
        let count = std::rc::Rc::new(std::cell::Cell::new(0u32));
        let c = count.clone();
        let beat = wasm_bindgen::closure::Closure::<dyn FnMut()>::new(move || c.set(c.get() + 1));
        let slow = js(json!({"p1": "smcts-m:iterations=4000", "p2": "mg", "games": 1}));
        run_games(
            slow,
            JsValue::from(0),
            JsValue::from(1),
            Some(
                (beat.as_ref().clone()).unchecked_into::<smcts_dogfight::wasm::GamesHeartbeatArg>(),
            ),
        )
        .unwrap();
        assert!(count.get() >= 1, "beats: {}", count.get());
        // A long game of quick decisions beats between maneuvers too.
        count.set(0);
        let quick = js(json!({"p1": "mg3", "p2": "mg3", "games": 1, "kGame": 3000}));
        run_games(
            quick,
            JsValue::from(0),
            JsValue::from(1),
            Some(beat.as_ref().clone().unchecked_into()),
        )
        .unwrap();
        assert!(count.get() >= 2, "beats in an MG game: {}", count.get());
        // Each beat of a study says how far the game in play has flown: counts that
        // grow within the game, up to its length, so a page sees progress in a long game.
        let flown = std::rc::Rc::new(std::cell::RefCell::new(Vec::<f64>::new()));
        let f = flown.clone();
        let tell = wasm_bindgen::closure::Closure::<dyn FnMut(JsValue)>::new(move |k: JsValue| {
            f.borrow_mut().push(k.as_f64().unwrap_or(f64::NAN));
        });
        let quick = js(json!({"p1": "mg3", "p2": "mg3", "games": 1, "kGame": 3000}));
        let r = rs(run_games(
            quick,
            JsValue::from(0),
            JsValue::from(1),
            Some(tell.as_ref().clone().unchecked_into()),
        )
        .unwrap());
        let seen = flown.borrow().clone();
        let last = r[0]["maneuvers"].as_f64().unwrap();
        assert!(seen.len() >= 2, "beats: {seen:?}");
        assert!(
            seen.iter().all(|k| k.is_finite() && *k <= last),
            "{seen:?} (game of {last})"
        );
        assert!(seen.windows(2).all(|w| w[0] <= w[1]), "{seen:?}");
        assert!(seen.last().unwrap() > &0.0, "{seen:?}");
    }

    #[wasm_bindgen_test]
    fn a_case_study_is_set_beside_the_paper_and_a_custom_one_is_not() {
        use smcts_dogfight::wasm::{compare_paper, summarize};
        let results = run_games(
            js(json!({"case": "III", "games": 4})),
            JsValue::from(0),
            JsValue::from(4),
            None,
        )
        .unwrap();
        let summary = summarize(results.clone()).unwrap();
        let v = rs(compare_paper(
            js(json!({"case": "III", "games": 4})),
            summary.clone(),
            JsValue::NULL,
        )
        .unwrap());
        assert_eq!(v["case"], "III");
        assert!(v["verdict"] == "agrees" || v["verdict"] == "differs", "{v}");
        assert!(
            v["doc"].as_str().unwrap().starts_with("docs/results.md#"),
            "{v}"
        );
        for k in ["finding", "claim", "measured", "reason"] {
            assert!(!v[k].as_str().unwrap().is_empty(), "{k}: {v}");
        }
        // The same setup spelt out is the case; another tactic is a custom study.
        let spelt = rs(compare_paper(js(json!({"p1": "smcts-m", "p2": "mg", "aircraft2": {"rollRate": 22.5f64.to_radians()}, "games": 4})), summary.clone(), JsValue::UNDEFINED).unwrap());
        assert_eq!(spelt["case"], "III", "{spelt}");
        assert!(
            compare_paper(
                js(json!({"p1": "mg2", "p2": "mg", "games": 4})),
                summary.clone(),
                JsValue::NULL
            )
            .unwrap()
            .is_null()
        );
        // Case II set against Case I's summary names it.
        let with_i = rs(compare_paper(
            js(json!({"case": "II", "games": 4})),
            summary.clone(),
            summary.clone(),
        )
        .unwrap());
        assert!(
            with_i["measured"].as_str().unwrap().contains("Case I:"),
            "{with_i}"
        );
        let msg = err_text(
            compare_paper(
                js(json!({"case": "II", "games": 4})),
                js(json!({"games": "x"})),
                JsValue::NULL,
            )
            .unwrap_err(),
        );
        assert!(msg.contains("summary"), "{msg}");
    }

    #[wasm_bindgen_test]
    fn wrong_js_types_are_named_errors() {
        let mut e = Engagement::new(None).unwrap();
        for (a1, a2, word) in [
            (
                JsValue::from(5),
                JsValue::from("hold"),
                "a1: must be a string (got number)",
            ),
            (
                JsValue::UNDEFINED,
                JsValue::from("hold"),
                "a1: must be a string (got undefined)",
            ),
            (
                JsValue::from("left"),
                JsValue::NULL,
                "a2: must be a string (got null)",
            ),
            (JsValue::from("left"), JsValue::from("up"), "a2"),
        ] {
            let msg = err_text(e.step(a1, a2).unwrap_err());
            assert!(msg.contains(word), "{msg}");
        }
        let msg = err_text(
            e.decide(js_sys::BigInt::from(1).into(), JsValue::from("mg"), None)
                .unwrap_err(),
        );
        assert!(
            msg.contains("player: must be a number (got bigint)"),
            "{msg}"
        );
        let mut s = Search::new(
            &e,
            JsValue::from(1),
            JsValue::from("smcts-m"),
            JsValue::from(1),
        )
        .unwrap();
        let msg = err_text(
            s.advance(JsValue::from(1), JsValue::from("hold"))
                .unwrap_err(),
        );
        assert!(msg.contains("a1: must be a string"), "{msg}");
        let msg = err_text(s.reseed(JsValue::symbol(Some("x"))).unwrap_err());
        assert!(msg.contains("seed: must be a number (got symbol)"), "{msg}");
        // Still usable after all of that.
        assert_eq!(
            e.step(JsValue::from("left"), JsValue::from("hold"))
                .unwrap(),
            "ongoing"
        );
    }

    #[wasm_bindgen_test]
    fn malformed_reports_are_refused_like_any_input() {
        let e = Engagement::new(None).unwrap();
        let mut s = Search::new(
            &e,
            JsValue::from(1),
            JsValue::from("smcts-m"),
            JsValue::from(1),
        )
        .unwrap();
        s.run(JsValue::from(100)).unwrap();
        let good = rs(s.report().unwrap());
        let tactic = || JsValue::from("smcts-m");
        type Edit = Box<dyn Fn(&mut serde_json::Value)>;
        let broken: Vec<(&str, Edit)> = vec![
            (
                "stats.jointVisits",
                Box::new(|r| r["stats"]["jointVisits"] = json!([])),
            ),
            (
                "stats.jointValue",
                Box::new(|r| r["stats"]["jointValue"] = json!([[0, 0]])),
            ),
            (
                "stats.marginals[0]",
                Box::new(|r| r["stats"]["marginals"][0] = json!([])),
            ),
            (
                "stats.actions[1]",
                Box::new(|r| r["stats"]["actions"] = json!([3, 65])),
            ),
            (
                "players[0].actions",
                Box::new(|r| r["players"][0]["actions"] = json!(["left"])),
            ),
            (
                "stats.visits",
                Box::new(|r| r["stats"]["visits"] = json!(1e17)),
            ),
        ];
        for (word, edit) in broken {
            let mut r = good.clone();
            edit(&mut r);
            let msg = err_text(
                choose_move(js(r.clone()), JsValue::from(1), tactic(), JsValue::from(5))
                    .unwrap_err(),
            );
            assert!(msg.contains(word), "chooseMove: {word}: {msg}");
            let msg = err_text(merge_reports(js(json!([good.clone(), r])), tactic()).unwrap_err());
            assert!(
                msg.contains(word) && msg.contains("reports[1]"),
                "mergeReports: {word}: {msg}"
            );
        }
        let both = merge_reports(js(json!([good.clone(), good.clone()])), tactic()).unwrap();
        assert_eq!(
            rs(both)["iterations"],
            2 * good["iterations"].as_u64().unwrap()
        );
    }
}

/// One JS contract. Every key of every object the API returns is camelCase;
/// an outcome has one encoding; errors carry the JS spelling of their field.
mod api_contract {
    use super::conv::{js, rs};
    use serde_json::{Value, json};
    use smcts_dogfight::wasm::{
        Engagement, Search, check_tactic, is_dogfight_error, matrix_search, merge_reports,
        paper_presets, replay_game, run_games, solve_matrix_game, summarize,
    };
    use wasm_bindgen::{JsCast, JsValue};
    use wasm_bindgen_test::*;

    /// Every key below `v` that is not camelCase, with its path.
    fn bad_keys(v: &Value, at: &str, out: &mut Vec<String>) {
        match v {
            Value::Object(m) => {
                for (k, x) in m {
                    let camel = k
                        .chars()
                        .next()
                        .is_some_and(|c| c.is_ascii_lowercase() || c.is_ascii_digit())
                        && k.chars().all(|c| c.is_ascii_alphanumeric());
                    if !camel {
                        out.push(format!("{at}.{k}"));
                    }
                    bad_keys(x, &format!("{at}.{k}"), out);
                }
            }
            Value::Array(a) => {
                for (i, x) in a.iter().enumerate() {
                    bad_keys(x, &format!("{at}[{i}]"), out);
                }
            }
            _ => {}
        }
    }

    #[wasm_bindgen_test]
    fn every_key_of_every_result_is_camel_case() {
        let mut e = Engagement::new(None).unwrap();
        let mut results: Vec<(&str, Value)> = vec![("state", rs(e.state().unwrap()))];
        let d = rs(e
            .decide(
                JsValue::from(1),
                JsValue::from("smcts-m:iterations=200"),
                None,
            )
            .unwrap());
        results.push(("decide", d.clone()));
        results.push((
            "decide mg",
            rs(e.decide(JsValue::from(2), JsValue::from("mg"), None)
                .unwrap()),
        ));
        let mut s = Search::new(
            &e,
            JsValue::from(1),
            JsValue::from("smcts-m"),
            JsValue::from(3),
        )
        .unwrap();
        results.push(("run", rs(s.run(JsValue::from(50)).unwrap())));
        results.push(("report", rs(s.report().unwrap())));
        let r = d["report"].clone();
        results.push((
            "mergeReports",
            rs(merge_reports(js(json!([r, r])), JsValue::from("smcts-m")).unwrap()),
        ));
        let study = || js(json!({"case": "II", "games": 4, "seed": 2}));
        let games = run_games(study(), JsValue::from(0), JsValue::from(4), None).unwrap();
        results.push(("runGames", rs(games.clone())));
        results.push(("summarize", rs(summarize(games).unwrap())));
        let replay = replay_game(study(), JsValue::from(1), None).unwrap();
        js_sys::Reflect::delete_property(&replay.clone().into(), &"frames".into()).unwrap();
        results.push(("replayGame", rs(replay)));
        results.push((
            "matrixSearch",
            rs(matrix_search(js(json!([[0, -1], [1, 0]])), None).unwrap()),
        ));
        results.push((
            "solveMatrixGame",
            rs(solve_matrix_game(js(json!([[0, -1], [1, 0]]))).unwrap()),
        ));
        results.push(("paperPresets", rs(paper_presets().unwrap())));
        let described = rs(smcts_dogfight::wasm::describe().unwrap());
        assert_eq!(described["snapshotStride"], 9);
        assert_eq!(described["searchOptions"].as_array().unwrap().len(), 17);
        // The description states the wasm's own memory limit, which the core enforces.
        let memory = described["searchOptions"]
            .as_array()
            .unwrap()
            .iter()
            .find(|o| o["key"] == "memory-mb")
            .unwrap();
        assert_eq!(memory["range"]["max"], 1024.0);
        assert!(check_tactic(JsValue::from("smcts-m:memory-mb=1024")).is_ok());
        assert!(check_tactic(JsValue::from("smcts-m:memory-mb=1025")).is_err());
        results.push(("describe", described));
        let parsed =
            rs(smcts_dogfight::wasm::parse_tactic(JsValue::from("smcts-m:time-ms=5")).unwrap());
        assert_eq!(parsed["options"]["timeMs"], 5.0);
        results.push(("parseTactic", parsed));
        let mut bad = Vec::new();
        for (name, v) in &results {
            bad_keys(v, name, &mut bad);
        }
        assert!(bad.is_empty(), "keys that are not camelCase: {bad:?}");
        // One encoding of an outcome: the words step() and outcome() return.
        let outcomes: Vec<&str> = results[6]
            .1
            .as_array()
            .unwrap()
            .iter()
            .map(|g| g["outcome"].as_str().unwrap())
            .collect();
        assert!(
            outcomes
                .iter()
                .all(|o| ["win1", "win2", "draw"].contains(o)),
            "{outcomes:?}"
        );
        assert!(["win1", "win2", "draw"].contains(&results[8].1["outcome"].as_str().unwrap()));
        assert_eq!(check_tactic(JsValue::from("smcts-m")).unwrap(), "smcts-m");
    }

    #[wasm_bindgen_test]
    fn fresh_seeds_come_from_entropy_and_time_budgets_from_the_monotonic_clock() {
        let seeds: Vec<f64> = (0..8)
            .map(|_| smcts_dogfight::wasm::random_seed().unwrap())
            .collect();
        for s in &seeds {
            assert!(s.fract() == 0.0 && *s >= 0.0 && *s < 2f64.powi(53), "{s}");
        }
        let mut distinct = seeds.clone();
        distinct.dedup();
        assert!(distinct.len() > 1, "{seeds:?}");
        // A 30 ms time budget reads performance.now(): it runs and stops.
        let mut e = Engagement::new(None).unwrap();
        let d = rs(e
            .decide(JsValue::from(1), JsValue::from("smcts:time-ms=30"), None)
            .unwrap());
        assert!(d["report"]["iterations"].as_u64().unwrap() > 10, "{d}");
    }

    #[wasm_bindgen_test]
    fn errors_name_the_field_as_js_spells_it_and_the_rule() {
        let get = |e: &JsValue, k: &str| {
            js_sys::Reflect::get(e, &k.into())
                .unwrap()
                .as_string()
                .unwrap_or_default()
        };
        let cases = [
            (
                json!({"aircraft1": {"rollRate": -0.1}}),
                "aircraft1.rollRate",
                "[0, 10000]",
            ),
            (
                json!({"rules": {"winSet": {"dMax": 0.05}}}),
                "rules.winSet.dMax",
                "(0.1, 10000000]",
            ),
            (
                json!({"rules": {"check": "sometimes"}}),
                "rules.check",
                "unknown variant",
            ),
            (json!({"kGame": 0}), "kGame", "[1, 100000]"),
            (
                json!({"aircraft2": {"speed": 5e-324}}),
                "aircraft2.speed",
                "[0.001, 10000]",
            ),
        ];
        for (config, path, rule) in cases {
            let e = Engagement::new(Some(super::conv::cfg(config.clone()).unwrap()))
                .err()
                .unwrap();
            assert!(is_dogfight_error(e.clone()), "{config}");
            assert!(e.is_instance_of::<js_sys::Error>());
            assert_eq!(get(&e, "name"), "DogfightError");
            assert_eq!(get(&e, "path"), path, "{config}");
            assert!(
                get(&e, "rule").contains(rule),
                "{config}: {}",
                get(&e, "rule")
            );
            assert!(get(&e, "message").contains(path), "{}", get(&e, "message"));
        }
        // A tactic's option, as an object key and in a tactic string.
        let mut e = Engagement::new(None).unwrap();
        let err = e
            .decide(
                JsValue::from(1),
                js(json!({"kind": "smcts", "timeMs": -1})),
                None,
            )
            .unwrap_err();
        assert_eq!(get(&err, "path"), "timeMs");
        let err = e
            .decide(JsValue::from(1), JsValue::from("smcts:time-ms=-1"), None)
            .unwrap_err();
        assert_eq!(get(&err, "path"), "time-ms");
        // Arguments are named too.
        let err = e.step(JsValue::from(5), JsValue::from("hold")).unwrap_err();
        assert_eq!(get(&err, "path"), "a1");
        assert!(!is_dogfight_error(JsValue::from(js_sys::Error::new(
            "other"
        ))));
    }
}

/// The geometry and win conditions of a flown trajectory, as the page's readout and
/// outcome card show them.
mod api_explain {
    use super::conv::{cfg, js, rs};
    use serde_json::{Value, json};
    use smcts_dogfight::wasm::{Engagement, describe, explain_outcome, frame_geometry};
    use wasm_bindgen::JsValue;
    use wasm_bindgen_test::*;

    fn path_of(e: &JsValue) -> String {
        js_sys::Reflect::get(e, &"path".into())
            .unwrap()
            .as_string()
            .unwrap_or_default()
    }

    /// A whole game of `mg` against `hold` from `seed`: its frames and its state.
    fn game(seed: f64) -> (Vec<f64>, Value) {
        let mut e = Engagement::new(cfg(json!({"seed": seed}))).unwrap();
        let mut frames = e.snapshot().to_vec();
        while e.outcome() == "ongoing" {
            let a1 = rs(e
                .decide(JsValue::from(1), JsValue::from("mg"), None)
                .unwrap());
            e.step(
                JsValue::from(a1["action"].as_str().unwrap()),
                JsValue::from("hold"),
            )
            .unwrap();
            frames.extend(e.snapshot().to_vec());
        }
        (frames, rs(e.state().unwrap()))
    }

    #[wasm_bindgen_test]
    fn the_geometry_of_the_end_frame_is_the_state_and_a_win_holds_all_three() {
        let stride = rs(describe().unwrap())["geometryStride"].as_u64().unwrap() as usize;
        assert_eq!(stride, 8);
        let (frames, state) = (1..40)
            .map(|s| game(f64::from(s)))
            .find(|(_, s)| s["outcome"] == "win1")
            .expect("mg beats hold in some seed");
        let f = js_sys::Float64Array::from(&frames[..]);
        let g = frame_geometry(f.clone().into(), None).unwrap().to_vec();
        assert_eq!(g.len() / stride, frames.len() / 9);
        let end = &g[g.len() - stride..];
        let rel = &state["relative"];
        assert_eq!(end[0], state["time"].as_f64().unwrap());
        assert_eq!(end[1], rel[0]["range"].as_f64().unwrap());
        for (k, p) in [(2, 0), (4, 1)] {
            assert!((end[k] - rel[p]["bearing"].as_f64().unwrap()).abs() < 1e-12);
            assert!((end[k + 1] - rel[p]["angleOff"].as_f64().unwrap()).abs() < 1e-12);
        }
        assert_eq!(end[6..], [1.0, 0.0]);
        let e = rs(explain_outcome(f.into(), js(json!({"outcome": "win1"}))).unwrap());
        assert_eq!(e["winner"], 1);
        assert_eq!(e["time"], state["time"]);
        assert_eq!(e["maneuver"], state["maneuvers"]);
        let c = e["conditions"].as_array().unwrap();
        let keys: Vec<&str> = c.iter().map(|c| c["key"].as_str().unwrap()).collect();
        assert_eq!(keys, ["range", "bearing", "angleOff"]);
        assert!(c.iter().all(|c| c["holds"] == true), "{e}");
        assert_eq!(c[1]["unit"], "°");
        assert_eq!(c[0]["label"], "range d");
    }

    #[wasm_bindgen_test]
    fn a_draw_gives_each_player_a_closest_approach() {
        let mut e = Engagement::new(cfg(json!({"seed": 3, "kGame": 5}))).unwrap();
        let mut frames = e.snapshot().to_vec();
        while e.outcome() == "ongoing" {
            e.step(JsValue::from("hold"), JsValue::from("hold"))
                .unwrap();
            frames.extend(e.snapshot().to_vec());
        }
        assert_eq!(e.outcome(), "draw");
        let f = js_sys::Float64Array::from(&frames[..]);
        let x = rs(explain_outcome(f.into(), js(json!({"outcome": "draw", "kGame": 5}))).unwrap());
        assert_eq!(
            (x["kGame"].as_u64(), x["maneuver"].as_u64()),
            (Some(5), Some(5))
        );
        let closest = x["closest"].as_array().unwrap();
        assert_eq!(closest.len(), 2);
        for a in closest {
            assert!(a["held"].as_u64().unwrap() < 3);
            assert_eq!(a["conditions"].as_array().unwrap().len(), 3);
        }
    }

    #[wasm_bindgen_test]
    fn bad_arguments_name_their_path() {
        let ok = || js_sys::Float64Array::new_with_length(9);
        let cases: Vec<(Result<JsValue, JsValue>, &str)> = vec![
            (
                frame_geometry(JsValue::from(3), None).map(Into::into),
                "frames",
            ),
            (
                frame_geometry(js_sys::Float64Array::new_with_length(10).into(), None)
                    .map(Into::into),
                "frames",
            ),
            (
                frame_geometry(
                    ok().into(),
                    Some(wasm_bindgen::JsCast::unchecked_into(js(
                        json!({"dMax": -1}),
                    ))),
                )
                .map(Into::into),
                "winSet.dMax",
            ),
            (
                frame_geometry(
                    ok().into(),
                    Some(wasm_bindgen::JsCast::unchecked_into(js(json!({"dmax": 1})))),
                )
                .map(Into::into),
                "winSet",
            ),
            // A missing field is the object's (serde names the field in the rule).
            (explain_outcome(ok().into(), js(json!({}))), "options"),
            (
                explain_outcome(ok().into(), js(json!({"outcome": "won"}))),
                "outcome",
            ),
            (
                explain_outcome(ok().into(), js(json!({"outcome": "draw", "kGame": 0}))),
                "kGame",
            ),
            (
                explain_outcome(
                    ok().into(),
                    js(json!({"outcome": "draw", "aircraft": {"dt": 0}})),
                ),
                "aircraft.dt",
            ),
            (
                explain_outcome(
                    js_sys::Float64Array::new_with_length(0).into(),
                    js(json!({"outcome": "draw"})),
                ),
                "frames",
            ),
        ];
        for (k, (r, path)) in cases.into_iter().enumerate() {
            let e = r.expect_err(&format!("case {k} must fail"));
            assert!(
                path_of(&e).starts_with(path),
                "case {k}: {} vs {path}",
                path_of(&e)
            );
        }
        let mut nan = [0.0; 18];
        nan[12] = f64::NAN;
        let e = frame_geometry(js_sys::Float64Array::from(&nan[..]).into(), None).unwrap_err();
        assert_eq!(path_of(&e), "frames[12]");
    }
}

mod see_the_search {
    use super::conv::{cfg, err_text, js, rs};
    use serde_json::json;
    use smcts_dogfight::wasm::{Engagement, Search};
    use wasm_bindgen::{JsCast, JsValue};
    use wasm_bindgen_test::*;

    fn searched(iterations: f64) -> Search {
        // Seed 4: no one-move win (at seed 5 every root child is terminal).
        let e = Engagement::new(cfg(json!({"seed": 4}))).unwrap();
        let t = js(json!({"kind": "smcts", "iterations": 3000}));
        let mut s = Search::new(&e, JsValue::from(1), t, JsValue::from(2)).unwrap();
        s.run(JsValue::from(iterations)).unwrap();
        s
    }

    #[wasm_bindgen_test]
    fn tree_snapshot_binding() {
        let s = searched(2000.0);
        let snap = rs(s.tree_snapshot(None).unwrap());
        let nodes = snap["nodes"].as_array().unwrap();
        assert!(
            nodes.len() > 9,
            "a 2,000-iteration tree is deeper than the root's"
        );
        assert!(snap["maxDepth"].as_u64().unwrap() >= 2);
        assert_eq!(snap["rootVisits"], 2000);
        assert_eq!(nodes[0]["parent"], serde_json::Value::Null);
        assert_eq!(nodes[0]["visits"], 2000);
        for key in [
            "hiddenChildren",
            "hiddenVisits",
            "ended",
            "terminal",
            "a1",
            "a2",
        ] {
            assert!(nodes[1].get(key).is_some(), "{key}");
        }
        let few = rs(s
            .tree_snapshot(Some(js(json!({"maxNodes": 5})).unchecked_into()))
            .unwrap());
        assert_eq!(few["nodes"].as_array().unwrap().len(), 5);
        for (bad, path) in [
            (json!({"maxNodes": 0}), "maxNodes"),
            (json!({"maxNodes": 20001}), "maxNodes"),
            (json!({"maxNodes": 1.5}), "maxNodes"),
            (json!({"nope": 1}), ""),
        ] {
            let e = s
                .tree_snapshot(Some(js(bad.clone()).unchecked_into()))
                .unwrap_err();
            let p = js_sys::Reflect::get(&e, &"path".into()).unwrap();
            assert!(
                p.as_string().unwrap().contains(path),
                "{bad}: {}",
                err_text(e)
            );
        }
    }

    #[wasm_bindgen_test]
    fn node_detail_binding() {
        let s = searched(1000.0);
        let root = rs(s.node_detail(js(json!([]))).unwrap());
        let report = rs(s.report().unwrap());
        assert_eq!(root["stats"], report["stats"]);
        assert_eq!(root["matrix"], report["rootMatrix"]);
        let ucb = &root["players"][0][0];
        assert!(ucb["exploration"].as_f64().unwrap() > 0.0);
        let line = report["principalLine"].clone();
        let first = json!([line[0]]);
        let child = rs(s.node_detail(js(first)).unwrap());
        assert_eq!(child["depth"], 1);
        for (bad, path) in [
            (json!([[3, 0]]), "path[0]"),
            // Deeper than the tree: refused at the first step past its leaves.
            (json!(vec![[0, 0]; 13]), "path["),
            (json!([[0.5, 0]]), "path[0][0]"),
            (json!("root"), "path"),
        ] {
            let e = s.node_detail(js(bad.clone())).unwrap_err();
            let p = js_sys::Reflect::get(&e, &"path".into()).unwrap();
            assert!(
                p.as_string().unwrap().starts_with(path),
                "{bad}: {}",
                err_text(e)
            );
        }
    }

    #[wasm_bindgen_test]
    fn iterate_traced_binding() {
        let mut s = searched(200.0);
        let before = rs(s.report().unwrap())["stats"]["visits"].as_u64().unwrap();
        let t = rs(s.iterate_traced().unwrap());
        let after = rs(s.report().unwrap())["stats"]["visits"].as_u64().unwrap();
        assert_eq!(after, before + 1, "exactly one iteration");
        assert_eq!(t["iteration"], 201);
        for key in ["selection", "playout", "backup", "line"] {
            assert!(t.get(key).is_some(), "{key}");
        }
        let playout = &t["playout"];
        assert_eq!(playout["horizon"], 10);
        assert!(playout["value"][0].as_f64().unwrap() <= 1.0);
        assert!(t["backup"][0]["players"][0].get("meanBefore").is_some());
        // The line flies as a ghost track from the searched position.
        let e = Engagement::new(cfg(json!({"seed": 4}))).unwrap();
        let frames = e.preview(js(t["line"].clone())).unwrap();
        assert!(frames.length() > 9);
    }
}

/// The games' bindings: the solver's value of Goofspiel(4) is the match's value at its
/// start, a played card moves it to that successor's value, and bad arguments are
/// errors that leave the match usable.
#[wasm_bindgen_test]
fn game_bindings_solve_play_and_search() {
    use serde_json::Value;
    use smcts_dogfight::wasm::{GameMatch, exploitability, solve_game};
    use wasm_bindgen::JsValue;
    let rs = |v: JsValue| -> Value { serde_wasm_bindgen::from_value(v).unwrap() };
    let spec = || JsValue::from_str("goofspiel:cards=4,returns=pd");
    let solved = rs(solve_game(spec()).unwrap());
    assert_eq!(
        solved["spec"],
        "goofspiel:cards=4,order=descending,returns=pd"
    );
    assert_eq!(solved["nodesPerDepth"][0], 1.0);
    let mut m = GameMatch::new(spec()).unwrap();
    assert_eq!(m.value().unwrap(), solved["value"].as_f64().unwrap());
    let stage = rs(m.solution().unwrap());
    let child = stage["matrix"][3][0].as_f64().unwrap();
    let state = rs(m.play(JsValue::from(3), JsValue::from(0)).unwrap());
    assert_eq!(state["points"], serde_json::json!([4, 0]));
    assert_eq!(state["position"]["pointCard"], 3);
    assert_eq!(m.value().unwrap(), child);
    assert!(
        m.play(JsValue::from(3), JsValue::from(0)).is_err(),
        "3 cards left"
    );
    assert!(m.play(JsValue::from_str("0"), JsValue::from(0)).is_err());
    let r = rs(m
        .search(
            JsValue::from(2),
            JsValue::from_str("smcts:policy=rm,iterations=300"),
            JsValue::from(1),
            None,
        )
        .unwrap());
    assert_eq!(r["report"]["iterations"], 300);
    let names = r["report"]["players"][1]["actions"].as_array().unwrap();
    assert_eq!(names.len(), 3);
    assert_eq!(r["name"], names[r["action"].as_u64().unwrap() as usize]);
    let nc = rs(exploitability(spec(), JsValue::from_str("solved")).unwrap());
    assert!(nc["nashConv"].as_f64().unwrap().abs() < 1e-9);
    let uniform = rs(exploitability(spec(), JsValue::from_str("uniform")).unwrap());
    assert_eq!(
        uniform["exploitability"].as_f64().unwrap() * 2.0,
        uniform["nashConv"].as_f64().unwrap()
    );
    assert!(exploitability(spec(), JsValue::from_str("best")).is_err());
    assert!(solve_game(JsValue::from_str("goofspiel:cards=16")).is_err());
}
