//! Decoupled selection: one player's bandit over its marginal statistics at a node.

use serde::{Deserialize, Serialize};

use super::config::SelectionPolicy;
use crate::engine::game::MAX_ACTIONS;
use crate::engine::rng::Rng;

/// One player's statistics of one action at one node: the paper's `n_ij` and
/// `q_ij = sum / n_ij`, plus what UCB1-Tuned, EXP3 and regret matching keep.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Marginal {
    /// Visits `n_ij`.
    pub visits: u64,
    /// Sum of the normalised rewards backed up through this action.
    pub sum: f64,
    /// Sum of their squares (UCB1-Tuned's variance).
    pub sum_sq: f64,
    /// EXP3: importance-weighted reward sum `S_j`; regret matching: cumulative regret.
    pub score: f64,
    /// Regret matching: cumulative probability of the regret-matching strategy (its
    /// average strategy, without the exploration mix).
    pub average: f64,
}

impl Marginal {
    /// The mean `q_ij` (0 when unvisited).
    #[inline]
    pub fn mean(&self) -> f64 {
        if self.visits == 0 {
            0.0
        } else {
            self.sum / self.visits as f64
        }
    }

    /// Adds another search's statistics (root-parallel merge).
    pub fn merge(&mut self, o: &Marginal) {
        self.visits = self.visits.saturating_add(o.visits);
        self.sum += o.sum;
        self.sum_sq += o.sum_sq;
        self.score += o.score;
        self.average += o.average;
    }
}

/// Chooses an action from `m` (one player's marginals at a node) and returns it with
/// the probability it had of being chosen (1 for deterministic policies; needed by
/// EXP3's and regret matching's importance weights). With `chose_among`, the scores
/// the choice was made on are written there: UCB's indices (infinite for an untried
/// action, which is tried first), Thompson's Beta draws, EXP3's or regret matching's
/// sampling probabilities.
pub fn select(
    policy: &SelectionPolicy,
    m: &[Marginal],
    rng: &mut Rng,
    chose_among: Option<&mut [f64]>,
) -> (usize, f64) {
    if m.len() <= SMALL {
        select_sized::<SMALL>(policy, m, rng, chose_among)
    } else {
        select_sized::<MAX_ACTIONS>(policy, m, rng, chose_among)
    }
}

/// The size of the stack arrays of small games (the dogfight's 3 actions, a matrix
/// game's 9): their selections and backups build and zero arrays of this size, not of
/// [`MAX_ACTIONS`] (512 bytes each).
pub(super) const SMALL: usize = crate::engine::solver::MAX_ACTIONS;

/// [`select`] with its scores in an array of `N` (at least `m.len()`).
#[inline(always)]
fn select_sized<const N: usize>(
    policy: &SelectionPolicy,
    m: &[Marginal],
    rng: &mut Rng,
    chose_among: Option<&mut [f64]>,
) -> (usize, f64) {
    let k = m.len().min(N);
    let m = &m[..k];
    let mut scores = [0.0f64; N];
    let scores = &mut scores[..k];
    let choice = match *policy {
        SelectionPolicy::Ucb1 { c, ties } | SelectionPolicy::Ucb1Tuned { c, ties } => {
            let tuned = matches!(policy, SelectionPolicy::Ucb1Tuned { .. });
            let index = |x: &Marginal, ln_n: f64| {
                let [q, bonus, _] = ucb_terms(c, tuned, x, ln_n);
                q + bonus
            };
            if let Some(a) = untried(m, rng) {
                // Only a trace needs the other indices here: untraced, this stays cheap.
                if let Some(out) = chose_among {
                    let ln_n = libm::log(passes(m) as f64);
                    for (o, x) in out.iter_mut().zip(m) {
                        *o = if x.visits == 0 {
                            f64::INFINITY
                        } else {
                            index(x, ln_n)
                        };
                    }
                }
                return (a, 1.0);
            }
            let ln_n = libm::log(passes(m) as f64);
            for (s, x) in scores.iter_mut().zip(m) {
                *s = index(x, ln_n);
            }
            // Without a window, the exact ties and the draws the paper's results have.
            let a = if ties > 0.0 {
                rng.argmax_within(scores, ties)
            } else {
                rng.argmax_tie_random(scores)
            };
            (a, 1.0)
        }
        SelectionPolicy::Thompson { c1, c2 } => {
            for (s, x) in scores.iter_mut().zip(m) {
                let [a, b] = beta_parameters(c1, c2, x);
                *s = beta(rng, a, b);
            }
            (rng.argmax_tie_random(scores), 1.0)
        }
        SelectionPolicy::Exp3 { .. } | SelectionPolicy::RegretMatching { .. } => {
            sampling_distribution(policy, m, scores);
            let a = sample(scores, rng);
            (a, scores[a])
        }
    };
    if let Some(out) = chose_among {
        out[..k].copy_from_slice(scores);
    }
    choice
}

