//! The standard simultaneous-move benchmark games of the SM-MCTS literature (Lisý et
//! al. 2013, Bošanský et al. 2016, Tak et al. 2014), each a [`SimultaneousGame`], and
//! their exact solution: biased rock-paper-scissors and any matrix game
//! ([`matrix`]), Oshi-Zumo ([`oshi_zumo`]), Goofspiel ([`goofspiel`]) and random games
//! ([`random`]); a game is named by a spec string ([`spec`]) and solved by backward
//! induction, its strategies measured by best response ([`exact`]), searched
//! ([`searched`]) and played turn by turn ([`session`]); [`tasks`] composes them for a
//! spec, for the CLI and the browser alike. The rules and their sources are in
//! `docs/games.md`.

use std::hash::Hash;

use crate::engine::game::{Player, SimultaneousGame};

pub mod exact;
pub mod goofspiel;
pub mod matrix;
pub mod matrix_search;
pub mod oshi_zumo;
pub mod random;
pub mod searched;
pub mod session;
pub mod spec;
pub mod tasks;

pub use exact::{ExactSolution, NashConv, nash_conv, solve};
pub use goofspiel::{Goofspiel, GoofspielReturns};
pub use oshi_zumo::{OshiZumo, OshiZumoUtility};
pub use random::RandomGame;
pub use session::{GameSession, Position, Trick};
pub use spec::GameSpec;

/// Most actions of one player in any game of this group (Oshi-Zumo's 64 bids of 63
/// coins and a minimum bid of 0): the search's own per-player limit, so that every
/// game accepted here can be searched.
pub const MAX_GAME_ACTIONS: usize = crate::engine::game::MAX_ACTIONS;

/// A game that can be solved exactly: it has an initial state, and states can key a
/// transposition table (equal states have equal subgames); it can be copied into a
/// search ([`searched`]) or a session ([`session`], which owns it: `'static`).
pub trait ExactGame: SimultaneousGame<State: Hash + Eq> + Clone + 'static {
    /// The state the game starts in.
    fn initial_state(&self) -> Self::State;

    /// The name of `player`'s action `action` in `state` (`"bid 3"`, `"card 5"`):
    /// what an index means can depend on the state (a hand of cards).
    fn state_action_name(&self, state: &Self::State, player: Player, action: usize) -> String {
        let _ = state;
        self.action_name(player, action)
    }

    /// How a person is shown the game beyond its actions, for games that have such a
    /// view ([`Presentation`]); `None` (the default) for the others. An optional part,
    /// as OpenSpiel's observers, so the trait every game implements stays about play.
    fn presentation(&self) -> Option<&dyn Presentation<Self::State>> {
        None
    }
}

/// What a person sees of a game beyond its actions (Goofspiel's cards), for the
/// browser's match ([`session`]).
pub trait Presentation<S> {
    /// What a person sees of `state` beyond the actions (Goofspiel: the point card
    /// up, both hands).
    fn position(&self, state: &S) -> Position;

    /// The tricks that the joint action `(a1, a2)` plays from `state` (Goofspiel: one
    /// point card and both bids, two when the forced last cards follow).
    fn tricks(&self, state: &S, a1: usize, a2: usize) -> Vec<Trick>;
}

/// Something to do with a game of any type (the spec's dispatch, [`GameSpec::visit`]).
pub trait GameVisitor {
    /// What it gives back.
    type Output;
    /// Does it with `game`.
    fn visit<G: ExactGame>(self, game: &G) -> Self::Output;
}
