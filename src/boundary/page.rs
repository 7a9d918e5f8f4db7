//! What bounds the browser page and its widgets: the memory its pool of workers may
//! hold at once, and the Goofspiel widget's game and search. The page reads these
//! through the wasm (`poolLimits`, `goofspielWidget`), so that no limit is written
//! twice.

use serde::{Deserialize, Serialize};

use crate::engine::search::SearchConfig;
use crate::error::{Error, Result};
use crate::games::GameSpec;

/// Most workers a page's pool runs (as many snapshots as one merge reads).
pub const MAX_WORKERS: u32 = crate::engine::search::MAX_MERGED_SNAPSHOTS as u32;

/// The memory all the search trees of one page may hold at once, MiB, whatever the
/// number of workers: each worker's trees get their share of it, so that a page on a
/// machine with many cores holds no more than one with few (a phone included).
pub const PAGE_MEMORY_MB: u32 = 1024;

/// Search trees one worker holds at once: one per side, as both sides of an
/// engagement search at the same time and each keeps its tree until its next decision
/// (for tree reuse and for the page's view of it).
pub const TREES_PER_WORKER: u32 = 2;

/// How much wasm memory a worker may keep once its work is given back, MiB, beyond what
/// a fresh instance has: wasm memory never shrinks, so a worker holding more is
/// replaced by a fresh one (on a reset), which gives the rest back to the system.
pub const KEEP_MEMORY_MB: u32 = 32;

/// A page pool's bounds for a number of workers.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PoolLimits {
    /// The workers the pool runs: those asked for, within [1, `maxWorkers`].
    pub workers: u32,
    /// Most workers a pool runs.
    pub max_workers: u32,
    /// What all the page's search trees may hold at once, MiB.
    pub page_memory_mb: u32,
    /// The memory ceiling of each search tree a worker builds, MiB: its share of the
    /// page's (a tactic's own `memory-mb` applies when it is lower).
    pub tree_memory_mb: u32,
    /// What a worker may keep of its wasm memory beyond a fresh instance's once its
    /// work is given back, MiB; a worker holding more is replaced.
    pub keep_memory_mb: u32,
}

/// The bounds of a pool of `workers` workers (clamped to [1, [`MAX_WORKERS`]]): each
/// tree's share of [`PAGE_MEMORY_MB`] when every worker holds [`TREES_PER_WORKER`].
pub fn pool_limits(workers: u32) -> PoolLimits {
    let workers = workers.clamp(1, MAX_WORKERS);
    let share = PAGE_MEMORY_MB / (workers * TREES_PER_WORKER);
    PoolLimits {
        workers,
        max_workers: MAX_WORKERS,
        page_memory_mb: PAGE_MEMORY_MB,
        tree_memory_mb: share.clamp(1, crate::engine::search::MAX_MEMORY_MB),
        keep_memory_mb: KEEP_MEMORY_MB,
    }
}

/// A search configuration with its memory ceiling cut to `ceiling_mb` (a worker's
/// share) when that is lower than its own.
pub fn within_ceiling(mut config: SearchConfig, ceiling_mb: Option<u32>) -> SearchConfig {
    if let Some(mb) = ceiling_mb {
        config.memory_mb = config.memory_mb.min(mb.max(1));
    }
    config
}

/// Cards per player in the Goofspiel widget when the page names none: Goofspiel(5),
/// the published benchmark.
pub const WIDGET_DEFAULT_CARDS: u8 = 5;

/// Most cards per player in the Goofspiel widget: a worker solves the whole game at
/// every turn (Goofspiel(5) in milliseconds, Goofspiel(7) in a good part of a second,
/// Goofspiel(8) in seconds).
pub const WIDGET_MAX_CARDS: u8 = 5;

/// The widget's returns when the page names none: the point difference (`pd`).
pub const WIDGET_DEFAULT_RETURNS: &str = "pd";

/// The computer's search in the Goofspiel widget when the page names none: regret
/// matching (which converges to a Nash equilibrium in Goofspiel) on a fixed budget, a
/// few milliseconds of a worker for Goofspiel(5).
pub const WIDGET_DEFAULT_P2: &str = "smcts:policy=rm,iterations=5000";

/// Most iterations of the widget's search a turn: about a second of a desktop's
/// worker on Goofspiel(5), a few on a phone's, so that a turn stays a turn.
pub const WIDGET_MAX_ITERATIONS: u64 = 1_000_000;

/// Longest time budget of the widget's search a turn, ms.
pub const WIDGET_MAX_TIME_MS: u64 = 5_000;

