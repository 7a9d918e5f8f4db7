//! A zero-sum matrix game of any size `m x n`, solved by linear programming on the
//! heap: the stage games of Oshi-Zumo (one action per bid) and Goofspiel (one per
//! card) exceed the 9 x 9 stack arrays of [`crate::engine::solver`], whose speed matters in
//! matrix playouts but whose size limit does not fit these games.
//!
//! The method follows [`crate::engine::solver`]'s, without its unrolled special cases: an
//! exact pure-saddle-point test, the affine map of the entries onto `[1, 2]` (so the
//! value is positive and the slack basis feasible), then the simplex method on the
//! compact (Tucker) tableau of `max 1^T y s.t. A' y <= 1, y >= 0`, with Dantzig's
//! entering rule and a switch to Bland's rule for good after a run of degenerate
//! pivots (so it cannot cycle). The column strategy is `y / sum(y)`, the row strategy
//! the normalised duals. Finally the value is clamped into the bracket that the
//! returned strategies prove, `[min_j (p^T A)_j, max_i (A q)_i]`, whose width
//! [`LpSolution::gap`] reports: the value is never less exact than the strategies.
//! Column entries below 1e-9 are no pivots (round-off leaves 1e-12 where zeros
//! belong in the highly degenerate stage games of Oshi-Zumo), and a bracket wider
//! than 1e-12 of the payoff span has the game solved again from the column player's
//! side, keeping each side's better strategy.
//!
//! Plain `f64` arithmetic in a fixed order and no randomness: the same input gives
//! the same bits on every platform.

use crate::engine::solver::MixedSolution;
use crate::error::{Error, Result};

/// Most rows or columns accepted: the per-node work is `O(m n)` per pivot, and no
/// game of [`crate::games`] has more than this many actions per player.
pub const MAX_LP_ACTIONS: usize = 256;

/// Column entries at or below this are zero for the ratio test: the tableau starts
/// with entries in [1, 2], and round-off leaves about 1e-12 where a zero should be,
/// which as a pivot would wreck the tableau.
const PIVOT_TOLERANCE: f64 = 1e-9;

/// A bracket wider than this (relative to the payoff span) is solved again from the
/// other side: a healthy solve leaves about 1e-15.
const RESOLVE_GAP: f64 = 1e-12;

/// Degenerate pivots in a row after which Bland's rule takes over.
const DEGENERATE_RUN: usize = 16;

/// An optimal pair of mixed strategies and the value of an `m x n` zero-sum game, with
/// how well the strategies prove it.
#[derive(Clone, Debug, PartialEq)]
pub struct LpSolution {
    /// The value to the row player (who maximises), the row player's maxmin strategy
    /// and the column player's minmax strategy.
    pub solution: MixedSolution,
    /// `max_i (A q)_i - min_j (p^T A)_j >= 0`: how far the returned strategies are
    /// from proving the value exactly (0 for a saddle point).
    pub gap: f64,
    /// True when the game has a pure saddle point (then no LP was run).
    pub saddle: bool,
}

/// `min_j sum_i p_i a_ij`: what the row strategy `p` guarantees.
pub fn row_guarantee(a: &[f64], rows: usize, cols: usize, p: &[f64]) -> f64 {
    (0..cols)
        .map(|j| (0..rows).map(|i| p[i] * a[i * cols + j]).sum::<f64>())
        .fold(f64::INFINITY, f64::min)
}

/// `max_i sum_j a_ij q_j`: what the column strategy `q` concedes at most.
pub fn col_guarantee(a: &[f64], rows: usize, cols: usize, q: &[f64]) -> f64 {
    (0..rows)
        .map(|i| (0..cols).map(|j| a[i * cols + j] * q[j]).sum::<f64>())
        .fold(f64::NEG_INFINITY, f64::max)
}

fn row_min(a: &[f64], cols: usize, i: usize) -> f64 {
    a[i * cols..(i + 1) * cols]
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min)
}

fn col_max(a: &[f64], rows: usize, cols: usize, j: usize) -> f64 {
    (0..rows)
        .map(|i| a[i * cols + j])
        .fold(f64::NEG_INFINITY, f64::max)
}

/// `min_j max_i a_ij - max_i min_j a_ij >= 0`: 0 exactly when the row-major
/// `rows x cols` matrix `a` has a pure saddle point.
pub fn saddle_gap(a: &[f64], rows: usize, cols: usize) -> f64 {
    let maximin = (0..rows)
        .map(|i| row_min(a, cols, i))
        .fold(f64::NEG_INFINITY, f64::max);
    let minimax = (0..cols)
        .map(|j| col_max(a, rows, cols, j))
        .fold(f64::INFINITY, f64::min);
    minimax - maximin
}