/// Iterations that chose among `m`: one player's marginal visits summed (the same for
/// both players at a node).
#[inline]
pub fn passes(m: &[Marginal]) -> u64 {
    m.iter().map(|x| x.visits).sum()
}

/// UCB's terms of a visited action, `ln_n` the log of the node's passes: the mean
/// `q_ij`, the exploration bonus (UCB1: `c sqrt(ln n / n_ij)`; UCB1-Tuned:
/// `c sqrt(ln n / n_ij min(1/4, V_ij))`) and UCB1-Tuned's variance bound `V_ij` (NaN
/// for UCB1). The index is mean + bonus.
#[inline(always)]
fn ucb_terms(c: f64, tuned: bool, x: &Marginal, ln_n: f64) -> [f64; 3] {
    let nj = x.visits as f64;
    let q = x.sum / nj;
    if tuned {
        let var = (x.sum_sq / nj - q * q).max(0.0) + (2.0 * ln_n / nj).sqrt();
        [q, c * (ln_n / nj * var.min(0.25)).sqrt(), var]
    } else {
        [q, c * (ln_n / nj).sqrt(), f64::NAN]
    }
}

/// Thompson sampling's Beta(alpha, beta) of an action: prior `(c1, c2)` plus its
/// rewards read as successes and failures.
#[inline(always)]
fn beta_parameters(c1: f64, c2: f64, x: &Marginal) -> [f64; 2] {
    let nj = x.visits as f64;
    let q = x.mean();
    [c1 + q * nj, c2 + (1.0 - q) * nj]
}

/// One action of one player at a node, as the selection policy sees it. Fields a
/// policy does not keep are `None`.
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct ActionTerms {
    /// Marginal visits `n_ij`.
    pub visits: u64,
    /// Marginal mean `q_ij` (0 when unvisited).
    pub mean: f64,
    /// The policy's score of the action: UCB's index (mean + exploration; `None` for an
    /// untried action, whose index is infinite: it is tried first), Thompson's Beta
    /// mean (its draw is random), EXP3's or regret matching's sampling probability.
    pub score: Option<f64>,
    /// UCB1 and UCB1-Tuned: the exploration bonus.
    pub exploration: Option<f64>,
    /// UCB1-Tuned: the variance bound `V_ij` (the bonus uses `min(1/4, V_ij)`).
    pub variance: Option<f64>,
    /// Thompson: Beta's alpha.
    pub alpha: Option<f64>,
    /// Thompson: Beta's beta.
    pub beta: Option<f64>,
    /// EXP3: the importance-weighted reward sum `S_j` (weight `exp(gamma / K S_j)`).
    pub weight: Option<f64>,
    /// Regret matching: the cumulative (clipped) regret.
    pub regret: Option<f64>,
    /// EXP3 and regret matching: the probability of choosing the action now.
    pub probability: Option<f64>,
    /// Regret matching: the average strategy's share of the action.
    pub average: Option<f64>,
}

/// Every action's terms under `policy` at one node, as [`select`] computes them.
pub fn action_terms(policy: &SelectionPolicy, m: &[Marginal]) -> Vec<ActionTerms> {
    let k = m.len();
    let mut probs = [0.0f64; MAX_ACTIONS];
    let sampled = matches!(
        policy,
        SelectionPolicy::Exp3 { .. } | SelectionPolicy::RegretMatching { .. }
    );
    if sampled {
        sampling_distribution(policy, m, &mut probs[..k]);
    }
    let ln_n = libm::log(passes(m) as f64);
    let averages: f64 = m.iter().map(|x| x.average).sum();
    m.iter()
        .enumerate()
        .map(|(j, x)| {
            let mut t = ActionTerms {
                visits: x.visits,
                mean: x.mean(),
                score: None,
                exploration: None,
                variance: None,
                alpha: None,
                beta: None,
                weight: None,
                regret: None,
                probability: None,
                average: None,
            };
            match *policy {
                SelectionPolicy::Ucb1 { c, .. } | SelectionPolicy::Ucb1Tuned { c, .. } => {
                    let tuned = matches!(policy, SelectionPolicy::Ucb1Tuned { .. });
                    if x.visits > 0 {
                        let [q, bonus, var] = ucb_terms(c, tuned, x, ln_n);
                        t.score = Some(q + bonus);
                        t.exploration = Some(bonus);
                        t.variance = tuned.then_some(var);
                    }
                }
                SelectionPolicy::Thompson { c1, c2 } => {
                    let [a, b] = beta_parameters(c1, c2, x);
                    t.alpha = Some(a);
                    t.beta = Some(b);
                    t.score = Some(a / (a + b));
                }
                SelectionPolicy::Exp3 { .. } => {
                    t.weight = Some(x.score);
                    t.probability = Some(probs[j]);
                    t.score = t.probability;
                }
                SelectionPolicy::RegretMatching { .. } => {
                    t.regret = Some(x.score);
                    t.probability = Some(probs[j]);
                    t.score = t.probability;
                    t.average = Some(if averages > 0.0 {
                        x.average / averages
                    } else {
                        1.0 / k as f64
                    });
                }
            }
            t
        })
        .collect()
}

