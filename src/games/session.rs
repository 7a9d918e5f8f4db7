//! A game played turn by turn by a person against the search, with the exact
//! solution at hand: the core of the browser's Goofspiel mode (`GameMatch` in JS).
//!
//! The session keeps the position, the tricks played and both players' points; it
//! solves the whole game once, on the first question about exact values (Goofspiel(5)
//! in about a millisecond), within [`super::exact`]'s limits on states and work, and
//! answers every later position from that table.

use serde::Serialize;

use super::exact::{ExactSolution, solve};
use super::{ExactGame, GameSpec, GameVisitor};
use crate::engine::game::Player;
use crate::engine::search::{Clock, Search, SearchConfig, SearchReport};
use crate::engine::solver::MixedSolution;
use crate::error::{Error, Result};

/// Most joint actions a session plays: far beyond any accepted game's length
/// (Oshi-Zumo's horizon is 1000), so that its history stays bounded.
pub const MAX_TURNS: usize = 1000;

/// A game's view of a position beyond its actions.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase", tag = "game")]
pub enum Position {
    /// Goofspiel.
    #[serde(rename = "goofspiel", rename_all = "camelCase")]
    Goofspiel {
        /// The point card up for this turn (`None` once the game is over).
        point_card: Option<u8>,
        /// The point cards still to come after it, in order.
        point_cards_later: Vec<u8>,
        /// Each player's cards in hand, increasing.
        hands: [Vec<u8>; 2],
    },
}

/// One trick: a point card and both players' bids for it.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Trick {
    /// The point card's value.
    pub point_card: u8,
    /// Player 1's and player 2's bids.
    pub cards: [u8; 2],
    /// Who won it (1 or 2), 0 when the bids were equal and the card was discarded.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "0 | 1 | 2"))]
    pub winner: u8,
}

/// One action of a player in the current position.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ActionName {
    /// Its index, as `play` and the strategies take it.
    pub index: usize,
    /// Its name (`"card 3"`).
    pub name: String,
}

/// Where a session stands.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SessionState {
    /// The canonical game spec.
    pub spec: String,
    /// Joint actions played so far.
    pub turn: usize,
    /// Is the game over?
    pub terminal: bool,
    /// Both players' legal actions now (empty once over).
    pub actions: [Vec<ActionName>; 2],
    /// The game's view of the position, if it has one.
    pub position: Option<Position>,
    /// The tricks played so far (games with tricks).
    pub tricks: Vec<Trick>,
    /// Both players' points from the tricks won (games with tricks).
    pub points: [u32; 2],
    /// Both players' returns once the game is over (`null` before).
    pub result: Option<[f64; 2]>,
}

/// The solved stage game of the current position.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct StageView {
    /// The position's exact value to player 1 and both players' optimal (Nash) mixed
    /// strategies, by action index: `value`, `row`, `col`.
    #[serde(flatten)]
    pub solution: MixedSolution,
    /// The stage game: each joint action's successor value to player 1, one row per
    /// action of player 1.
    pub matrix: Vec<Vec<f64>>,
}

/// What a search chose in the current position.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SessionSearch {
    /// The player searched for (1 or 2).
    #[cfg_attr(target_arch = "wasm32", tsify(type = "1 | 2"))]
    pub player: u8,
    /// The action chosen under the tactic's final-move rule.
    pub action: usize,
    /// Its name.
    pub name: String,
    /// The search's report, action names as the position names them.
    #[cfg_attr(target_arch = "wasm32", tsify(type = "SearchReport"))]
    pub report: SearchReport,
}

