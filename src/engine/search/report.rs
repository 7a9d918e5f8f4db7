//! Root statistics, final move selection and the search report.

use serde::{Deserialize, Serialize};

use super::config::{FinalMove, SearchConfig, SelectionPolicy};
use super::policy::{Marginal, sample, sampling_distribution};
use crate::engine::game::{MAX_ACTIONS, Player, SimultaneousGame};
use crate::engine::rng::Rng;
use crate::engine::solver;
use crate::error::{Error, Result};

/// Most visits or iterations statistics from outside may count, and what a merge of
/// them may add up to: 2^53 - 1, exact as a JS number (a count above it could not be
/// given back to JS).
pub const MAX_COUNT: u64 = (1 << 53) - 1;

/// The rule of a count from outside.
const COUNT_RULE: &str = "must be an integer in [0, 2^53 - 1]";

/// A count from outside, checked against [`MAX_COUNT`].
fn check_count(field: impl Into<String>, v: u64) -> Result<()> {
    if v > MAX_COUNT {
        return Err(Error::range(field, v as f64, COUNT_RULE));
    }
    Ok(())
}

/// The sum of two counts of a merge, refused when it passes [`MAX_COUNT`].
fn merged_count(field: impl Into<String>, a: u64, b: u64) -> Result<u64> {
    match a.checked_add(b) {
        Some(s) if s <= MAX_COUNT => Ok(s),
        _ => Err(Error::range(
            field,
            a as f64 + b as f64,
            "the merged count must stay within 2^53 - 1 (exact as a JS number)",
        )),
    }
}

/// The root's statistics: what final move selection needs, and what independent
/// searches (root parallelism) merge by adding.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct RootStats {
    /// Number of actions of each player.
    pub actions: [usize; 2],
    /// Visits of the root.
    pub visits: u64,
    /// Sums of both players' normalised rewards at the root.
    pub value: [f64; 2],
    /// Each player's marginal statistics per action.
    pub marginals: [Vec<Marginal>; 2],
    /// Visits of each joint-action child, row-major (`a1 * n2 + a2`).
    pub joint_visits: Vec<u64>,
    /// Reward sums `[Q_1, Q_2]` of each joint-action child.
    pub joint_value: Vec<[f64; 2]>,
}

impl RootStats {
    /// Checks statistics that came from outside (JS, a file): action counts in
    /// `[0, 9]`, every list as long as they say, visits within 2^53 (so sums cannot
    /// overflow) and finite sums.
    pub fn validate(&self) -> Result<()> {
        let [n1, n2] = self.actions;
        for (p, &n) in self.actions.iter().enumerate() {
            if n > MAX_ACTIONS {
                return Err(Error::range(
                    format!("actions[{p}]"),
                    n as f64,
                    format!("must be an integer in [0, {MAX_ACTIONS}]"),
                ));
            }
            if self.marginals[p].len() != n {
                return Err(Error::Inconsistent {
                    field: format!("marginals[{p}]"),
                    rule: format!("must have actions[{p}] = {n} entries"),
                });
            }
        }
        for (name, len) in [
            ("jointVisits", self.joint_visits.len()),
            ("jointValue", self.joint_value.len()),
        ] {
            if len != n1 * n2 {
                return Err(Error::Inconsistent {
                    field: name.into(),
                    rule: format!("must have actions[0] x actions[1] = {} entries", n1 * n2),
                });
            }
        }
        let visits = core::iter::once(("visits".to_string(), self.visits))
            .chain(
                self.joint_visits
                    .iter()
                    .enumerate()
                    .map(|(j, &v)| (format!("jointVisits[{j}]"), v)),
            )
            .chain(self.marginals.iter().enumerate().flat_map(|(p, m)| {
                m.iter()
                    .enumerate()
                    .map(move |(a, x)| (format!("marginals[{p}][{a}].visits"), x.visits))
            }));
        for (field, v) in visits {
            check_count(field, v)?;
        }
        let sums = self
            .value
            .iter()
            .chain(self.joint_value.iter().flatten())
            .chain(
                self.marginals
                    .iter()
                    .flatten()
                    .flat_map(|x| [&x.sum, &x.sum_sq, &x.score, &x.average]),
            );
        if let Some(x) = sums.into_iter().find(|x| !x.is_finite()) {
            return Err(Error::range(
                "value",
                *x,
                "every sum must be a finite number",
            ));
        }
        Ok(())
    }