/// Solves the zero-sum game with row-major payoff matrix `a` (`rows x cols`, payoffs
/// to the row player).
///
/// # Errors
///
/// If a dimension is 0 or above [`MAX_LP_ACTIONS`], `a.len() != rows * cols`, or an
/// entry is not finite.
pub fn solve_lp(a: &[f64], rows: usize, cols: usize) -> Result<LpSolution> {
    for (name, n) in [("rows", rows), ("cols", cols)] {
        if n == 0 || n > MAX_LP_ACTIONS {
            return Err(Error::range(
                format!("matrix.{name}"),
                n as f64,
                format!("must be an integer in [1, {MAX_LP_ACTIONS}]"),
            ));
        }
    }
    if a.len() != rows * cols {
        return Err(Error::Inconsistent {
            field: "matrix".into(),
            rule: format!(
                "has {} entries, but {rows} rows x {cols} columns needs {}",
                a.len(),
                rows * cols
            ),
        });
    }
    if let Some(k) = a.iter().position(|x| !x.is_finite()) {
        return Err(Error::range(
            format!("matrix[{}][{}]", k / cols, k % cols),
            a[k],
            "must be a finite number",
        ));
    }
    Ok(solve_valid(a, rows, cols, 0.0))
}

/// [`solve_lp`] of a matrix already checked, where a saddle gap (see [`saddle_gap`])
/// of at most `tolerance` counts as a pure saddle point: a caller whose entries carry
/// round-off (values of other LPs) can say how close is equal.
pub fn solve_valid(a: &[f64], m: usize, n: usize, tolerance: f64) -> LpSolution {
    if let Some(s) = saddle(a, m, n, tolerance) {
        return s;
    }
    let lo = a.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = a.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    // A finite matrix without saddle point has hi > lo; the span can still overflow
    // (entries near +-f64::MAX) or be so small that the map loses every bit (subnormal
    // entries), so scale by an exact power of two first.
    let scale = if !(hi - lo).is_finite() {
        0.25
    } else if hi - lo < TINY_SPAN {
        TINY_SCALE
    } else {
        1.0
    };
    let span = (hi * scale - lo * scale).max(f64::MIN_POSITIVE);
    let w: Vec<f64> = a
        .iter()
        .map(|&x| 1.0 + (x * scale - lo * scale) / span)
        .collect();
    let (mut p, mut q) = simplex(&w, m, n);
    let mut rg = row_guarantee(a, m, n, &p);
    let mut cg = col_guarantee(a, m, n, &q);
    if cg - rg > RESOLVE_GAP * (hi - lo) {
        // The same game from the column player's side (`3 - W^T`, also in [1, 2])
        // pivots through other tableaux; keep each side's better-proving strategy.
        let wt: Vec<f64> = (0..n * m).map(|k| 3.0 - w[(k % m) * n + k / m]).collect();
        let (q2, p2) = simplex(&wt, n, m);
        let (rg2, cg2) = (row_guarantee(a, m, n, &p2), col_guarantee(a, m, n, &q2));
        if rg2 > rg {
            (p, rg) = (p2, rg2);
        }
        if cg2 < cg {
            (q, cg) = (q2, cg2);
        }
    }
    // The true value lies in [rg, cg] whatever the strategies; its midpoint needs no
    // unscaling of the LP's own value.
    let value = if rg <= cg { midpoint(rg, cg) } else { rg };
    LpSolution {
        solution: MixedSolution {
            value,
            row: p,
            col: q,
        },
        gap: (cg - rg).max(0.0),
        saddle: false,
    }
}

/// `(a + b) / 2` without overflowing where `a + b` would (both near f64::MAX).
fn midpoint(a: f64, b: f64) -> f64 {
    let m = 0.5 * (a + b);
    if m.is_finite() { m } else { 0.5 * a + 0.5 * b }
}

/// Spans below this are scaled up by [`TINY_SCALE`] before the map onto `[1, 2]`.
const TINY_SPAN: f64 = 1e-290;

/// 2^600: brings a tiny span into the normal range, exactly.
const TINY_SCALE: f64 = 4.149515568880993e180;

fn saddle(a: &[f64], m: usize, n: usize, tolerance: f64) -> Option<LpSolution> {
    if saddle_gap(a, m, n) > tolerance {
        return None;
    }
    let maximin = (0..m)
        .map(|i| row_min(a, n, i))
        .fold(f64::NEG_INFINITY, f64::max);
    let minimax = (0..n)
        .map(|j| col_max(a, m, n, j))
        .fold(f64::INFINITY, f64::min);
    // Uniform over all maximin rows and all minimax columns: ties are not broken by
    // index (a strategy biased to action 0 would look like the "first" policy).
    let uniform_over = |mask: Vec<bool>| {
        let k = mask.iter().filter(|&&b| b).count() as f64;
        mask.into_iter()
            .map(|b| if b { 1.0 / k } else { 0.0 })
            .collect::<Vec<f64>>()
    };
    let row = uniform_over(
        (0..m)
            .map(|i| row_min(a, n, i) >= maximin - tolerance)
            .collect(),
    );
    let col = uniform_over(
        (0..n)
            .map(|j| col_max(a, m, n, j) <= minimax + tolerance)
            .collect(),
    );
    // Rows and columns within the tolerance of a saddle are no exact one: the gap is
    // what the strategies returned prove, not the saddle test's.
    let rg = row_guarantee(a, m, n, &row);
    let cg = col_guarantee(a, m, n, &col);
    Some(LpSolution {
        solution: MixedSolution {
            value: maximin,
            row,
            col,
        },
        gap: (cg - rg).max(minimax - maximin).max(0.0),
        saddle: true,
    })
}

