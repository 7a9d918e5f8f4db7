//! Game spec strings, for the CLI and JavaScript: a name, then optionally `:` and
//! comma-separated `key=value` options, each key at most once, by the one spec
//! grammar of [`crate::engine::grammar`] (a bare key is `key=true`):
//!
//! | spec | options (default) |
//! |---|---|
//! | `brps` | none: biased rock-paper-scissors |
//! | `matrix:[[0,-1],[-1,0]]` | the row player's payoff rows as JSON (1 to 9 by 1 to 9) |
//! | `oshi-zumo` | `coins` (50) in [1, 63], `size` (3) in [1, 20], `min-bid` (0) in [0, coins], `horizon` (1000) in [1, 1000], `utility` (`wtl`) `wtl` or `point` |
//! | `goofspiel` | `cards` (13) in [1, 16], `order` (`descending`) `descending`, `ascending` or the point cards' values joined by `-` (`3-1-2`), `returns` (`wl`) `wl` or `pd` |
//! | `random` | `branching` (2) in [1, 64], `depth` (2) in [1, 30] with `branching^(2 depth) <= 2^60`, `seed` (0) in [0, 2^53 - 1] |
//!
//! The defaults of Oshi-Zumo are OpenSpiel's `oshi_zumo` (with `alesia = false`);
//! Goofspiel's are OpenSpiel's `goofspiel` except the order, whose default there is
//! random (a chance node), which these games do not have. An error names the field
//! (`game.coins`) and the rule.

use std::fmt;
use std::str::FromStr;

use crate::engine::game::MatrixGame;
use crate::engine::grammar;
use crate::error::{Error, Result};
use crate::input::SEED;

use super::{
    GameVisitor, Goofspiel, GoofspielReturns, OshiZumo, OshiZumoUtility, RandomGame, matrix,
};

/// A game named by a spec string.
#[derive(Clone, Debug, PartialEq)]
pub enum GameSpec {
    /// Biased rock-paper-scissors.
    BiasedRps(MatrixGame),
    /// A one-shot matrix game.
    Matrix(MatrixGame),
    /// Oshi-Zumo.
    OshiZumo(OshiZumo),
    /// Goofspiel.
    Goofspiel(Goofspiel),
    /// A random game.
    Random(RandomGame),
}

/// The spec names.
pub const NAMES: [&str; 5] = ["brps", "matrix", "oshi-zumo", "goofspiel", "random"];

/// A game's options, read by the one spec grammar ([`crate::engine::grammar`]): keys
/// case-blind, each at most once, a bare key a flag set to true.
struct Options<'a> {
    pairs: Vec<(String, &'a str)>,
}

impl<'a> Options<'a> {
    fn parse(text: &'a str, allowed: &[&str]) -> Result<Options<'a>> {
        let pairs = grammar::options(text, "game.", |k| k.to_ascii_lowercase())?;
        for p in &pairs {
            if !allowed.contains(&p.canonical.as_str()) {
                let expected = if allowed.is_empty() {
                    "nothing: this game takes no options".to_string()
                } else {
                    format!("one of the options {}", allowed.join(", "))
                };
                return Err(Error::parse("game", &p.canonical, expected));
            }
        }
        Ok(Options {
            pairs: pairs.into_iter().map(|p| (p.canonical, p.value)).collect(),
        })
    }

    fn get(&self, key: &str) -> Option<&'a str> {
        self.pairs.iter().find(|(k, _)| k == key).map(|(_, v)| *v)
    }

    fn int(&self, key: &str, default: u64) -> Result<u64> {
        match self.get(key) {
            None => Ok(default),
            Some(v) => v
                .parse::<u64>()
                .map_err(|_| Error::parse(format!("game.{key}"), v, "a whole number")),
        }
    }