    /// Adds another search's root statistics (same root, same action sets). Refused,
    /// before anything is added, when a count would pass [`MAX_COUNT`].
    pub fn merge(&mut self, other: &RootStats) -> Result<()> {
        if self.actions != other.actions
            || self.marginals[0].len() != other.marginals[0].len()
            || self.marginals[1].len() != other.marginals[1].len()
            || self.joint_visits.len() != other.joint_visits.len()
            || self.joint_value.len() != other.joint_value.len()
        {
            return Err(Error::Inconsistent {
                field: "merge".into(),
                rule: format!(
                    "root statistics must have the same action sets ({:?} vs {:?})",
                    self.actions, other.actions
                ),
            });
        }
        let visits = merged_count("visits", self.visits, other.visits)?;
        for (j, (a, b)) in self
            .joint_visits
            .iter()
            .zip(&other.joint_visits)
            .enumerate()
        {
            merged_count(format!("jointVisits[{j}]"), *a, *b)?;
        }
        for p in 0..2 {
            for (a, (x, y)) in self.marginals[p]
                .iter()
                .zip(&other.marginals[p])
                .enumerate()
            {
                merged_count(format!("marginals[{p}][{a}].visits"), x.visits, y.visits)?;
            }
        }
        self.visits = visits;
        self.value[0] += other.value[0];
        self.value[1] += other.value[1];
        for p in 0..2 {
            for (a, b) in self.marginals[p].iter_mut().zip(&other.marginals[p]) {
                a.merge(b);
            }
        }
        for (a, b) in self.joint_visits.iter_mut().zip(&other.joint_visits) {
            *a = a.saturating_add(*b);
        }
        for (a, b) in self.joint_value.iter_mut().zip(&other.joint_value) {
            a[0] += b[0];
            a[1] += b[1];
        }
        Ok(())
    }

    /// `player`'s mean value of each joint action, rows its own actions and columns the
    /// other's; an unvisited joint action gets the root's mean (a neutral guess).
    pub fn value_matrix(&self, player: Player) -> Vec<Vec<f64>> {
        let [n1, n2] = self.actions;
        let p = player.index();
        let neutral = if self.visits > 0 {
            self.value[p] / self.visits as f64
        } else {
            0.5
        };
        let cell = |a1: usize, a2: usize| {
            let j = a1 * n2 + a2;
            let v = self.joint_visits[j];
            if v > 0 {
                self.joint_value[j][p] / v as f64
            } else {
                neutral
            }
        };
        match player {
            Player::One => (0..n1)
                .map(|a| (0..n2).map(|b| cell(a, b)).collect())
                .collect(),
            Player::Two => (0..n2)
                .map(|a| (0..n1).map(|b| cell(b, a)).collect())
                .collect(),
        }
    }

    /// The Nash solution of player 1's root value matrix.
    pub fn nash(&self) -> Option<solver::Solution> {
        solver::solve_rows(&self.value_matrix(Player::One)).ok()
    }

    /// The Nash solution of player 1's value matrix, as reported.
    pub fn nash_report(&self) -> Option<NashReport> {
        self.nash().map(|s| s.to_mixed())
    }

    /// Visits of each joint action, rows player 1's actions.
    pub fn visit_rows(&self) -> Vec<Vec<u64>> {
        let [n1, n2] = self.actions;
        (0..n1)
            .map(|a| (0..n2).map(|b| self.joint_visits[a * n2 + b]).collect())
            .collect()
    }