/// A game in progress, of any game of [`GameSpec`].
pub trait GameSession {
    /// Where it stands.
    fn state(&self) -> SessionState;
    /// Plays the joint action `(a1, a2)`.
    ///
    /// # Errors
    ///
    /// When the game is over or an index is not a legal action.
    fn play(&mut self, a1: usize, a2: usize) -> Result<()>;
    /// The current position's exact value to player 1.
    ///
    /// # Errors
    ///
    /// When the game is too large to solve (the limits of [`super::exact`]).
    fn value(&mut self) -> Result<f64>;
    /// The solved stage game of the current position (`None` once over).
    ///
    /// # Errors
    ///
    /// As [`GameSession::value`].
    fn solution(&mut self) -> Result<Option<StageView>>;
    /// A search for `player` from the current position with `config`, seeded.
    ///
    /// # Errors
    ///
    /// When the game is over, or the search refuses the configuration.
    fn search(
        &self,
        player: Player,
        config: SearchConfig,
        seed: u64,
        clock: &dyn Clock,
    ) -> Result<SessionSearch>;
}

/// A session of `spec`'s game from its initial state.
pub fn new_session(spec: &GameSpec) -> Box<dyn GameSession> {
    struct Start(String);
    impl GameVisitor for Start {
        type Output = Box<dyn GameSession>;
        fn visit<G: ExactGame>(self, game: &G) -> Box<dyn GameSession> {
            Box::new(Session {
                spec: self.0,
                game: game.clone(),
                state: game.initial_state(),
                turn: 0,
                tricks: Vec::new(),
                solution: None,
            })
        }
    }
    spec.visit(Start(spec.to_string()))
}

struct Session<G: ExactGame> {
    spec: String,
    game: G,
    state: G::State,
    turn: usize,
    tricks: Vec<Trick>,
    solution: Option<ExactSolution<G::State>>,
}

impl<G: ExactGame> Session<G> {
    fn solved(&mut self) -> Result<&ExactSolution<G::State>> {
        if self.solution.is_none() {
            self.solution = Some(solve(&self.game)?);
        }
        Ok(self.solution.as_ref().expect("solved just above"))
    }

    fn over(&self) -> Result<()> {
        if self.game.is_terminal(&self.state) {
            return Err(Error::Inconsistent {
                field: "game".into(),
                rule: "is over: start a new match".into(),
            });
        }
        Ok(())
    }
}

impl<G: ExactGame> GameSession for Session<G> {
    fn state(&self) -> SessionState {
        let terminal = self.game.is_terminal(&self.state);
        let actions = Player::BOTH.map(|p| {
            if terminal {
                return Vec::new();
            }
            (0..self.game.num_actions(&self.state, p))
                .map(|index| ActionName {
                    index,
                    name: self.game.state_action_name(&self.state, p, index),
                })
                .collect()
        });
        let mut points = [0u32; 2];
        for t in &self.tricks {
            if t.winner > 0 {
                points[usize::from(t.winner - 1)] += u32::from(t.point_card);
            }
        }
        SessionState {
            spec: self.spec.clone(),
            turn: self.turn,
            terminal,
            actions,
            position: self.game.presentation().map(|p| p.position(&self.state)),
            tricks: self.tricks.clone(),
            points,
            result: terminal.then(|| self.game.rewards(&self.state)),
        }
    }

    fn play(&mut self, a1: usize, a2: usize) -> Result<()> {
        self.over()?;
        if self.turn >= MAX_TURNS {
            return Err(Error::Inconsistent {
                field: "game".into(),
                rule: format!("plays at most {MAX_TURNS} turns in a match"),
            });
        }
        for (field, a, p) in [("a1", a1, Player::One), ("a2", a2, Player::Two)] {
            let n = self.game.num_actions(&self.state, p);
            if a >= n {
                return Err(Error::Inconsistent {
                    field: field.into(),
                    rule: format!("must be a legal action index in [0, {}]", n - 1),
                });
            }
        }
        if let Some(p) = self.game.presentation() {
            self.tricks.extend(p.tricks(&self.state, a1, a2));
        }
        self.state = self.game.transition(&self.state, a1, a2);
        self.turn += 1;
        Ok(())
    }

    fn value(&mut self) -> Result<f64> {
        let state = self.state.clone();
        let game = self.game.clone();
        Ok(self.solved()?.value_of(&game, &state).unwrap_or(f64::NAN))
    }