/// The Goofspiel widget's attributes as the page found them (`null` or absent when not
/// set), read by the core.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, Default, PartialEq, Deserialize)]
#[serde(rename_all = "camelCase", default, deny_unknown_fields)]
pub struct WidgetAttributes {
    /// Cards per player (`cards="4"`).
    pub cards: Option<String>,
    /// The returns: `pd` (point difference) or `wl` (win/loss).
    pub returns: Option<String>,
    /// The computer's search tactic (`p2="smcts:policy=rm,iterations=5000"`).
    pub p2: Option<String>,
}

/// The Goofspiel widget's game and the computer's search, as the core read them.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct WidgetGame {
    /// The canonical game spec.
    pub spec: String,
    /// Cards per player.
    pub cards: u8,
    /// The computer's search tactic, as given (or the default), read as
    /// `GameMatch.search` reads it.
    pub tactic: String,
    /// Most cards per player the widget plays.
    pub max_cards: u8,
    /// Most iterations of its search a turn.
    pub max_iterations: u64,
    /// Longest time budget of its search a turn, ms.
    pub max_time_ms: u64,
}

/// An attribute's text: trimmed, `None` when absent or blank.
fn given(v: &Option<String>) -> Option<&str> {
    v.as_deref().map(str::trim).filter(|s| !s.is_empty())
}

/// The Goofspiel widget's game and search from its attributes: Goofspiel with the
/// point cards in descending order, [`WIDGET_DEFAULT_CARDS`] cards and the point
/// difference unless the page says otherwise, at most [`WIDGET_MAX_CARDS`]; the
/// computer's tactic a game search tactic (what `GameMatch.search` accepts, so not
/// `mg`, which only plays the dogfight) within [`WIDGET_MAX_ITERATIONS`] and
/// [`WIDGET_MAX_TIME_MS`].
///
/// # Errors
///
/// Naming the attribute (`cards`, `returns`, `p2`, `p2.iterations`) and the rule.
pub fn goofspiel_widget(a: &WidgetAttributes) -> Result<WidgetGame> {
    let cards = given(&a.cards).map_or_else(|| WIDGET_DEFAULT_CARDS.to_string(), str::to_string);
    let returns = given(&a.returns).unwrap_or(WIDGET_DEFAULT_RETURNS);
    for (field, text) in [("cards", cards.as_str()), ("returns", returns)] {
        // The value goes into a spec: a separator in it would be another option.
        if text.contains([',', ':', '=']) {
            return Err(Error::parse(field, text, "a single value"));
        }
    }
    let spec: GameSpec = format!("goofspiel:cards={cards},order=descending,returns={returns}")
        .parse()
        .map_err(|e: Error| {
            // Named as the widget's attribute: `returns` for its option, else `cards`.
            let at = match &e {
                Error::OutOfRange { field, .. }
                | Error::Inconsistent { field, .. }
                | Error::Parse { field, .. }
                    if field.ends_with("returns") =>
                {
                    "returns"
                }
                _ => "cards",
            };
            e.with_field(at)
        })?;
    let GameSpec::Goofspiel(ref game) = spec else {
        unreachable!("a goofspiel spec is Goofspiel")
    };
    let n = game.cards();
    if n > WIDGET_MAX_CARDS {
        return Err(Error::range(
            "cards",
            f64::from(n),
            format!(
                "the widget plays at most {WIDGET_MAX_CARDS} cards (a worker solves the whole game every turn)"
            ),
        ));
    }
    let tactic = given(&a.p2).unwrap_or(WIDGET_DEFAULT_P2).to_string();
    let config = crate::play::game_search::search_config_timed("p2", &tactic)?;
    if let Some(i) = config.budget.iterations
        && i > WIDGET_MAX_ITERATIONS
    {
        return Err(Error::range(
            "p2.iterations",
            i as f64,
            format!("the widget searches at most {WIDGET_MAX_ITERATIONS} iterations a turn"),
        ));
    }
    if let Some(t) = config.budget.time_ms
        && t > WIDGET_MAX_TIME_MS as f64
    {
        return Err(Error::range(
            "p2.time-ms",
            t,
            format!("the widget searches at most {WIDGET_MAX_TIME_MS} ms a turn"),
        ));
    }
    Ok(WidgetGame {
        spec: spec.to_string(),
        cards: n,
        tactic,
        max_cards: WIDGET_MAX_CARDS,
        max_iterations: WIDGET_MAX_ITERATIONS,
        max_time_ms: WIDGET_MAX_TIME_MS,
    })
}
