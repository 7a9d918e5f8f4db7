//! The JSON decoders behind the WebAssembly bindings, natively: clear errors with field
//! paths, and no input (random JSON, random mutations of valid configurations) panics.
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use serde_json::{Value, json};
use smcts_dogfight::api;

fn leaf() -> impl Strategy<Value = Value> {
    prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        any::<i64>().prop_map(|x| json!(x)),
        any::<f64>()
            .prop_filter("JSON has no NaN", |x| x.is_finite())
            .prop_map(|x| json!(x)),
        prop_oneof![
            Just("mg"),
            Just("smcts-m"),
            Just("left"),
            Just("substep"),
            Just("II"),
            Just(""),
            Just("smcts:iterations=3"),
            Just("rm"),
            Just("nash")
        ]
        .prop_map(|s| json!(s)),
        "[a-zA-Z]{0,8}".prop_map(Value::String),
    ]
}

fn any_json() -> impl Strategy<Value = Value> {
    let keys = prop_oneof![
        Just("aircraft1"),
        Just("aircraft2"),
        Just("rules"),
        Just("winSet"),
        Just("dMax"),
        Just("check"),
        Just("shaping"),
        Just("start1"),
        Just("start2"),
        Just("seed"),
        Just("kGame"),
        Just("speed"),
        Just("rollRate"),
        Just("x"),
        Just("heading"),
        Just("kind"),
        Just("iterations"),
        Just("policy"),
        Just("games"),
        Just("case"),
        Just("p1"),
        Just("final"),
        Just("timeMs"),
        Just("bogus"),
    ];
    leaf().prop_recursive(4, 48, 6, move |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..5).prop_map(Value::Array),
            prop::collection::btree_map(keys.clone().prop_map(String::from), inner, 0..5)
                .prop_map(|m| Value::Object(m.into_iter().collect())),
        ]
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    /// Random JSON never panics any decoder; it either decodes or gives an error.
    #[test]
    fn random_json_never_panics(v in any_json(), w in any_json()) {
        let (a, b) = (v.to_string(), w.to_string());
        let _ = api::engagement(&a);
        let _ = api::tactic(&a);
        let _ = api::study(&a);
        let _ = api::matrix_search(&a, &b);
        let _ = api::decode::<Vec<smcts_dogfight::study::GameResult>>("results", &a);
        let _ = api::decode::<smcts_dogfight::search::SearchReport>("other", &a);
    }

    /// Mutating one field of a valid configuration: decodes (and then validates) or
    /// errors, never panics; errors are one line.
    #[test]
    fn mutated_configs_give_errors_not_panics(
        key in prop_oneof![Just("seed"), Just("kGame"), Just("aircraft1"), Just("rules"), Just("start1")],
        v in any_json(),
    ) {
        let mut cfg = json!({"seed": 1, "kGame": 10, "aircraft1": {"speed": 2.5}, "rules": {"check": "decision"}});
        cfg[key] = v;
        if let Err(e) = api::engagement(&cfg.to_string()) {
            prop_assert!(!e.to_string().contains('\n'));
        }
    }
}

