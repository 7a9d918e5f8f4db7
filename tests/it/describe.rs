//! The description JavaScript reads (`describe()`) states exactly what validation
//! checks: every range's ends are accepted and the numbers just outside refused, every
//! choice and alias is read, every default is what the core uses.
#![cfg(not(target_arch = "wasm32"))]

use serde_json::json;
use smcts_dogfight::aircraft::{AircraftParams, AircraftState};
use smcts_dogfight::boundary::describe::{FieldInfo, describe, js_key, parse_tactic, typescript};
use smcts_dogfight::error::Range;
use smcts_dogfight::rules::{Rules, Shaping, WinSet};
use smcts_dogfight::runner::InitialConditions;
use smcts_dogfight::search::SearchConfig;
use smcts_dogfight::search::options::{self, OPTIONS, OptionKind, OptionSpec};
use smcts_dogfight::{Dogfight, Tactic};

/// The ends of a range and the numbers just outside it.
fn probes(r: &Range) -> (Vec<f64>, Vec<f64>) {
    let step = |x: f64, up: bool| {
        if r.integer {
            if up { x + 1.0 } else { x - 1.0 }
        } else if up {
            x.next_up()
        } else {
            x.next_down()
        }
    };
    let mut inside = Vec::new();
    let mut outside = vec![step(r.min, false), step(r.max, true)];
    if r.min_open {
        inside.push(step(r.min, true));
        outside.push(r.min);
    } else {
        inside.push(r.min);
    }
    if r.max_open {
        inside.push(step(r.max, false));
        outside.push(r.max);
    } else {
        inside.push(r.max);
    }
    // Subnormal ends are refused by every range; keep the probes meaningful.
    inside.retain(|x| !x.is_subnormal());
    (inside, outside)
}

/// The option's value text for a tactic string.
fn text(x: f64, integer: bool) -> String {
    if integer {
        format!("{}", x as i64)
    } else {
        format!("{x:e}")
    }
}

#[test]
fn every_search_option_range_is_what_the_parser_checks() {
    let d = describe();
    let keys: Vec<&str> = d.search_options.iter().map(|o| o.key).collect();
    assert_eq!(keys.len(), 17, "{keys:?}");
    for o in &d.search_options {
        let Some(r) = o.range else { continue };
        // Put the option where it applies (its policy, playout or final move).
        let mut prefix = String::from("smcts-m:");
        for (dep, values) in &o.when {
            prefix.push_str(&format!("{dep}={},", values[0]));
        }
        let (inside, outside) = probes(&r);
        for x in inside {
            let s = format!("{prefix}{}={}", o.key, text(x, r.integer));
            assert!(
                s.parse::<Tactic>().is_ok(),
                "{s} refused, but the description allows it"
            );
        }
        for x in outside {
            if r.integer && x < 0.0 {
                continue; // not even an integer option's syntax
            }
            let s = format!("{prefix}{}={}", o.key, text(x, r.integer));
            assert!(
                s.parse::<Tactic>().is_err(),
                "{s} accepted, but the description refuses it"
            );
        }
    }
}