/// Backs up reward `r` (in [0, 1]) of action `a`, chosen with probability `p`.
#[inline]
pub fn update(policy: &SelectionPolicy, m: &mut [Marginal], a: usize, p: f64, r: f64) {
    if !matches!(
        policy,
        SelectionPolicy::Exp3 { .. } | SelectionPolicy::RegretMatching { .. }
    ) {
        // UCB and Thompson keep only the sums.
        let x = &mut m[a];
        x.visits += 1;
        x.sum += r;
        x.sum_sq += r * r;
        return;
    }
    if m.len() <= SMALL {
        update_sampled::<SMALL>(policy, m, a, p, r);
    } else {
        update_sampled::<MAX_ACTIONS>(policy, m, a, p, r);
    }
}

/// EXP3's and regret matching's backup, with arrays of `N` (at least `m.len()`).
#[inline(always)]
fn update_sampled<const N: usize>(
    policy: &SelectionPolicy,
    m: &mut [Marginal],
    a: usize,
    p: f64,
    r: f64,
) {
    let k = m.len().min(N);
    let m = &mut m[..k];
    let mut estimate = [0.0f64; N];
    // Baselines: each action's mean reward so far (before this update). Subtracting a
    // baseline and adding it back keeps the importance-weighted estimates unbiased but
    // cuts their variance by orders of magnitude (Schmid et al. 2019, VR-MCCFR), which
    // is what lets EXP3 and regret matching converge in ~10^5 samples.
    for (j, x) in m.iter().enumerate() {
        let base = if x.visits > 0 {
            x.sum / x.visits as f64
        } else {
            0.5
        };
        estimate[j] = if j == a { base + (r - base) / p } else { base };
    }
    let x = &mut m[a];
    x.visits += 1;
    x.sum += r;
    x.sum_sq += r * r;
    match *policy {
        SelectionPolicy::Exp3 { .. } => {
            for (j, x) in m.iter_mut().enumerate() {
                x.score += estimate[j];
            }
        }
        SelectionPolicy::RegretMatching { .. } => {
            // Regret matching+ (Tammelin 2015): cumulative regrets clipped at zero, and
            // the strategy played (without the exploration mix) averaged with weight t,
            // the visit number. Both speed up convergence several-fold over plain
            // regret matching with uniform averaging; the clipped regrets keep it
            // no-regret, so the average still converges to an equilibrium.
            let mut rm = [0.0f64; N];
            regret_matching(m, &mut rm[..k]);
            let expected: f64 = (0..k).map(|j| rm[j] * estimate[j]).sum();
            let t = m.iter().map(|x| x.visits).sum::<u64>() as f64;
            for (j, x) in m.iter_mut().enumerate() {
                x.average += t * rm[j];
                x.score = (x.score + estimate[j] - expected).max(0.0);
            }
        }
        _ => {}
    }
}

/// The distribution EXP3 or regret matching samples from at this node.
pub fn sampling_distribution(policy: &SelectionPolicy, m: &[Marginal], out: &mut [f64]) {
    let k = m.len() as f64;
    match *policy {
        SelectionPolicy::Exp3 { gamma } => {
            let eta = gamma / k;
            let top = m.iter().map(|x| x.score).fold(f64::NEG_INFINITY, f64::max);
            let mut total = 0.0;
            for (o, x) in out.iter_mut().zip(m) {
                // Shifted by the largest score so that exp never overflows.
                *o = libm::exp(eta * (x.score - top));
                total += *o;
            }
            for o in out.iter_mut() {
                *o = (1.0 - gamma) * *o / total + gamma / k;
            }
        }
        SelectionPolicy::RegretMatching { gamma } => {
            regret_matching(m, out);
            for o in out.iter_mut() {
                *o = (1.0 - gamma) * *o + gamma / k;
            }
        }
        _ => {
            let n: u64 = m.iter().map(|x| x.visits).sum();
            for (o, x) in out.iter_mut().zip(m) {
                *o = if n == 0 {
                    1.0 / k
                } else {
                    x.visits as f64 / n as f64
                };
            }
        }
    }
}