    fn choice<T: Copy>(&self, key: &str, default: T, choices: &[(&str, T)]) -> Result<T> {
        let Some(v) = self.get(key) else {
            return Ok(default);
        };
        let lower = v.to_ascii_lowercase();
        choices
            .iter()
            .find(|(name, _)| *name == lower)
            .map(|(_, t)| *t)
            .ok_or_else(|| {
                let names: Vec<&str> = choices.iter().map(|(n, _)| *n).collect();
                Error::parse(
                    format!("game.{key}"),
                    v,
                    format!("one of {}", names.join(", ")),
                )
            })
    }
}

const OSHI_ZUMO_UTILITIES: [(&str, OshiZumoUtility); 4] = [
    ("wtl", OshiZumoUtility::WinTieLose),
    ("win-tie-lose", OshiZumoUtility::WinTieLose),
    ("point", OshiZumoUtility::Point),
    ("points", OshiZumoUtility::Point),
];

const GOOFSPIEL_RETURNS: [(&str, GoofspielReturns); 4] = [
    ("wl", GoofspielReturns::WinLoss),
    ("win-loss", GoofspielReturns::WinLoss),
    ("pd", GoofspielReturns::PointDifference),
    ("point-difference", GoofspielReturns::PointDifference),
];

fn oshi_zumo(o: &Options) -> Result<OshiZumo> {
    OshiZumo::new(
        o.int("coins", OshiZumo::DEFAULT_COINS.into())?,
        o.int("size", OshiZumo::DEFAULT_SIZE.into())?,
        o.int("min-bid", OshiZumo::DEFAULT_MIN_BID.into())?,
        o.int("horizon", OshiZumo::DEFAULT_HORIZON.into())?,
        o.choice("utility", OshiZumoUtility::WinTieLose, &OSHI_ZUMO_UTILITIES)?,
    )
    .map_err(|e| e.within("game"))
}

fn goofspiel(o: &Options) -> Result<Goofspiel> {
    let cards = o.int("cards", 13)?;
    let returns = o.choice("returns", GoofspielReturns::WinLoss, &GOOFSPIEL_RETURNS)?;
    Goofspiel::CARDS
        .check_int("cards", cards)
        .map_err(|e| e.within("game"))?;
    let cards = cards as u8;
    let order = match o.get("order").map(str::to_ascii_lowercase).as_deref() {
        None | Some("descending") => Goofspiel::descending(cards),
        Some("ascending") => Goofspiel::ascending(cards),
        Some(seq) => {
            let order: Option<Vec<u8>> = seq.split('-').map(|c| c.trim().parse().ok()).collect();
            let order = order.ok_or_else(|| {
                Error::parse(
                    "game.order",
                    seq,
                    "descending, ascending or the point cards joined by '-', e.g. 3-1-2",
                )
            })?;
            if o.get("cards").is_some() && order.len() != usize::from(cards) {
                return Err(Error::Inconsistent {
                    field: "game.order".into(),
                    rule: format!("must list {cards} point cards, as many as cards"),
                });
            }
            order
        }
    };
    Goofspiel::new(order, returns).map_err(|e| e.within("game"))
}

fn random(o: &Options) -> Result<RandomGame> {
    let seed = o.int("seed", 0)?;
    SEED.check_int("seed", seed).map_err(|e| e.within("game"))?;
    RandomGame::new(o.int("branching", 2)?, o.int("depth", 2)?, seed).map_err(|e| e.within("game"))
}

/// A game's measures are in payoff units and reach its span `max - min` (NashConv
/// of a pure profile, a best response's gain): a matrix whose span overflows is
/// refused rather than measured as infinite. (A matrix search measures half the
/// span at most, and takes any finite matrix.)
fn check_span(game: &MatrixGame) -> Result<()> {
    let p = game.payoff();
    let lo = p.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = p.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if (hi - lo).is_finite() {
        return Ok(());
    }
    Err(Error::Inconsistent {
        field: "game.matrix".into(),
        rule: format!(
            "its payoff span max - min = {} - ({}) exceeds the largest number, {:e}: scale the payoffs down",
            crate::error::short_number(hi),
            crate::error::short_number(lo),
            f64::MAX
        ),
    })
}