/// The simplex method on the Tucker tableau of `max 1^T y, W y <= 1, y >= 0` with
/// `W` in `[1, 2]`: returns the normalised duals (row strategy) and primals (column
/// strategy).
fn simplex(w: &[f64], m: usize, n: usize) -> (Vec<f64>, Vec<f64>) {
    let width = n + 1;
    // Rows 0..m: [W | 1]; row m: [-1 ... -1 | 0].
    let mut t = vec![0.0; (m + 1) * width];
    for i in 0..m {
        t[i * width..i * width + n].copy_from_slice(&w[i * n..(i + 1) * n]);
        t[i * width + n] = 1.0;
    }
    for j in 0..n {
        t[m * width + j] = -1.0;
    }
    // Labels: structural y_j is j, the slack of row i is n + i.
    let mut basic: Vec<usize> = (0..m).map(|i| n + i).collect();
    let mut nonbasic: Vec<usize> = (0..n).collect();
    let eps = 1e-12;
    let mut degenerate = 0usize;
    let mut bland = false;
    // Bland's rule terminates in at most C(m + n, m) pivots; this cap only guards
    // against round-off defeating it.
    let max_pivots = 50 * (m + n) + 1000;
    for _ in 0..max_pivots {
        let obj = &t[m * width..m * width + n];
        let entering = if bland {
            (0..n)
                .filter(|&j| obj[j] < -eps)
                .min_by_key(|&j| nonbasic[j])
        } else {
            (0..n)
                .filter(|&j| obj[j] < -eps)
                .min_by(|&x, &y| obj[x].total_cmp(&obj[y]))
        };
        let Some(s) = entering else { break };
        // Ratio test; ties go to the largest pivot element (or, under Bland, the
        // smallest label).
        let mut leave: Option<usize> = None;
        let mut best = f64::INFINITY;
        for i in 0..m {
            let piv = t[i * width + s];
            if piv <= PIVOT_TOLERANCE {
                continue;
            }
            let ratio = t[i * width + n] / piv;
            let better = match leave {
                None => true,
                Some(r) => {
                    if ratio < best - 1e-15 {
                        true
                    } else if ratio <= best + 1e-15 {
                        if bland {
                            basic[i] < basic[r]
                        } else {
                            piv > t[r * width + s]
                        }
                    } else {
                        false
                    }
                }
            };
            if better {
                leave = Some(i);
                best = ratio;
            }
        }
        // W > 0 makes the LP bounded, so a column with a negative cost always has a
        // positive entry; round-off aside.
        let Some(r) = leave else { break };
        if best <= eps {
            degenerate += 1;
            if degenerate >= DEGENERATE_RUN {
                bland = true;
            }
        } else {
            degenerate = 0;
        }
        pivot(&mut t, m, width, r, s);
        std::mem::swap(&mut basic[r], &mut nonbasic[s]);
    }
    let mut y = vec![0.0; n];
    for (i, &label) in basic.iter().enumerate() {
        if label < n {
            y[label] = t[i * width + n].max(0.0);
        }
    }
    let mut x = vec![0.0; m];
    for (j, &label) in nonbasic.iter().enumerate() {
        if label >= n {
            x[label - n] = t[m * width + j].max(0.0);
        }
    }
    (normalised(x), normalised(y))
}

fn pivot(t: &mut [f64], m: usize, width: usize, r: usize, s: usize) {
    let p = t[r * width + s];
    let inv = 1.0 / p;
    let pivot_row: Vec<f64> = t[r * width..(r + 1) * width].to_vec();
    for i in 0..=m {
        if i == r {
            continue;
        }
        let f = t[i * width + s];
        if f == 0.0 {
            continue;
        }
        for (j, &pr) in pivot_row.iter().enumerate() {
            if j != s {
                t[i * width + j] -= f * pr * inv;
            }
        }
        t[i * width + s] = -f * inv;
    }
    for j in 0..width {
        if j != s {
            t[r * width + j] *= inv;
        }
    }
    t[r * width + s] = inv;
}

fn normalised(mut v: Vec<f64>) -> Vec<f64> {
    let sum: f64 = v.iter().sum();
    if sum > 0.0 && sum.is_finite() {
        for x in &mut v {
            *x /= sum;
        }
    } else {
        let k = v.len() as f64;
        v.iter_mut().for_each(|x| *x = 1.0 / k);
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matching_pennies_is_half_half() {
        let s = solve_lp(&[1.0, -1.0, -1.0, 1.0], 2, 2).unwrap();
        let m = &s.solution;
        assert!(m.value.abs() < 1e-12);
        assert!((m.row[0] - 0.5).abs() < 1e-12 && (m.col[1] - 0.5).abs() < 1e-12);
        assert!(!s.saddle);
    }
}