#[test]
fn errors_name_the_path_and_the_rule() {
    let cases = [
        (
            json!({"rules": {"check": "sometimes"}}),
            "config.rules.check: unknown variant",
        ),
        (
            json!({"aircraft2": {"speed": "fast"}}),
            "config.aircraft2.speed: invalid type",
        ),
        (
            json!({"rules": {"winSet": {"dMax": null}}}),
            "config.rules.winSet.dMax",
        ),
        (json!({"bogus": 1}), "unknown field `bogus`"),
        (
            json!({"aircraft1": {"rollRate": -1.0}}),
            "aircraft1.roll_rate = -1 is not allowed",
        ),
        (json!({"seed": 2.5}), "seed = 2.5 is not allowed"),
        (json!({"kGame": 0}), "kGame"),
        (json!({"start1": {"x": 0.0}}), "give both or neither"),
        (
            json!({"start1": {"x": 0.0, "y": 1.0}, "start2": {"bank": 2.0}}),
            "aircraft2.state.bank",
        ),
    ];
    for (cfg, want) in cases {
        let e = api::engagement(&cfg.to_string()).unwrap_err().to_string();
        assert!(e.contains(want), "{cfg}: {e}");
    }
    // null and {} are the paper's engagement.
    let a = api::engagement("null").unwrap();
    let b = api::engagement("{}").unwrap();
    assert_eq!(a.initial, b.initial);
    assert_eq!(a.k_game, 70);
    // Tactics: names, option objects, bad options.
    let t = api::tactic(
        &json!({"kind": "smcts-m", "iterations": 500, "policy": "rm", "timeMs": 20}).to_string(),
    )
    .unwrap();
    assert!(
        t.name().contains("iterations=500") && t.name().contains("time-ms=20"),
        "{}",
        t.name()
    );
    assert_eq!(
        api::tactic("\"mg2\"").unwrap(),
        smcts_dogfight::Tactic::MgK(2)
    );
    for (bad, want) in [
        (json!({"iterations": 3}), "string `kind`"),
        (json!({"kind": "smcts", "c1": 2}), "does not apply"),
        (json!({"kind": "mg", "nodes": 2}), "no options"),
        (json!("alphago"), "alphago"),
        (json!(5), "tactic"),
    ] {
        let e = api::tactic(&bad.to_string()).unwrap_err().to_string();
        assert!(e.contains(want), "{bad}: {e}");
    }
    // Studies and matrix searches.
    let s = api::study(&json!({"case": "III", "games": 10, "seed": 4}).to_string()).unwrap();
    assert_eq!((s.games, s.seed), (10, 4));
    assert!(
        api::study(&json!({"games": 10, "p1": "smcts-m:iterations=0"}).to_string())
            .unwrap_err()
            .to_string()
            .contains("p1")
    );
    let (rows, cfg, seed) = api::matrix_search("[[1,2],[3,4]]", "null").unwrap();
    assert_eq!(
        (rows.len(), cfg.budget.iterations, seed),
        (2, Some(100_000), 0)
    );
    assert!(api::matrix_search("[[1,2],[3,4]]", &json!({"iterations": -1}).to_string()).is_err());
    assert!(api::matrix_search("[[1,2],[3,4]]", &json!({"policy": "nope"}).to_string()).is_err());
    // UCB1's c and tie window, as the CLI's --explore and --ties.
    let opts = json!({"policy": "ucb1", "explore": 0.3, "ties": 0.01}).to_string();
    let (_, cfg, _) = api::matrix_search("[[1,2],[3,4]]", &opts).unwrap();
    assert_eq!(
        cfg.policy,
        smcts_dogfight::search::SelectionPolicy::Ucb1 { c: 0.3, ties: 0.01 }
    );
    for (opts, words) in [
        (
            json!({"policy": "rm", "ties": 0.01}),
            "ties is not allowed: does not apply to policy rm",
        ),
        // Set by the option table's rows: a value out of range is named as the
        // options give it (as a tactic's are), not by the configuration's field
        // (`policy.ties`, UCB1's `policy.c` for `explore`).
        (
            json!({"policy": "ucb1", "ties": 2}),
            "ties = 2 is not allowed",
        ),
        (
            json!({"policy": "ucb1", "explore": -1}),
            "explore = -1 is not allowed",
        ),
        (
            json!({"policy": "rm", "explore": 2}),
            "explore = 2 is not allowed",
        ),
        (
            json!({"policy": "thompson", "explore": 0.1}),
            "explore is not allowed: does not apply to policy thompson",
        ),
        (json!({"policy": "ucb1", "ties": "x"}), "options.ties"),
    ] {
        let e = api::matrix_search("[[1,2],[3,4]]", &opts.to_string()).unwrap_err();
        assert!(e.to_string().contains(words), "{opts}: {e}");
        assert!(!e.to_string().contains("policy."), "{opts}: {e}");
    }
}

#[test]
fn a_number_given_as_null_is_named_as_such_without_json_positions() {
    // A JS NaN or Infinity reaches the core as JSON null (JSON has neither): the
    // refusal says what was wrong in the caller's words, not serde's "invalid type:
    // null, expected f64 at line 1 column 9" of a text the caller never wrote.
    let e = api::decode::<Vec<Vec<f64>>>("matrix", "[[1,null],[0,1]]")
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("matrix[0][1]: "), "{e}");
    assert!(e.contains("finite number"), "{e}");
    assert!(e.contains("NaN"), "{e}");
    assert!(!e.contains("line 1"), "{e}");
    // Other refusals lose the position too, and keep serde's words.
    let e = api::decode::<Vec<f64>>("weights", "[1,\"a\"]")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("invalid type: string \"a\", expected f64"),
        "{e}"
    );
    assert!(!e.contains("line 1"), "{e}");
}