impl FromStr for GameSpec {
    type Err = Error;
    fn from_str(s: &str) -> Result<GameSpec> {
        let s = s.trim();
        let (name, opts) = grammar::Spec::split(s);
        let opts = opts.unwrap_or("");
        let name = name.to_ascii_lowercase();
        let options = |allowed: &[&str]| Options::parse(opts, allowed);
        match name.as_str() {
            "brps" => {
                options(&[])?;
                Ok(GameSpec::BiasedRps(matrix::biased_rps()))
            }
            "matrix" => {
                let rows = crate::input::decode::<Vec<Vec<f64>>>("game.matrix", opts)?;
                let game = MatrixGame::new(&rows)?;
                check_span(&game)?;
                Ok(GameSpec::Matrix(game))
            }
            "oshi-zumo" | "oshizumo" | "oshi_zumo" => {
                Ok(GameSpec::OshiZumo(oshi_zumo(&options(&[
                    "coins", "size", "min-bid", "horizon", "utility",
                ])?)?))
            }
            "goofspiel" => Ok(GameSpec::Goofspiel(goofspiel(&options(&[
                "cards", "order", "returns",
            ])?)?)),
            "random" => Ok(GameSpec::Random(random(&options(&[
                "branching",
                "depth",
                "seed",
            ])?)?)),
            _ => Err(Error::parse(
                "game",
                s,
                format!(
                    "one of {} (then ':' and options, e.g. oshi-zumo:coins=10,size=3,min-bid=1)",
                    NAMES.join(", ")
                ),
            )),
        }
    }
}

impl GameSpec {
    /// Does `visitor` with the game.
    pub fn visit<V: GameVisitor>(&self, visitor: V) -> V::Output {
        match self {
            GameSpec::BiasedRps(g) | GameSpec::Matrix(g) => visitor.visit(g),
            GameSpec::OshiZumo(g) => visitor.visit(g),
            GameSpec::Goofspiel(g) => visitor.visit(g),
            GameSpec::Random(g) => visitor.visit(g),
        }
    }
}

impl fmt::Display for GameSpec {
    /// The canonical spec, every option spelled out.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GameSpec::BiasedRps(_) => write!(f, "brps"),
            GameSpec::Matrix(g) => {
                let rows: Vec<&[f64]> = g.payoff().chunks(g.cols()).collect();
                write!(
                    f,
                    "matrix:{}",
                    serde_json::to_string(&rows).unwrap_or_default()
                )
            }
            GameSpec::OshiZumo(g) => write!(
                f,
                "oshi-zumo:coins={},size={},min-bid={},horizon={},utility={}",
                g.coins(),
                g.size(),
                g.min_bid(),
                g.horizon(),
                match g.utility() {
                    OshiZumoUtility::WinTieLose => "wtl",
                    OshiZumoUtility::Point => "point",
                }
            ),
            GameSpec::Goofspiel(g) => {
                let order: Vec<String> = g.order().iter().map(u8::to_string).collect();
                let order = if g.order() == Goofspiel::descending(g.cards()) {
                    "descending".to_string()
                } else if g.order() == Goofspiel::ascending(g.cards()) {
                    "ascending".to_string()
                } else {
                    order.join("-")
                };
                write!(
                    f,
                    "goofspiel:cards={},order={order},returns={}",
                    g.cards(),
                    match g.returns() {
                        GoofspielReturns::WinLoss => "wl",
                        GoofspielReturns::PointDifference => "pd",
                    }
                )
            }
            GameSpec::Random(g) => write!(
                f,
                "random:branching={},depth={},seed={}",
                g.branching(),
                g.depth(),
                g.seed()
            ),
        }
    }
}