#[test]
fn every_choice_and_alias_is_read_and_every_default_is_the_cores() {
    let d = describe();
    for o in d.search_options.iter().filter(|o| o.kind == "choice") {
        for c in &o.choices {
            for name in std::iter::once(&c.value).chain(c.aliases.iter()) {
                let s = format!("smcts-m:{}={name}", o.key);
                let t: Tactic = s.parse().unwrap_or_else(|e| panic!("{s}: {e}"));
                assert_eq!(parse_tactic(&t).options[&o.js_key], c.value, "{s}");
            }
        }
        for alias in o.aliases {
            let s = format!("smcts-m:{alias}={}", o.choices[0].value);
            assert!(s.parse::<Tactic>().is_ok(), "{s}");
        }
    }
    // Defaults: the paper's SMCTS-M (under the first value of what the option needs),
    // read back through the parsed form.
    for o in &d.search_options {
        let context = o
            .when
            .iter()
            .next()
            .map(|(dep, values)| format!(":{dep}={}", values[0]))
            .unwrap_or_default();
        let t: Tactic = format!("smcts-m{context}").parse().unwrap();
        let preset = &parse_tactic(&t).options[&o.js_key];
        if o.key == "nodes" {
            // Not an option's default: the paper's M_tree = 9 holds while no budget is set.
            assert_eq!(*preset, 9);
            assert!(o.default.is_null());
            continue;
        }
        assert_eq!(*preset, o.default, "default of {}", o.key);
        for d in &o.defaults {
            let t: Tactic = format!("smcts-m:{}={}", d.option, d.value).parse().unwrap();
            assert_eq!(
                parse_tactic(&t).options[&o.js_key],
                d.default,
                "{} under {}={}",
                o.key,
                d.option,
                d.value
            );
        }
    }
    assert_eq!(d.presets.smcts_m, SearchConfig::PAPER_M);
    // Every tactic named parses, and search tactics name their playout.
    for t in &d.tactics {
        let parsed: Tactic = t.name.parse().unwrap();
        assert_eq!(parsed.is_search(), t.search, "{}", t.name);
    }
}

fn check_fields(fields: &[FieldInfo], accepts: impl Fn(&str, f64) -> bool) {
    for f in fields {
        let (inside, outside) = probes(&f.range);
        for x in inside {
            assert!(
                accepts(f.key, x),
                "{} = {x} refused, but the description allows it",
                f.key
            );
        }
        for x in outside {
            assert!(
                !accepts(f.key, x),
                "{} = {x} accepted, but the description refuses it",
                f.key
            );
        }
        assert!(accepts(f.key, f.default), "the default of {}", f.key);
    }
}

#[test]
fn every_field_range_is_what_validation_checks() {
    let d = describe();
    check_fields(&d.aircraft, |k, x| {
        let mut p = AircraftParams::PAPER;
        match k {
            "speed" => p.speed = x,
            "rollRate" => p.roll_rate = x,
            "bankMax" => p.bank_max = x,
            "dt" => p.dt = x,
            "substeps" => {
                if x < 0.0 || x > f64::from(u32::MAX) {
                    return false;
                }
                p.substeps = x as u32
            }
            _ => panic!("{k}"),
        }
        p.validate().is_ok()
    });
    check_fields(&d.win_set, |k, x| {
        let mut w = WinSet {
            d_min: 0.0,
            ..WinSet::PAPER
        };
        match k {
            "dMin" => w.d_min = x,
            "dMax" => w.d_max = x,
            // One limit at a time, the other small so that the sum stays within pi.
            "bearingMax" => (w.bearing_max, w.angle_off_max) = (x, 1e-300),
            "angleOffMax" => (w.angle_off_max, w.bearing_max) = (x, 1e-300),
            _ => panic!("{k}"),
        }
        if k == "dMin" {
            w.d_max = 1.0e7;
        }
        if k == "dMin" && x >= 1.0e7 {
            return x <= 1.0e7 && w.validate().is_err() && x == 1.0e7; // d_max must exceed it
        }
        w.validate().is_ok()
    });
    check_fields(&d.shaping, |k, x| {
        let mut s = Shaping::PAPER;
        match k {
            "weight" => s.weight = x,
            "dNom" => s.d_nom = x,
            "rD" => s.r_d = x,
            _ => panic!("{k}"),
        }
        s.validate().is_ok()
    });
    check_fields(&d.initial_conditions, |k, x| {
        let mut i = InitialConditions::DEFAULT;
        match k {
            "halfWidth" => i.half_width = x,
            "bank" => i.bank = x,
            _ => panic!("{k}"),
        }
        i.validate().is_ok()
    });
    let p = AircraftParams::PAPER;
    check_fields(&d.start, |k, x| {
        let mut s = AircraftState::new(0.0, 0.0, 0.0, 0.0, &p);
        match k {
            "x" => s.x = x,
            "y" => s.y = x,
            "heading" => s.heading = x,
            "bank" => s.bank = x,
            _ => panic!("{k}"),
        }
        s.validate(&p).is_ok()
    });
    let game = Dogfight::new([p; 2], Rules::PAPER);
    assert!(game.is_ok());
    assert_eq!(d.snapshot_stride, 9);
    assert_eq!(d.cases.len(), 4);
}