    /// The distribution `player`'s final move is drawn from under `config`'s rule (one-hot
    /// or uniform over ties for the deterministic rules), and whether robust-max's
    /// condition holds.
    pub fn final_distribution(&self, player: Player, config: &SearchConfig) -> (Vec<f64>, bool) {
        let m = &self.marginals[player.index()];
        let k = m.len();
        if k == 0 {
            return (Vec::new(), true);
        }
        let visited = m.iter().any(|x| x.visits > 0);
        let uniform_over = |mask: &[bool]| {
            let c = mask.iter().filter(|&&b| b).count();
            if c == 0 {
                vec![1.0 / k as f64; k]
            } else {
                mask.iter()
                    .map(|&b| if b { 1.0 / c as f64 } else { 0.0 })
                    .collect()
            }
        };
        let argmax = |score: &dyn Fn(&Marginal) -> f64| {
            let scores: Vec<f64> = m
                .iter()
                .map(|x| {
                    if x.visits > 0 {
                        score(x)
                    } else {
                        f64::NEG_INFINITY
                    }
                })
                .collect();
            let best = scores.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            scores
                .iter()
                .map(|&s| s == best && s > f64::NEG_INFINITY)
                .collect::<Vec<bool>>()
        };
        if !visited {
            return (vec![1.0 / k as f64; k], true);
        }
        let by_mean = || argmax(&|x: &Marginal| x.mean());
        let by_visits = || argmax(&|x: &Marginal| x.visits as f64);
        match config.final_move {
            FinalMove::Max => (uniform_over(&by_mean()), true),
            FinalMove::Robust => (uniform_over(&by_visits()), true),
            FinalMove::RobustMax => {
                let (a, b) = (by_mean(), by_visits());
                let both: Vec<bool> = a.iter().zip(&b).map(|(x, y)| *x && *y).collect();
                if both.iter().any(|&x| x) {
                    (uniform_over(&both), true)
                } else {
                    (uniform_over(&b), false)
                }
            }
            FinalMove::Secure { a } => (
                uniform_over(&argmax(&|x: &Marginal| {
                    x.mean() - a / (x.visits as f64).sqrt()
                })),
                true,
            ),
            FinalMove::Mixed => {
                let mut p = vec![0.0; k];
                match config.policy {
                    SelectionPolicy::Exp3 { gamma } => {
                        // Remove the expected exploration samples (gamma / K of all visits).
                        let n: u64 = m.iter().map(|x| x.visits).sum();
                        let explore = gamma * n as f64 / k as f64;
                        for (o, x) in p.iter_mut().zip(m) {
                            *o = (x.visits as f64 - explore).max(0.0);
                        }
                    }
                    SelectionPolicy::RegretMatching { .. } => {
                        for (o, x) in p.iter_mut().zip(m) {
                            *o = x.average;
                        }
                    }
                    _ => {
                        let mut probs = [0.0f64; MAX_ACTIONS];
                        sampling_distribution(&config.policy, m, &mut probs[..k]);
                        p.copy_from_slice(&probs[..k]);
                    }
                }
                let total: f64 = p.iter().sum();
                if total > 0.0 {
                    p.iter_mut().for_each(|x| *x /= total);
                    (p, true)
                } else {
                    (uniform_over(&by_visits()), true)
                }
            }
            FinalMove::Nash => match solver::solve_rows(&self.value_matrix(player)) {
                Ok(sol) => (sol.row.as_slice().to_vec(), true),
                Err(_) => (uniform_over(&by_visits()), true),
            },
        }
    }
}

/// Draws `player`'s final move from the root statistics.
pub fn choose(stats: &RootStats, player: Player, config: &SearchConfig, rng: &mut Rng) -> usize {
    let (p, _) = stats.final_distribution(player, config);
    if p.is_empty() { 0 } else { sample(&p, rng) }
}

/// One player's view of the root.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct PlayerReport {
    /// Action names.
    pub actions: Vec<String>,
    /// Marginal visits `n_ij`.
    pub visits: Vec<u64>,
    /// Marginal means `q_ij` (normalised rewards in [0, 1]; 0 when unvisited).
    pub mean: Vec<f64>,
    /// Probability of each action under the final-move rule.
    pub probabilities: Vec<f64>,
}

/// The Nash solution of the root value matrix (value for player 1, normalised).
pub type NashReport = solver::MixedSolution;

/// What a search found: per-player marginals, the root value matrix and its Nash
/// strategy, and the search's size.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct SearchReport {
    /// Iterations run.
    pub iterations: u64,
    /// Nodes below the root.
    pub nodes: u64,
    /// Deepest node below the root.
    pub max_depth: u32,
    /// Selection policy name.
    pub policy: String,
    /// Final-move rule name.
    pub final_move: String,
    /// Player 1 and player 2.
    pub players: [PlayerReport; 2],
    /// Player 1's mean value of each joint action (rows its actions).
    pub root_matrix: Vec<Vec<f64>>,
    /// Visits of each joint action (rows player 1's actions).
    pub root_visits: Vec<Vec<u64>>,
    /// Nash solution of the root matrix.
    pub nash: Option<NashReport>,
    /// Most visited joint actions from the root down.
    pub principal_line: Vec<[usize; 2]>,
    /// Whether robust-max's condition held for each player (always true for other rules).
    pub settled: [bool; 2],
    /// True when the search's memory ceiling stopped its tree's growth (of any of the
    /// merged searches).
    #[serde(default)]
    pub ceiling_reached: bool,
    /// The mergeable statistics everything above is computed from.
    pub stats: RootStats,
}