    fn solution(&mut self) -> Result<Option<StageView>> {
        if self.game.is_terminal(&self.state) {
            return Ok(None);
        }
        let state = self.state.clone();
        let game = self.game.clone();
        let solution = self.solved()?;
        Ok(solution.table.get(&state).map(|s| StageView {
            solution: s.solution.clone(),
            matrix: solution.stage_game(&game, &state),
        }))
    }

    fn search(
        &self,
        player: Player,
        config: SearchConfig,
        seed: u64,
        clock: &dyn Clock,
    ) -> Result<SessionSearch> {
        self.over()?;
        let mut search = Search::new(self.game.clone(), self.state.clone(), config, seed)?;
        search.complete(clock)?;
        let action = search.best(player);
        let mut report = search.report();
        for p in Player::BOTH {
            for (i, name) in report.players[p.index()].actions.iter_mut().enumerate() {
                *name = self.game.state_action_name(&self.state, p, i);
            }
        }
        Ok(SessionSearch {
            player: player.number(),
            action,
            name: self.game.state_action_name(&self.state, player, action),
            report,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::search::NoClock;

    fn goofspiel(cards: u8) -> Box<dyn GameSession> {
        let spec: GameSpec = format!("goofspiel:cards={cards},returns=pd")
            .parse()
            .unwrap();
        new_session(&spec)
    }

    #[test]
    fn a_goofspiel_match_keeps_the_points_and_ends_with_the_forced_last_cards() {
        let mut m = goofspiel(3);
        let s = m.state();
        assert_eq!(s.actions[0].len(), 3);
        assert_eq!(s.actions[1][2].name, "card 3");
        // 3 against 1 for the 3, then 1 against 2 for the 2, then the forced 2 and 3.
        m.play(2, 0).unwrap();
        assert_eq!(m.state().points, [3, 0]);
        m.play(0, 0).unwrap();
        let s = m.state();
        assert!(s.terminal);
        assert_eq!(s.tricks.len(), 3);
        assert_eq!(s.points, [3, 3]);
        assert_eq!(s.result, Some([0.0, 0.0]));
        assert_eq!(m.value().unwrap(), 0.0);
        assert!(m.play(0, 0).is_err(), "a finished match refuses a move");
    }

    #[test]
    fn the_value_counts_the_points_already_won() {
        // Goofspiel(3): 1 against 3 for the 3 leaves player 1 three behind, holding 2
        // and 3 against 1 and 2 with the 2 and then the forced 1 to come. By hand, the
        // point differences still to come are [[3, 1], [2, 3]] (rows: player 1's 2 or
        // 3; columns: player 2's 1 or 2), no saddle point, worth (9 - 2) / (6 - 3) =
        // 7/3: the position is worth -3 + 7/3 = -2/3 to player 1.
        let mut m = goofspiel(3);
        m.play(0, 2).unwrap();
        assert_eq!(m.state().points, [0, 3]);
        assert!(
            (m.value().unwrap() - (-2.0 / 3.0)).abs() < 1e-12,
            "{}",
            m.value().unwrap()
        );
    }

    #[test]
    fn the_value_follows_the_position_and_illegal_moves_are_refused() {
        let mut m = goofspiel(4);
        let v0 = m.value().unwrap();
        let stage = m.solution().unwrap().unwrap();
        assert_eq!(stage.solution.value, v0);
        assert!((stage.solution.row.iter().sum::<f64>() - 1.0).abs() < 1e-9);
        assert!(m.play(4, 0).is_err());
        // Player 1 wins the 4 with the 4 against the 1: the value moves to that child's.
        let child = stage.matrix[3][0];
        m.play(3, 0).unwrap();
        assert_eq!(m.value().unwrap(), child);
        let c = crate::engine::search::SearchConfig {
            budget: crate::engine::search::Budget {
                iterations: Some(500),
                ..crate::engine::search::Budget::default()
            },
            ..crate::engine::search::SearchConfig::default()
        };
        let r = m.search(Player::Two, c, 7, &NoClock).unwrap();
        assert!(r.action < 3 && r.name.starts_with("card "));
        assert_eq!(r.report.iterations, 500);
    }
}
