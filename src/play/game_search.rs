//! Search tactic strings on the benchmark games: the dogfight's tactic syntax
//! (`smcts-m:policy=rm,iterations=500`) read into a [`SearchConfig`] over the games'
//! defaults ([`GAME_SEARCH`]). Here, above both the games and the tactics, so that the
//! games take a configuration and never parse a tactic.

use crate::engine::search::SearchConfig;
use crate::error::{Error, Result};
use crate::games::searched::GAME_SEARCH;
use crate::play::tactics::Tactic;

/// The configuration of a search tactic string on a game: `smcts`, `smcts-g` or
/// `smcts-m` (random, greedy or matrix playouts) over [`GAME_SEARCH`], then its
/// options as the dogfight's tactics read them (`smcts:policy=ucb1,c=0.2,ties=0.01`).
/// The error names `field`.
///
/// # Errors
///
/// When the text is not a search tactic, an option is unknown or out of range, or a
/// time budget is set (game searches are measured by iterations, and the core reads
/// no clock).
pub fn search_config(field: &str, text: &str) -> Result<SearchConfig> {
    let config = search_config_timed(field, text)?;
    if config.budget.time_ms.is_some() {
        return Err(Error::Inconsistent {
            field: format!("{field}.time-ms"),
            rule: "a game search's budget is iterations (set iterations=N)".into(),
        });
    }
    Ok(config)
}

/// [`search_config`] where a time budget is allowed too: for callers that have a clock
/// to pass the search (the browser's `GameMatch.search` and `gameSearch`), so that the
/// same text means the same search there as in `dogfight game`.
///
/// # Errors
///
/// As [`search_config`], but for the time budget.
pub fn search_config_timed(field: &str, text: &str) -> Result<SearchConfig> {
    let (name, options) = crate::engine::grammar::Spec::split(text);
    let options = options.unwrap_or("");
    let not_search = || {
        Error::parse(
            field,
            text,
            format!(
                "a search tactic ({}, with options such as smcts:policy=rm)",
                Tactic::search_names().join(", ")
            ),
        )
    };
    let Ok(Tactic::Smcts(preset)) = name.parse::<Tactic>() else {
        return Err(not_search());
    };
    let start = Tactic::Smcts(SearchConfig {
        playout: preset.playout,
        ..GAME_SEARCH
    });
    let Tactic::Smcts(mut config) = start.with_options(options).map_err(|e| e.within(field))?
    else {
        unreachable!("options keep a search tactic a search tactic")
    };
    // `time-ms=500` alone means 500 ms, not the default iterations or 500 ms, whichever
    // comes first.
    let names_iterations =
        crate::engine::grammar::options(options, "", crate::engine::search::options::canonical_key)
            .is_ok_and(|pairs| pairs.iter().any(|p| p.canonical == "iterations"));
    if config.budget.time_ms.is_some() && !names_iterations {
        config.budget.iterations = None;
    }
    Ok(config)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::search::{FinalMove, SelectionPolicy};
    use crate::games::searched::DEFAULT_ITERATIONS;

    #[test]
    fn a_tactic_string_sets_the_game_defaults_then_its_options() {
        let c = search_config("policy", "smcts:policy=rm").unwrap();
        assert_eq!(c.policy, SelectionPolicy::RegretMatching { gamma: 0.02 });
        assert_eq!((c.discount.gamma, c.discount.horizon), (1.0, 1000));
        assert_eq!(c.budget.iterations, Some(DEFAULT_ITERATIONS));
        assert_eq!(c.budget.nodes, None);
        let c = search_config("policy", "smcts:ties=0.01,iterations=5").unwrap();
        assert_eq!(c.policy, SelectionPolicy::Ucb1 { c: 0.2, ties: 0.01 });
        assert_eq!(c.budget.iterations, Some(5));
        for bad in ["mg", "smcts:policy=nope", "smcts:time-ms=5", "smcts:ties=2"] {
            let e = search_config("policy", bad).unwrap_err().to_string();
            assert!(e.contains("policy"), "{bad}: {e}");
        }
        // With a clock at hand a time budget is taken, over the same game defaults.
        let c = search_config_timed("tactic", "smcts:policy=rm,time-ms=5").unwrap();
        assert_eq!((c.budget.time_ms, c.budget.iterations), (Some(5.0), None));
        assert_eq!((c.discount.gamma, c.final_move), (1.0, FinalMove::Mixed));
        let c = search_config_timed("tactic", "smcts:time-ms=5,iterations=7").unwrap();
        assert_eq!(
            (c.budget.time_ms, c.budget.iterations),
            (Some(5.0), Some(7))
        );
        assert!(search_config_timed("tactic", "smcts:ties=2").is_err());
    }
}