impl SearchReport {
    /// Checks a report that came from outside (its statistics and that each player's
    /// action names match them), as any other input.
    pub fn validate(&self) -> Result<()> {
        self.stats.validate().map_err(|e| e.within("stats"))?;
        check_count("iterations", self.iterations)?;
        check_count("nodes", self.nodes)?;
        for (r, row) in self.root_visits.iter().enumerate() {
            for (c, &v) in row.iter().enumerate() {
                check_count(format!("rootVisits[{r}][{c}]"), v)?;
            }
        }
        for p in 0..2 {
            for (a, &v) in self.players[p].visits.iter().enumerate() {
                check_count(format!("players[{p}].visits[{a}]"), v)?;
            }
            if self.players[p].actions.len() != self.stats.actions[p] {
                return Err(Error::Inconsistent {
                    field: format!("players[{p}].actions"),
                    rule: format!(
                        "must have stats.actions[{p}] = {} names",
                        self.stats.actions[p]
                    ),
                });
            }
        }
        Ok(())
    }

    /// Builds the report views from root statistics.
    pub fn new<G: SimultaneousGame>(
        game: &G,
        stats: RootStats,
        config: &SearchConfig,
        iterations: u64,
        nodes: u64,
        max_depth: u32,
        principal_line: Vec<[usize; 2]>,
    ) -> SearchReport {
        let names: [Vec<String>; 2] = [0, 1].map(|p| {
            let player = Player::BOTH[p];
            (0..stats.actions[p])
                .map(|a| game.action_name(player, a))
                .collect()
        });
        Self::from_parts(
            names,
            stats,
            config,
            iterations,
            nodes,
            max_depth,
            principal_line,
        )
    }

    fn from_parts(
        names: [Vec<String>; 2],
        stats: RootStats,
        config: &SearchConfig,
        iterations: u64,
        nodes: u64,
        max_depth: u32,
        principal_line: Vec<[usize; 2]>,
    ) -> SearchReport {
        let mut settled = [true; 2];
        let players = [0, 1].map(|p| {
            let (probabilities, ok) = stats.final_distribution(Player::BOTH[p], config);
            settled[p] = ok;
            let m = &stats.marginals[p];
            PlayerReport {
                actions: names[p].clone(),
                visits: m.iter().map(|x| x.visits).collect(),
                mean: m.iter().map(Marginal::mean).collect(),
                probabilities,
            }
        });
        let [n1, n2] = stats.actions;
        let root_visits = stats.visit_rows();
        let nash = stats.nash_report();
        SearchReport {
            iterations,
            nodes,
            max_depth,
            policy: config.policy.name().into(),
            final_move: config.final_move.name().into(),
            players,
            root_matrix: if n1 * n2 > 0 {
                stats.value_matrix(Player::One)
            } else {
                Vec::new()
            },
            root_visits,
            nash,
            principal_line,
            settled,
            ceiling_reached: false,
            stats,
        }
    }

    /// Merges another search's report of the same root (root parallelism): statistics
    /// add, sizes add, the principal line of the larger search is kept, and every view
    /// is recomputed under `config`.
    pub fn merge(&mut self, other: &SearchReport, config: &SearchConfig) -> Result<()> {
        let iterations = merged_count("iterations", self.iterations, other.iterations)?;
        let nodes = merged_count("nodes", self.nodes, other.nodes)?;
        let mut stats = self.stats.clone();
        stats.merge(&other.stats).map_err(|e| e.within("stats"))?;
        let line = if other.iterations > self.iterations {
            other.principal_line.clone()
        } else {
            self.principal_line.clone()
        };
        let names = [
            self.players[0].actions.clone(),
            self.players[1].actions.clone(),
        ];
        let ceiling_reached = self.ceiling_reached || other.ceiling_reached;
        *self = Self::from_parts(
            names,
            stats,
            config,
            iterations,
            nodes,
            self.max_depth.max(other.max_depth),
            line,
        );
        self.ceiling_reached = ceiling_reached;
        Ok(())
    }
}