/// The values an option's round trip is tried at: its default (or, unset by default,
/// its value where it applies) and the ends of its range, or each of its choices.
fn probe_values(o: &OptionSpec) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    if let Some(v) = options::default_of(o) {
        out.push(v.text());
    }
    if let Some(r) = o.range {
        let max = r.max.min(1e9);
        for x in [r.min, max] {
            let x = if x == r.min && r.min_open {
                x + 1e-3
            } else {
                x
            };
            let x = if x == max && r.max_open { x - 1e-3 } else { x };
            out.push(if o.kind == OptionKind::Integer {
                (x as u64).to_string()
            } else {
                x.to_string()
            });
        }
    }
    out.extend((o.choices)().iter().map(|c| c.value.to_string()));
    if o.kind == OptionKind::Boolean {
        out.extend(["true".into(), "false".into()]);
    }
    out
}

#[test]
fn every_option_row_is_in_the_description_the_typescript_and_the_parser() {
    // Adding an option is adding one row of OPTIONS: this holds every reader to it.
    let d = describe();
    let keys: Vec<&str> = d.search_options.iter().map(|o| o.key).collect();
    assert_eq!(
        keys,
        options::keys(),
        "describe() lists the table, in order"
    );
    let ts = typescript();
    for o in &OPTIONS {
        let info = d.search_options.iter().find(|i| i.key == o.key).unwrap();
        assert_eq!(
            (info.kind, info.range),
            (o.kind.name(), o.range),
            "{}",
            o.key
        );
        assert_eq!((info.label, info.help), (o.label, o.help), "{}", o.key);
        assert!(
            ts.contains(&format!("  {}?: ", js_key(o.key))),
            "TacticOptions lacks {}",
            o.key
        );
        for alias in o.aliases {
            assert_eq!(options::canonical_key(alias), o.key);
        }
        // Where the option applies: the paper's preset, or the other option's value it
        // depends on.
        let start = match options::dependence(o) {
            Some((on, under)) => format!("smcts-m:{on}={},", under[0].0),
            None => "smcts-m:".to_string(),
        };
        let probes = probe_values(o);
        assert!(!probes.is_empty(), "{}", o.key);
        for v in probes {
            let text = format!("{start}{}={v}", o.key);
            let t: Tactic = text.parse().unwrap_or_else(|e| panic!("{text}: {e}"));
            let Tactic::Smcts(c) = t else { unreachable!() };
            assert_eq!(
                (o.get)(&c).map(|x| x.text()),
                Some(v.clone()),
                "{text}: the row reads back what it set"
            );
            // parse(write(config)) == config.
            let back: Tactic = t.name().parse().unwrap();
            assert_eq!(back, t, "{text} written as {}", t.name());
            // And as a JS object with the option's object key.
            let mut obj = serde_json::Map::new();
            obj.insert("kind".into(), json!("smcts-m"));
            if let Some((on, under)) = options::dependence(o) {
                obj.insert(js_key(on), json!(under[0].0));
            }
            obj.insert(js_key(o.key), json!(v));
            let from_js = smcts_dogfight::api::tactic(&serde_json::Value::Object(obj).to_string())
                .unwrap_or_else(|e| panic!("{text} as an object: {e}"));
            assert_eq!(from_js, t, "{text} as an object");
        }
    }
}

#[test]
fn the_typescript_of_tactics_is_generated_from_the_tables() {
    let now = typescript();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/src/boundary/tactics.d.ts");
    if std::env::var("DOGFIGHT_BLESS").is_ok() {
        std::fs::write(path, &now).unwrap();
    }
    let file = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        file == now,
        "src/boundary/tactics.d.ts is not what describe::typescript() writes: run \
         DOGFIGHT_BLESS=1 cargo test --test describe"
    );
    for t in smcts_dogfight::tactics::TACTICS {
        assert!(now.contains(&format!("\"{}\"", t.name)), "{}", t.name);
    }
}