/// Regret matching: probabilities proportional to the positive cumulative regrets,
/// uniform when none is positive.
fn regret_matching(m: &[Marginal], out: &mut [f64]) {
    let pos: f64 = m.iter().map(|x| x.score.max(0.0)).sum();
    let k = m.len() as f64;
    for (o, x) in out.iter_mut().zip(m) {
        *o = if pos > 0.0 {
            x.score.max(0.0) / pos
        } else {
            1.0 / k
        };
    }
}

/// A random unvisited action, if any (UCB's index is infinite there).
fn untried(m: &[Marginal], rng: &mut Rng) -> Option<usize> {
    rng.pick_where(m, |x| x.visits == 0)
}

/// Samples an index from probabilities summing to ~1.
pub fn sample(p: &[f64], rng: &mut Rng) -> usize {
    let u = rng.unit() * p.iter().sum::<f64>();
    let mut acc = 0.0;
    let mut last = 0;
    for (i, &x) in p.iter().enumerate() {
        if x > 0.0 {
            acc += x;
            last = i;
            if u < acc {
                return i;
            }
        }
    }
    last
}

/// A standard normal draw (Box-Muller with `libm`, so it is portable bit for bit).
fn normal(rng: &mut Rng) -> f64 {
    let u1 = 1.0 - rng.unit(); // in (0, 1]
    let u2 = rng.unit();
    libm::sqrt(-2.0 * libm::log(u1)) * libm::cos(core::f64::consts::TAU * u2)
}

/// Most proposals of [`gamma`]'s rejection loop. Marsaglia and Tsang accept each with
/// probability above 0.95 for every shape >= 1, so a valid shape reaches the cap with
/// probability below 1e-390; the cap is there for what no valid shape gives.
const GAMMA_PROPOSALS: u32 = 300;

/// A Gamma(shape, 1) draw (Marsaglia and Tsang; shape < 1 by the boost
/// `Gamma(a) = Gamma(a + 1) U^(1/a)`), with `libm` for portability. A shape that is
/// not a finite positive number gives NaN, and a loop that never accepts ends after
/// [`GAMMA_PROPOSALS`] with the mean: whatever it is fed, it returns.
fn gamma(rng: &mut Rng, shape: f64) -> f64 {
    if !(shape > 0.0 && shape.is_finite()) {
        return f64::NAN;
    }
    if shape < 1.0 {
        let u = 1.0 - rng.unit();
        return gamma(rng, shape + 1.0) * libm::pow(u, 1.0 / shape);
    }
    let d = shape - 1.0 / 3.0;
    let c = 1.0 / libm::sqrt(9.0 * d);
    for _ in 0..GAMMA_PROPOSALS {
        let x = normal(rng);
        let v = 1.0 + c * x;
        if v <= 0.0 {
            continue;
        }
        let v = v * v * v;
        let u = 1.0 - rng.unit();
        if libm::log(u) < 0.5 * x * x + d - d * v + d * libm::log(v) {
            return d * v;
        }
    }
    shape
}

/// A Beta(a, b) draw from two Gamma draws; 1/2 where they give no number in [0, 1]
/// (parameters that are not finite positive numbers).
pub fn beta(rng: &mut Rng, a: f64, b: f64) -> f64 {
    let x = gamma(rng, a);
    let y = gamma(rng, b);
    let p = x / (x + y);
    if (0.0..=1.0).contains(&p) { p } else { 0.5 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_beta_draw_returns_a_probability_whatever_it_is_fed() {
        let odd = [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            -1.0,
            0.0,
            5e-324,
            1e-300,
            0.5,
            1.0,
            1e300,
            f64::MAX,
        ];
        // On its own thread: a rejection loop fed NaN once never returned.
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let mut rng = Rng::new(7);
            let draws: Vec<(f64, f64, f64)> = odd
                .iter()
                .flat_map(|&a| odd.iter().map(move |&b| (a, b)))
                .map(|(a, b)| (a, b, beta(&mut rng, a, b)))
                .collect();
            let _ = tx.send(draws);
        });
        let draws = rx
            .recv_timeout(std::time::Duration::from_secs(60))
            .expect("no Beta draw within a minute (a hang)");
        for (a, b, p) in draws {
            assert!((0.0..=1.0).contains(&p), "Beta({a}, {b}) drew {p}");
        }
    }
}
