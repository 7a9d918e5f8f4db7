//! Playouts: the simulation step of Algorithm 1 with the paper's fixed horizon.
//!
//! From the leaf's state `s(0)`, `K_sim - 1` joint actions are played by the playout
//! policy and the per-state rewards `R^s_i(s(k))`, `k = 0..K_sim-1`, are summed with
//! discount `gamma^k`. A terminal state is absorbing: it pays its reward for every
//! remaining step (docs/model.md, "Rewards"). The sum is normalised onto [0, 1] by the
//! game's reward bounds (item 10), so the two players' values of a constant-sum game
//! sum to 1.

use super::config::PlayoutPolicy;
use super::discount::{Discount, normalise_mean, payoff_scale};
use super::policy::{SMALL, sample};
use super::trace::PlayoutTrace;
use crate::engine::game::{MAX_ACTIONS, Player, SimultaneousGame};
use crate::engine::rng::Rng;
use crate::engine::solver;

/// Most joint actions of a stage matrix the matrix playout solves (the solver's 9 x 9).
const STAGE: usize = solver::MAX_ACTIONS * solver::MAX_ACTIONS;

/// Both players' rewards multiplied by `scale` (see [`payoff_scale`]).
#[inline(always)]
fn scaled(r: [f64; 2], scale: f64) -> [f64; 2] {
    [r[0] * scale, r[1] * scale]
}

/// Reusable buffers and precomputed weights of a playout (no allocation per playout).
#[derive(Clone, Debug)]
pub struct Playout<S> {
    policy: PlayoutPolicy,
    /// `gamma^k` for `k < K_sim`.
    weights: Vec<f64>,
    /// `sum_{j >= k} gamma^j`: what an absorbing terminal state at step `k` still earns.
    tails: Vec<f64>,
    successors: Vec<S>,
}

impl<S: Clone> Playout<S> {
    /// Precomputes the discount weights.
    pub fn new(policy: PlayoutPolicy, discount: &Discount) -> Self {
        let k = discount.horizon as usize;
        let mut weights = Vec::with_capacity(k);
        let mut g = 1.0;
        for _ in 0..k {
            weights.push(g);
            g *= discount.gamma;
        }
        let mut tails = vec![0.0; k + 1];
        for i in (0..k).rev() {
            tails[i] = tails[i + 1] + weights[i];
        }
        Playout {
            policy,
            weights,
            tails,
            successors: Vec::with_capacity(STAGE),
        }
    }

    /// Plays out from `start` and returns both players' normalised values in [0, 1];
    /// with `trace`, records what it flew there.
    pub fn run<G: SimultaneousGame<State = S>>(
        &mut self,
        game: &G,
        start: &S,
        rng: &mut Rng,
        mut trace: Option<&mut PlayoutTrace>,
    ) -> [f64; 2] {
        let horizon = self.weights.len();
        let total = self.tails[0];
        let bounds = game.reward_bounds();
        let largest = bounds
            .iter()
            .fold(0.0f64, |m, &(lo, hi)| m.max(lo.abs()).max(hi.abs()));
        // Payoffs near +-f64::MAX would overflow the discounted sum or the span, and
        // subnormal ones lose bits: both are summed scaled by an exact power of two (1
        // for every ordinary game, which then keeps its bits).
        let scale = payoff_scale(largest, total);
        let mut acc = [0.0f64; 2];
        let mut state = start.clone();
        let mut rewards = scaled(game.state_rewards(&state), scale);
        for k in 0..horizon {
            if let Some(t) = trace.as_deref_mut() {
                t.rewards.push(rewards.map(|r| r / scale));
            }
            if game.is_terminal(&state) {
                acc[0] += self.tails[k] * rewards[0];
                acc[1] += self.tails[k] * rewards[1];
                if let Some(t) = trace.as_deref_mut() {
                    t.terminal_at = Some(k as u32);
                }
                break;
            }
            acc[0] += self.weights[k] * rewards[0];
            acc[1] += self.weights[k] * rewards[1];
            if k + 1 == horizon {
                break;
            }
            let (next, r, joint) = self.advance(game, &state, rng);
            if let Some(t) = trace.as_deref_mut() {
                t.actions.push(joint);
            }
            state = next;
            rewards = scaled(r, scale);
        }
        let value = [0, 1].map(|p| {
            let (lo, hi) = bounds[p];
            let v = normalise_mean(acc[p] / total, lo * scale, hi * scale).clamp(0.0, 1.0);
            // Only a game whose rewards are not finite gets here; a NaN value would
            // reach the selection policies.
            if v.is_nan() { 0.5 } else { v }
        });
        if let Some(t) = trace {
            t.horizon = horizon as u32;
            t.discounted = acc.map(|a| a / scale);
            t.value = value;
        }
        value
    }