#[test]
fn the_description_file_the_wasm_returns_is_current() {
    use smcts_dogfight::boundary::describe::DESCRIPTION_JSON;
    let now = serde_json::to_string_pretty(&describe()).unwrap() + "\n";
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/src/boundary/description.json");
    if std::env::var("DOGFIGHT_BLESS").is_ok() {
        std::fs::write(path, &now).unwrap();
        return;
    }
    assert!(
        now == DESCRIPTION_JSON,
        "src/boundary/description.json is stale: run DOGFIGHT_BLESS=1 cargo test --test it describe::"
    );
}

#[test]
fn tactic_objects_apply_options_in_the_order_they_depend_on() {
    use smcts_dogfight::api;
    // A policy's parameter needs the policy first; alphabetical order would put c1 first.
    let t = api::tactic(r#"{"kind": "smcts-m", "policy": "thompson", "c1": 2}"#).unwrap();
    assert_eq!(parse_tactic(&t).options["c1"], 2.0);
    // The playout before its epsilon (which the playout would otherwise reset).
    let t =
        api::tactic(r#"{"kind": "smcts-m", "playout": "epsilon-greedy", "epsilon": 0.3}"#).unwrap();
    assert_eq!(parse_tactic(&t).options["epsilon"], 0.3);
    // The final move before its width.
    let t = api::tactic(r#"{"kind": "smcts-m", "final": "secure", "a": 2.5}"#).unwrap();
    assert_eq!(parse_tactic(&t).options["a"], 2.5);
}

#[test]
fn an_unknown_option_is_named_as_given() {
    let e = "smcts-m:timeMs=5".parse::<Tactic>().unwrap_err();
    assert!(e.to_string().starts_with("timeMs"), "{e}");
    let e = smcts_dogfight::api::tactic(r#"{"kind": "smcts-m", "bogusKey": 1}"#).unwrap_err();
    assert!(e.to_string().starts_with("bogusKey"), "{e}");
}

#[test]
fn canonical_names_are_short_and_read_back() {
    for (text, name) in [
        ("smcts-m", "smcts-m"),
        ("smcts-m:policy=rm", "smcts-m:policy=rm"),
        ("smcts-m:iterations=2000", "smcts-m:iterations=2000"),
        ("smcts:policy=thompson,c1=2", "smcts:policy=thompson,c1=2"),
        (
            "smcts-m:horizon=5,reuse=true",
            "smcts-m:horizon=5,reuse=true",
        ),
        ("smcts-m:nodes=9,iterations=100", "smcts-m:iterations=100"),
        (
            "smcts-m:iterations=100,nodes=9",
            "smcts-m:iterations=100,nodes=9",
        ),
        (
            "smcts-eg:epsilon=0.3,final=secure,a=2",
            "smcts-eg:epsilon=0.3,final=secure,a=2",
        ),
        ("smcts-m:memory-mb=64", "smcts-m:memory-mb=64"),
        ("smcts-m:ties=0.01", "smcts-m:ties=0.01"),
        ("smcts-m:ties=0", "smcts-m"),
        (
            "smcts:policy=ucb1-tuned,ties=0.05,c=0.5",
            "smcts:policy=ucb1-tuned,c=0.5,ties=0.05",
        ),
    ] {
        let t: Tactic = text.parse().unwrap();
        assert_eq!(t.name(), name, "{text}");
        assert_eq!(t.name().parse::<Tactic>().unwrap(), t, "{text} reads back");
    }
}

#[test]
fn the_bigger_search_preset_grows_a_tree_deeper_than_the_root() {
    use smcts_dogfight::search::{NoClock, Search};
    let d = describe();
    let b = &d.presets.bigger_search;
    // Its tactic string is its configuration, the paper's SMCTS-M but for the budget.
    let t: Tactic = b.tactic.parse().unwrap();
    assert_eq!(t, Tactic::Smcts(b.config));
    let budget = b.config.budget;
    assert_eq!(
        SearchConfig {
            budget: SearchConfig::PAPER_M.budget,
            ..b.config
        },
        SearchConfig::PAPER_M
    );
    let it = budget.iterations.unwrap();
    assert!(budget.nodes.is_none() && budget.time_ms.is_none());
    let grouped = smcts_dogfight::explain::group_digits(it);
    assert!(b.label.contains(&grouped), "{}", b.label);
    assert!(
        b.note.contains("M_tree = 9") && b.note.contains(&grouped),
        "{}",
        b.note
    );
    // What it is for: the paper's budget stops at the root's joint actions, this one
    // does not.
    let game = Dogfight::paper();
    let start = InitialConditions::DEFAULT
        .draw(&game, &mut smcts_dogfight::Rng::new(2))
        .unwrap();
    let depth = |cfg: SearchConfig| {
        let mut s = Search::new(game.clone(), start, cfg, 2).unwrap();
        s.complete(&NoClock).unwrap();
        s.max_depth()
    };
    assert_eq!(depth(SearchConfig::PAPER_M), 1);
    assert!(depth(b.config) > 1);
}

#[test]
fn the_tie_window_is_an_option_of_the_ucb_policies_off_by_default() {
    use smcts_dogfight::search::SelectionPolicy;
    let d = describe();
    let o = d.search_options.iter().find(|o| o.key == "ties").unwrap();
    assert_eq!(
        (o.js_key.as_str(), o.kind, o.group),
        ("ties", "number", "policy")
    );
    assert_eq!(o.range, Some(SelectionPolicy::TIES));
    assert_eq!((o.range.unwrap().min, o.range.unwrap().max), (0.0, 1.0));
    assert_eq!(o.default, serde_json::json!(0.0));
    assert_eq!(o.when["policy"], vec!["ucb1", "ucb1-tuned"]);
    assert_eq!(o.defaults.len(), 2);
    // Right after `c`: a tactic object's keys are applied in this order, after the policy.
    let keys: Vec<&str> = d.search_options.iter().map(|o| o.key).collect();
    let at = |k: &str| keys.iter().position(|x| *x == k).unwrap();
    assert_eq!(at("ties"), at("c") + 1);
    assert_eq!(
        SearchConfig::PAPER_M.policy,
        SelectionPolicy::Ucb1 { c: 0.2, ties: 0.0 }
    );
    // The object form, and the parsed form a page reads back.
    let t = smcts_dogfight::api::tactic(r#"{"kind": "smcts-m", "ties": 0.02, "policy": "ucb1"}"#)
        .unwrap();
    assert_eq!(t.name(), "smcts-m:ties=0.02");
    assert_eq!(parse_tactic(&t).options["ties"], serde_json::json!(0.02));
    let rm = parse_tactic(&"smcts-m:policy=rm".parse().unwrap());
    assert!(
        rm.options["ties"].is_null(),
        "not an option of regret matching"
    );
}

#[test]
fn the_matrix_editor_bounds_are_the_solvers() {
    use smcts_dogfight::games::matrix_search::{EDITOR_MIN_ACTIONS, matrix_note};
    let m = describe().matrix;
    assert_eq!(m.min_actions, EDITOR_MIN_ACTIONS);
    let square = |k: usize| vec![vec![1.0; k]; k];
    // The largest game the editor makes is solved; one action more is refused.
    assert!(matrix_note(&square(m.max_actions)).is_ok());
    assert!(matrix_note(&square(m.max_actions + 1)).is_err());
    assert!(matrix_note(&vec![vec![1.0; m.max_actions + 1]; 2]).is_err());
    assert!(matrix_note(&square(m.min_actions)).is_ok());
    assert_eq!(m.seed.range, smcts_dogfight::input::SEED);
}
