//! What bounds the browser page, natively: the pool's memory shared by its workers, the
//! Goofspiel widget's game and search read from its attributes, and the one rule for
//! every end of an engagement (nothing decided or searched once it is over).

use smcts_dogfight::boundary::page::{
    self, MAX_WORKERS, PAGE_MEMORY_MB, TREES_PER_WORKER, WidgetAttributes, goofspiel_widget,
    pool_limits,
};
use smcts_dogfight::engagement::Match;
use smcts_dogfight::search::{MAX_MEMORY_MB, SearchConfig};
use smcts_dogfight::{Error, Maneuver, Player, Rng, Tactic};

#[test]
fn the_pages_trees_hold_at_most_the_page_ceiling_whatever_the_number_of_workers() {
    for asked in [1, 2, 3, 4, 7, 8, 16, 63, 64, 65, 1000, u32::MAX] {
        let l = pool_limits(asked);
        assert_eq!(l.workers, asked.min(MAX_WORKERS));
        assert_eq!(l.page_memory_mb, PAGE_MEMORY_MB);
        let held = u64::from(l.tree_memory_mb) * u64::from(l.workers * TREES_PER_WORKER);
        assert!(
            held <= u64::from(PAGE_MEMORY_MB),
            "{asked} workers: {held} MiB of trees"
        );
        assert!(l.tree_memory_mb >= 1 && l.tree_memory_mb <= MAX_MEMORY_MB);
    }
    assert_eq!(pool_limits(0).workers, 1, "at least one worker");
    // More workers, smaller shares.
    assert!(pool_limits(2).tree_memory_mb > pool_limits(16).tree_memory_mb);
}

#[test]
fn a_ceiling_only_ever_lowers_a_tactics_own_memory() {
    let own = |mb| SearchConfig {
        memory_mb: mb,
        ..SearchConfig::default()
    };
    assert_eq!(page::within_ceiling(own(1024), Some(64)).memory_mb, 64);
    assert_eq!(page::within_ceiling(own(16), Some(64)).memory_mb, 16);
    assert_eq!(page::within_ceiling(own(1024), None).memory_mb, 1024);
    let c = page::within_ceiling(own(300), Some(64));
    assert_eq!(c, own(64), "nothing else changes");
}

fn attrs(cards: Option<&str>, returns: Option<&str>, p2: Option<&str>) -> WidgetAttributes {
    WidgetAttributes {
        cards: cards.map(String::from),
        returns: returns.map(String::from),
        p2: p2.map(String::from),
    }
}

/// The field a refusal names.
fn field(e: Error) -> String {
    match e {
        Error::OutOfRange { field, .. }
        | Error::Inconsistent { field, .. }
        | Error::Parse { field, .. } => field,
        Error::Decode { path, .. } => path,
        Error::Solver(e) => format!("solver: {e}"),
    }
}

#[test]
fn the_goofspiel_widget_reads_its_attributes_through_the_core() {
    let g = goofspiel_widget(&WidgetAttributes::default()).unwrap();
    assert_eq!(g.spec, "goofspiel:cards=5,order=descending,returns=pd");
    assert_eq!((g.cards, g.tactic.as_str()), (5, page::WIDGET_DEFAULT_P2));
    let g = goofspiel_widget(&attrs(Some(" 4 "), Some("WL"), Some(" "))).unwrap();
    assert_eq!(g.spec, "goofspiel:cards=4,order=descending,returns=wl");
    assert_eq!(
        g.tactic,
        page::WIDGET_DEFAULT_P2,
        "a blank p2 is the default"
    );
    // The core reads the number: "+4" is 4, "+8" and "+16" are over the widget's cap.
    assert_eq!(
        goofspiel_widget(&attrs(Some("+4"), None, None))
            .unwrap()
            .cards,
        4
    );
    for cards in [
        "+8",
        "+16",
        "6",
        "16",
        "0",
        "17",
        "x",
        "5,order=ascending",
        "4.0",
        "-1",
    ] {
        let e = goofspiel_widget(&attrs(Some(cards), None, None)).unwrap_err();
        assert_eq!(field(e), "cards", "cards={cards:?}");
    }
    let e = goofspiel_widget(&attrs(None, Some("sometimes"), None)).unwrap_err();
    assert_eq!(field(e), "returns");
}

#[test]
fn the_goofspiel_widgets_search_is_a_game_search_with_a_bounded_budget() {
    let p2 = |t: &str| goofspiel_widget(&attrs(None, None, Some(t)));
    // What the game mode plays: search tactics only (MG plays the dogfight).
    for t in ["mg", "mg2", "greedy", "random", "hold", "nope"] {
        assert_eq!(field(p2(t).unwrap_err()), "p2", "p2={t}");
    }
    for t in [
        "smcts",
        "smcts-g",
        "smcts:policy=rm,iterations=1000000",
        "smcts:time-ms=5000",
    ] {
        assert!(p2(t).is_ok(), "p2={t}: {:?}", p2(t));
    }
    assert_eq!(
        field(p2("smcts:policy=rm,iterations=1000001").unwrap_err()),
        "p2.iterations"
    );
    assert_eq!(
        field(p2("smcts:policy=rm,iterations=10000000000").unwrap_err()),
        "p2.iterations"
    );
    assert_eq!(field(p2("smcts:time-ms=5001").unwrap_err()), "p2.time-ms");
    assert_eq!(
        p2("smcts:iterations=300").unwrap().tactic,
        "smcts:iterations=300"
    );
}

/// A match that ended in a draw: one maneuver of `K_game = 1` without a win.
fn drawn() -> Match {
    let s = smcts_dogfight::api::engagement(r#"{"seed": 1, "kGame": 1}"#).unwrap();
    let mut m = Match::new(s.game, s.initial, s.seed, s.k_game).unwrap();
    m.step([Maneuver::Hold, Maneuver::Hold], None);
    assert!(
        m.is_over() && !m.state().status.is_terminal(),
        "a draw, not a win"
    );
    m
}

#[test]
fn once_over_by_the_draw_at_k_game_nothing_is_decided_or_searched() {
    let mut m = drawn();
    for name in ["mg", "mg2", "greedy", "random", "smcts-m:iterations=50"] {
        let t: Tactic = name.parse().unwrap();
        for p in Player::BOTH {
            assert!(m.mg_reasoning(&t, p).is_none(), "{name}");
            let mut pilot = t.pilot(Box::new(smcts_dogfight::search::NoClock)).unwrap();
            assert_eq!(m.decide(p, &mut *pilot), Maneuver::Hold, "{name}");
            assert!(pilot.last_report().is_none(), "{name}: no search ran");
            let mut rng = Rng::new(3);
            let before = rng.clone();
            assert_eq!(m.decide_from(p, &mut *pilot, &mut rng), Maneuver::Hold);
            assert_eq!(rng, before, "{name}: nothing drawn");
        }
    }
    assert_eq!(field(m.search_root().unwrap_err()), "engagement");
    m.reset();
    assert!(m.search_root().is_ok());
    let mg: Tactic = "mg".parse().unwrap();
    assert!(m.mg_reasoning(&mg, Player::One).is_some());
}