    /// One playout step: the next state, its rewards and the joint action flown.
    fn advance<G: SimultaneousGame<State = S>>(
        &mut self,
        game: &G,
        s: &S,
        rng: &mut Rng,
    ) -> (S, [f64; 2], [usize; 2]) {
        // Clamped as the search clamps a node's counts, so that no array is overrun.
        let n1 = game.num_actions(s, Player::One).clamp(1, MAX_ACTIONS);
        let n2 = game.num_actions(s, Player::Two).clamp(1, MAX_ACTIONS);
        // A search refuses the matrix playout at a root beyond the solver; a deeper
        // state beyond it (a game may have one) is played at random.
        let solvable = n1 <= solver::MAX_ACTIONS && n2 <= solver::MAX_ACTIONS;
        let (a1, a2) = match self.policy {
            PlayoutPolicy::Random => random_actions(n1, n2, rng),
            PlayoutPolicy::Greedy => (
                greedy(game, s, Player::One, n1, n2, &mut self.successors, rng),
                greedy(game, s, Player::Two, n2, n1, &mut self.successors, rng),
            ),
            PlayoutPolicy::EpsilonGreedy { epsilon } => {
                let pick = |p: Player, n: usize, m: usize, buf: &mut Vec<S>, rng: &mut Rng| {
                    if rng.chance(epsilon) {
                        rng.below(n as u32) as usize
                    } else {
                        greedy(game, s, p, n, m, buf, rng)
                    }
                };
                let a1 = pick(Player::One, n1, n2, &mut self.successors, rng);
                let a2 = pick(Player::Two, n2, n1, &mut self.successors, rng);
                (a1, a2)
            }
            PlayoutPolicy::Matrix => {
                // The nine successors serve both the matrix and the next state.
                self.successors.clear();
                if solvable {
                    game.successors_into(s, &mut self.successors);
                }
                if self.successors.len() == n1 * n2 {
                    let mut r = [[0.0f64; STAGE]; 2];
                    for (i, next) in self.successors.iter().enumerate() {
                        let x = game.state_rewards(next);
                        r[0][i] = x[0];
                        r[1][i] = x[1];
                    }
                    let (a1, a2) = matrix_actions(game, &r, n1, n2, rng);
                    let i = a1 * n2 + a2;
                    return (self.successors[i].clone(), [r[0][i], r[1][i]], [a1, a2]);
                }
                random_actions(n1, n2, rng)
            }
        };
        let next = game.transition(s, a1, a2);
        let r = game.state_rewards(&next);
        (next, r, [a1, a2])
    }
}

/// Both players' actions uniformly at random.
#[inline(always)]
fn random_actions(n1: usize, n2: usize, rng: &mut Rng) -> (usize, usize) {
    (rng.below(n1 as u32) as usize, rng.below(n2 as u32) as usize)
}

/// Both players' actions sampled from the maxmin strategies of their one-step payoff
/// matrices (`r[p][a1 * n2 + a2]`).
fn matrix_actions<G: SimultaneousGame>(
    game: &G,
    r: &[[f64; STAGE]; 2],
    n1: usize,
    n2: usize,
    rng: &mut Rng,
) -> (usize, usize) {
    let m = n1 * n2;
    let (x, y) = if game.is_constant_sum() {
        // One solve: the column player's minmax strategy of player 1's matrix is player
        // 2's maxmin strategy of its own (constant minus the transpose).
        match solver::solve(&r[0][..m], n1, n2) {
            Ok(sol) => (sol.row, sol.col),
            Err(_) => (solver::Strategy::uniform(n1), solver::Strategy::uniform(n2)),
        }
    } else {
        let mut t = [0.0f64; STAGE];
        for a1 in 0..n1 {
            for a2 in 0..n2 {
                t[a2 * n1 + a1] = r[1][a1 * n2 + a2];
            }
        }
        let x = solver::solve(&r[0][..m], n1, n2).map(|s| s.row);
        let y = solver::solve(&t[..m], n2, n1).map(|s| s.row);
        (
            x.unwrap_or_else(|_| solver::Strategy::uniform(n1)),
            y.unwrap_or_else(|_| solver::Strategy::uniform(n2)),
        )
    };
    (sample(x.as_slice(), rng), sample(y.as_slice(), rng))
}

/// The greedy action of `p` (`n` own actions, `m` of the other): best own reward one
/// step ahead with the other held still, or averaged over the other's actions where
/// the game has no notion of holding still. Ties are broken at random.
fn greedy<G: SimultaneousGame>(
    game: &G,
    s: &G::State,
    p: Player,
    n: usize,
    m: usize,
    buf: &mut Vec<G::State>,
    rng: &mut Rng,
) -> usize {
    // A small game zeroes only a 9-wide array; the wide one is made only when needed.
    let mut small = [0.0f64; SMALL];
    let mut wide;
    let scores = if n <= SMALL {
        &mut small[..n]
    } else {
        wide = [0.0f64; MAX_ACTIONS];
        &mut wide[..n.min(MAX_ACTIONS)]
    };
    fill_greedy(game, s, p, scores.len(), m, buf, scores);
    rng.argmax_tie_random(scores)
}

/// Each of `p`'s `n` actions' greedy score into `scores`.
fn fill_greedy<G: SimultaneousGame>(
    game: &G,
    s: &G::State,
    p: Player,
    n: usize,
    m: usize,
    buf: &mut Vec<G::State>,
    scores: &mut [f64],
) {
    let mut averaged = false;
    for (a, score) in scores.iter_mut().enumerate() {
        match game.unilateral(s, p, a) {
            Some(next) => *score = game.state_rewards(&next)[p.index()],
            None => {
                averaged = true;
                break;
            }
        }
    }
    if averaged {
        buf.clear();
        game.successors_into(s, buf);
        for (a, score) in scores.iter_mut().enumerate() {
            let mut total = 0.0;
            for b in 0..m {
                let i = match p {
                    Player::One => a * m + b,
                    Player::Two => b * n + a,
                };
                // Only a game whose counts break its contract has fewer successors.
                if let Some(next) = buf.get(i) {
                    total += game.state_rewards(next)[p.index()];
                }
            }
            *score = total / m as f64;
        }
    }
}
