//! Exact, allocation-free solver for small zero-sum matrix games.
//!
//! A game is the row player's payoff matrix `A` (m x n, 1 <= m, n <=
//! [`MAX_ACTIONS`]): the row player picks a mixed strategy `p` to maximise
//! `min_j (p^T A)_j`, the column player picks `q` to minimise `max_i (A q)_i`,
//! and by the minimax theorem both reach the same number, the value.
//!
//! # Method, and why
//!
//! The solver runs in the inner loop of "matrix playouts", where a 3 x 3 game
//! is solved at every step, so it must be exact *and* take well under a
//! microsecond. A general LP library spends tens of microseconds on model
//! building, presolve and sparse factorisations that a 3 x 3 game does not
//! need. This module instead does, in order, the cheapest thing that can
//! settle the game:
//!
//! 1. **Validation** (one pass): every entry finite, sizes in range; it also
//!    finds the smallest and largest entry. A constant matrix is answered at
//!    once with uniform strategies (any strategy is optimal; uniform avoids
//!    biasing a playout towards action 0).
//! 2. **Pure saddle point** (one more pass): if `max_i min_j a_ij ==
//!    min_j max_i a_ij` (compared exactly; both are matrix entries), the
//!    first maximin row and the first minimax column are optimal and the value
//!    is that entry, with no rounding at all. This is the common case in the
//!    dogfight and it also settles every 1 x n and m x 1 game.
//! 3. **Normalisation**: entries are mapped by the affine map
//!    `a' = 1 + (a - lo) / (hi - lo)` onto `[1, 2]`. Optimal strategies are
//!    invariant under a positive affine map and the value maps back as
//!    `v = lo + (v' - 1) (hi - lo)`. Working on `[1, 2]` makes the game's
//!    value positive (so the LP below is bounded and has the slack basis as a
//!    feasible start) and makes every tolerance below scale-free.
//! 4. **2 x 2 closed form**: without a saddle point a 2 x 2 game is fully
//!    mixed and `p_0 = (d - c) / (a - b - c + d)`, `q_0 = (d - b) / (a - b -
//!    c + d)`.
//! 5. **Simplex** otherwise: `max 1^T y s.t. A' y <= 1, y >= 0`, whose
//!    optimum is `1 / v'`; `q = y / sum(y)` and `p` is the dual solution
//!    (the reduced costs of the slacks) normalised. It runs on a compact
//!    (Tucker) tableau of `(m + 1) x (n + 1)` entries on the stack: a pivot
//!    exchanges a basic and a non-basic label and costs `O(m n)`, against
//!    `O(m (m + n))` for the full tableau with explicit slack columns. The
//!    slack basis is feasible (`b = 1 >= 0`), so there is no phase 1.
//!    Entering columns follow Dantzig's rule (fewest pivots in practice),
//!    ratio-test ties go to the largest pivot element (numerically safest);
//!    after a run of degenerate pivots (the only way to cycle) the solver
//!    switches for good to Bland's rule, which cannot cycle. A hard cap on
//!    pivots guarantees termination even if round-off defeated Bland.
//! 6. **Certification and polishing**: tiny negative probabilities left by
//!    round-off are cleared and both strategies renormalised. The guaranteed
//!    payoffs `rg = min_j (p^T A')_j` and `cg = max_i (A' q)_i` bracket the
//!    true value (`rg <= v' <= cg` for *any* pair of strategies), so the
//!    LP value is clamped into `[rg, cg]`: the reported value is never less
//!    exact than what the returned strategies prove.
//!
//! Everything is plain `f64` arithmetic in a fixed order on fixed-size stack
//! arrays: no allocation, no randomness, no platform-dependent state, so the
//! same input gives the same bits natively and on `wasm32`.

use serde::{Serialize, Serializer};

/// Largest number of actions (rows or columns) a game may have.
pub const MAX_ACTIONS: usize = 9;

/// A reduced cost below `-COST_EPS` means the objective can still improve.
/// Normalised games have objective in `[1/2, 1]` and `y_j <= 1`, so stopping
/// at this threshold costs at most `~MAX_ACTIONS * COST_EPS` in the value,
/// far below the `1e-9` accuracy asked of the solver.
const COST_EPS: f64 = 1e-12;

/// Pivot elements at or below this are treated as zero: dividing by a tiny,
/// noise-dominated element would wreck the tableau, while ignoring it can
/// only leave a primal infeasibility of the same tiny size, which the final
/// clean-up removes.
const PIVOT_EPS: f64 = 1e-11;

/// Ratios within this of the minimum count as tied in the ratio test.
const RATIO_TIE: f64 = 1e-12;

/// Safety cap on simplex pivots; Bland's rule needs far fewer on a 9 x 9
/// game, so the cap only matters if round-off ever defeated it.
const MAX_PIVOTS: usize = 500;

/// Label of the slack of constraint `i` in the tableau; structural variable
/// `y_j` has label `j`. Putting slacks after all structurals gives Bland's
/// rule a fixed variable order that does not depend on `n`.
const SLACK: u8 = MAX_ACTIONS as u8;

/// 2^600, see [`Normaliser::prescale`].
const TINY_PRESCALE: f64 = 4.149515568880993e180;

/// A mixed strategy over at most [`MAX_ACTIONS`] actions.
///
/// Serialises as a plain sequence of its probabilities.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Strategy {
    /// Probabilities; entries at and beyond `len` are kept at zero so that the
    /// derived `PartialEq` compares only meaningful data.
    probs: [f64; MAX_ACTIONS],
    len: u8,
}

impl Strategy {
    /// The probabilities, one per action.
    pub fn as_slice(&self) -> &[f64] {
        &self.probs[..self.len as usize]
    }

    /// Number of actions.
    pub fn len(&self) -> usize {
        self.len as usize
    }

    /// True for a strategy over no actions (only `Strategy::uniform(0)`).
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The uniform strategy over `n` actions (`n = 0` gives the empty one).
    ///
    /// # Panics
    ///
    /// If `n > MAX_ACTIONS`.
    pub fn uniform(n: usize) -> Strategy {
        assert!(
            n <= MAX_ACTIONS,
            "Strategy::uniform({n}): at most {MAX_ACTIONS} actions are allowed"
        );
        let mut probs = [0.0; MAX_ACTIONS];
        if n > 0 {
            let p = 1.0 / n as f64;
            probs[..n].fill(p);
        }
        Strategy {
            probs,
            len: n as u8,
        }
    }

    /// The pure strategy over `n` actions that always plays action `i`.
    ///
    /// # Panics
    ///
    /// If `n > MAX_ACTIONS` or `i >= n`.
    pub fn pure(n: usize, i: usize) -> Strategy {
        assert!(
            n <= MAX_ACTIONS && i < n,
            "Strategy::pure({n}, {i}): need i < n <= {MAX_ACTIONS}"
        );
        let mut probs = [0.0; MAX_ACTIONS];
        probs[i] = 1.0;
        Strategy {
            probs,
            len: n as u8,
        }
    }

    /// Index sampled from the strategy given a uniform draw `u` in `[0, 1)`.
    ///
    /// Walks the cumulative sums and returns the first index whose cumulative
    /// sum exceeds `u`, looking only at actions of positive probability, so an
    /// action of probability 0 is never returned. If `u` is at or above the
    /// total (rounding can make the total fall short of 1), or is NaN, the
    /// last action of positive probability is returned. A strategy with no
    /// positive probability (the empty one, or all zeros) returns 0.
    pub fn sample_with(&self, u: f64) -> usize {
        let mut acc = 0.0;
        let mut last = 0;
        for (i, &p) in self.as_slice().iter().enumerate() {
            if p > 0.0 {
                acc += p;
                last = i;
                if u < acc {
                    return i;
                }
            }
        }
        last
    }

    /// Builds a strategy from non-negative weights, clearing negatives (left
    /// by round-off) and renormalising; falls back to uniform when nothing
    /// positive and finite is left.
    fn from_weights(w: &[f64; MAX_ACTIONS], n: usize) -> Strategy {
        let mut probs = [0.0; MAX_ACTIONS];
        let mut sum = 0.0;
        for (p, &x) in probs[..n].iter_mut().zip(&w[..n]) {
            // `x > 0.0` is false for NaN too, so NaN is cleared as well.
            if x > 0.0 {
                *p = x;
                sum += x;
            }
        }
        if !(sum > 0.0 && sum.is_finite()) {
            return Strategy::uniform(n);
        }
        for p in &mut probs[..n] {
            *p /= sum;
        }
        Strategy {
            probs,
            len: n as u8,
        }
    }
}

impl Serialize for Strategy {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        self.as_slice().serialize(serializer)
    }
}

/// Solution of a zero-sum game given as the row player's payoff matrix `A`
/// (row maximises, column minimises).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Solution {
    /// Value of the game to the row player.
    pub value: f64,
    /// Optimal (maximin) strategy of the row player.
    pub row: Strategy,
    /// Optimal (minimax) strategy of the column player.
    pub col: Strategy,
}

/// Which non-finite number an entry holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NonFinite {
    /// Not a number.
    NaN,
    /// Positive infinity.
    PosInfinity,
    /// Negative infinity.
    NegInfinity,
}

impl NonFinite {
    fn of(x: f64) -> NonFinite {
        if x.is_nan() {
            NonFinite::NaN
        } else if x > 0.0 {
            NonFinite::PosInfinity
        } else {
            NonFinite::NegInfinity
        }
    }
}

impl core::fmt::Display for NonFinite {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(match self {
            NonFinite::NaN => "NaN",
            NonFinite::PosInfinity => "+infinity",
            NonFinite::NegInfinity => "-infinity",
        })
    }
}

/// Why a matrix cannot be solved.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolverError {
    /// No rows or no columns.
    #[error(
        "matrix is empty ({rows} rows x {cols} columns): it needs at least 1 row and 1 column"
    )]
    Empty {
        /// Rows given.
        rows: usize,
        /// Columns given.
        cols: usize,
    },
    /// More than [`MAX_ACTIONS`] rows.
    #[error("matrix has {0} rows: 1 to 9 are allowed")]
    TooManyRows(usize),
    /// More than [`MAX_ACTIONS`] columns.
    #[error("matrix has {0} columns: 1 to 9 are allowed")]
    TooManyCols(usize),
    /// Nested rows of different lengths.
    #[error(
        "matrix row {row} has {len} entries, row 0 has {expected}: rows must have the same length"
    )]
    RaggedRow {
        /// Index of the first row whose length differs from row 0's.
        row: usize,
        /// Its length.
        len: usize,
        /// Length of row 0.
        expected: usize,
    },
    /// A row-major slice whose length is not `rows * cols`.
    #[error(
        "matrix slice has {len} entries, but {rows} rows x {cols} columns needs {expected}: the slice length must be rows * cols"
    )]
    LengthMismatch {
        /// Length of the slice given.
        len: usize,
        /// Rows given.
        rows: usize,
        /// Columns given.
        cols: usize,
        /// `rows * cols`.
        expected: usize,
    },
    /// An entry that is NaN or infinite.
    #[error("matrix entry [{row}][{col}] is {kind}: every entry must be a finite number")]
    NotFinite {
        /// Row of the first offending entry (row-major order).
        row: usize,
        /// Its column.
        col: usize,
        /// What it holds.
        kind: NonFinite,
    },
}

/// Solves the zero-sum game with row-major `rows x cols` payoff matrix `a`
/// (entries `a[i * cols + j]`, payoffs to the row player, who maximises).
///
/// # Errors
///
/// [`SolverError`] if the matrix is empty, has more than [`MAX_ACTIONS`]
/// rows or columns, `a.len() != rows * cols`, or holds a NaN or infinity.
/// It never panics.
pub fn solve(a: &[f64], rows: usize, cols: usize) -> Result<Solution, SolverError> {
    check_dims(rows, cols)?;
    let expected = rows * cols;
    if a.len() != expected {
        return Err(SolverError::LengthMismatch {
            len: a.len(),
            rows,
            cols,
            expected,
        });
    }
    let (lo, hi) = scan(a, cols)?;
    Ok(solve_valid(a, rows, cols, lo, hi))
}

/// Convenience for the dogfight's 3 x 3 games; gives exactly the same result
/// as [`solve`] on the row-major flattening.
///
/// # Errors
///
/// [`SolverError::NotFinite`] if an entry is NaN or infinite.
pub fn solve_3x3(a: &[[f64; 3]; 3]) -> Result<Solution, SolverError> {
    let flat = [
        a[0][0], a[0][1], a[0][2], a[1][0], a[1][1], a[1][2], a[2][0], a[2][1], a[2][2],
    ];
    solve(&flat, 3, 3)
}

/// Solves a game given as nested rows (as read from a CLI or JS), checking
/// that the rows have equal length.
///
/// # Errors
///
/// As [`solve`], plus [`SolverError::RaggedRow`] for rows of unequal length.
pub fn solve_rows(rows: &[Vec<f64>]) -> Result<Solution, SolverError> {
    let m = rows.len();
    if m == 0 {
        return Err(SolverError::Empty { rows: 0, cols: 0 });
    }
    if m > MAX_ACTIONS {
        return Err(SolverError::TooManyRows(m));
    }
    let n = rows[0].len();
    for (i, r) in rows.iter().enumerate().skip(1) {
        if r.len() != n {
            return Err(SolverError::RaggedRow {
                row: i,
                len: r.len(),
                expected: n,
            });
        }
    }
    check_dims(m, n)?;
    let mut flat = [0.0; MAX_ACTIONS * MAX_ACTIONS];
    for (i, r) in rows.iter().enumerate() {
        flat[i * n..(i + 1) * n].copy_from_slice(r);
    }
    solve(&flat[..m * n], m, n)
}

/// The payoff the row strategy `p` guarantees: `min_j sum_i p_i a_ij`.
///
/// `a` is row-major `rows x cols`. Returns NaN if the sizes do not fit
/// (`a.len() != rows * cols`, `p.len() != rows`, or an empty matrix) rather
/// than panicking.
pub fn row_guarantee(a: &[f64], rows: usize, cols: usize, p: &[f64]) -> f64 {
    if !fits(a, rows, cols) || p.len() != rows {
        return f64::NAN;
    }
    let mut worst = f64::INFINITY;
    for j in 0..cols {
        let mut s = 0.0;
        for (i, &pi) in p.iter().enumerate() {
            s += pi * a[i * cols + j];
        }
        // Written so that a NaN payoff propagates instead of being skipped.
        if !(s >= worst) {
            worst = s;
        }
    }
    worst
}

/// The worst-case loss of the column strategy `q`: `max_i sum_j a_ij q_j`.
///
/// `a` is row-major `rows x cols`. Returns NaN if the sizes do not fit
/// (`a.len() != rows * cols`, `q.len() != cols`, or an empty matrix) rather
/// than panicking.
pub fn col_guarantee(a: &[f64], rows: usize, cols: usize, q: &[f64]) -> f64 {
    if !fits(a, rows, cols) || q.len() != cols {
        return f64::NAN;
    }
    let mut worst = f64::NEG_INFINITY;
    for row in a.chunks_exact(cols) {
        let mut s = 0.0;
        for (&aij, &qj) in row.iter().zip(q) {
            s += aij * qj;
        }
        if !(s <= worst) {
            worst = s;
        }
    }
    worst
}

fn fits(a: &[f64], rows: usize, cols: usize) -> bool {
    rows > 0 && cols > 0 && rows.checked_mul(cols) == Some(a.len())
}

fn check_dims(rows: usize, cols: usize) -> Result<(), SolverError> {
    if rows == 0 || cols == 0 {
        Err(SolverError::Empty { rows, cols })
    } else if rows > MAX_ACTIONS {
        Err(SolverError::TooManyRows(rows))
    } else if cols > MAX_ACTIONS {
        Err(SolverError::TooManyCols(cols))
    } else {
        Ok(())
    }
}

/// Checks every entry is finite and returns the smallest and largest.
fn scan(a: &[f64], cols: usize) -> Result<(f64, f64), SolverError> {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for (k, &x) in a.iter().enumerate() {
        if !x.is_finite() {
            return Err(SolverError::NotFinite {
                row: k / cols,
                col: k % cols,
                kind: NonFinite::of(x),
            });
        }
        lo = lo.min(x);
        hi = hi.max(x);
    }
    Ok((lo, hi))
}

/// The affine map of the entries onto `[1, 2]`, and back for the value.
#[derive(Clone, Copy)]
struct Normaliser {
    lo: f64,
    /// A power of two applied before the map, so that `(hi - lo) * prescale`
    /// and its inverse are finite and normal: 1/2 when `hi - lo` overflows,
    /// 2^600 when it is so small that its inverse would; 1 otherwise. Scaling
    /// by a power of two is exact, so the map is as accurate as without it.
    prescale: f64,
    /// `hi * prescale - lo * prescale`.
    range: f64,
    inv_range: f64,
}

impl Normaliser {
    fn new(lo: f64, hi: f64) -> Normaliser {
        let raw = hi - lo;
        let prescale = if !raw.is_finite() {
            0.5
        } else if raw < 1e-290 {
            TINY_PRESCALE
        } else {
            1.0
        };
        let range = hi * prescale - lo * prescale;
        Normaliser {
            lo,
            prescale,
            range,
            inv_range: 1.0 / range,
        }
    }

    #[inline(always)]
    fn map(&self, x: f64) -> f64 {
        1.0 + (x * self.prescale - self.lo * self.prescale) * self.inv_range
    }

    fn unmap(&self, v: f64) -> f64 {
        let d = (v - 1.0).clamp(0.0, 1.0) * self.range;
        if self.prescale == 0.5 {
            // lo + 2 d without forming 2 d, which can overflow.
            (self.lo + d) + d
        } else {
            self.lo + d / self.prescale
        }
    }
}

/// Solves a validated game with smallest entry `lo` and largest `hi`.
fn solve_valid(a: &[f64], m: usize, n: usize, lo: f64, hi: f64) -> Solution {
    if lo == hi {
        return Solution {
            value: lo,
            row: Strategy::uniform(m),
            col: Strategy::uniform(n),
        };
    }
    if let Some(s) = saddle_point(a, m, n) {
        return s;
    }
    let norm = Normaliser::new(lo, hi);
    let mut w = [0.0; MAX_ACTIONS * MAX_ACTIONS];
    for (wk, &x) in w.iter_mut().zip(a) {
        *wk = norm.map(x);
    }
    let w = &w[..m * n];
    let (p, q, v) = if m == 2 && n == 2 {
        mixed_2x2(w)
    } else {
        simplex(w, m, n)
    };
    let row = Strategy::from_weights(&p, m);
    let col = Strategy::from_weights(&q, n);
    // Any pair of strategies brackets the value; clamp the LP's value into
    // the bracket these strategies prove.
    let rg = row_guarantee(w, m, n, row.as_slice());
    let cg = col_guarantee(w, m, n, col.as_slice());
    let v = if rg <= cg && !v.is_nan() {
        v.clamp(rg, cg)
    } else {
        // rg > cg: both are the value up to round-off.
        0.5 * rg + 0.5 * cg
    };
    Solution {
        value: norm.unmap(v),
        row,
        col,
    }
}

/// Pure saddle point, if any: the first maximin row and first minimax column.
fn saddle_point(a: &[f64], m: usize, n: usize) -> Option<Solution> {
    let mut maxmin = f64::NEG_INFINITY;
    let mut best_row = 0;
    for (i, row) in a.chunks_exact(n).enumerate() {
        let mut rmin = row[0];
        for &x in &row[1..] {
            rmin = rmin.min(x);
        }
        if rmin > maxmin {
            maxmin = rmin;
            best_row = i;
        }
    }
    let mut minmax = f64::INFINITY;
    let mut best_col = 0;
    for j in 0..n {
        let mut cmax = a[j];
        for i in 1..m {
            cmax = cmax.max(a[i * n + j]);
        }
        if cmax < minmax {
            minmax = cmax;
            best_col = j;
        }
    }
    // maxmin <= minmax always holds exactly, as both are matrix entries.
    (maxmin == minmax).then(|| Solution {
        value: maxmin,
        row: Strategy::pure(m, best_row),
        col: Strategy::pure(n, best_col),
    })
}

type Weights = [f64; MAX_ACTIONS];

/// Closed form for a 2 x 2 game known to have no pure saddle point, in which
/// case both players mix strictly and the denominator is nonzero.
fn mixed_2x2(w: &[f64]) -> (Weights, Weights, f64) {
    let (a, b, c, d) = (w[0], w[1], w[2], w[3]);
    let den = (a - b) + (d - c);
    let p0 = ((d - c) / den).clamp(0.0, 1.0);
    let q0 = ((d - b) / den).clamp(0.0, 1.0);
    let mut p = [0.0; MAX_ACTIONS];
    let mut q = [0.0; MAX_ACTIONS];
    p[0] = p0;
    p[1] = 1.0 - p0;
    q[0] = q0;
    q[1] = 1.0 - q0;
    // The row mix's payoff against column 0; a convex combination, so it
    // cannot suffer the cancellation of (ad - bc) / den.
    let v = p0 * a + (1.0 - p0) * c;
    (p, q, v)
}

/// Compact (Tucker) simplex tableau for `max 1^T y s.t. W y <= 1, y >= 0`.
///
/// Rows `0..m` are the constraints, row `m` the objective; columns `0..n`
/// are the non-basic variables, column `n` the right-hand side.
struct Tableau {
    t: [[f64; MAX_ACTIONS + 1]; MAX_ACTIONS + 1],
    /// Label of the basic variable of each constraint row.
    basic: [u8; MAX_ACTIONS],
    /// Label of the non-basic variable of each column.
    nonbasic: [u8; MAX_ACTIONS],
    m: usize,
    n: usize,
}

impl Tableau {
    fn new(w: &[f64], m: usize, n: usize) -> Tableau {
        let mut t = [[0.0; MAX_ACTIONS + 1]; MAX_ACTIONS + 1];
        for (trow, wrow) in t.iter_mut().zip(w.chunks_exact(n)) {
            trow[..n].copy_from_slice(wrow);
            trow[n] = 1.0;
        }
        t[m][..n].fill(-1.0);
        let mut basic = [0; MAX_ACTIONS];
        let mut nonbasic = [0; MAX_ACTIONS];
        for (i, l) in basic.iter_mut().enumerate() {
            *l = SLACK + i as u8;
        }
        for (j, l) in nonbasic.iter_mut().enumerate() {
            *l = j as u8;
        }
        Tableau {
            t,
            basic,
            nonbasic,
            m,
            n,
        }
    }

    /// Entering column: most negative reduced cost (Dantzig) or, under
    /// Bland's rule, the one with the smallest label.
    fn entering(&self, bland: bool) -> Option<usize> {
        let obj = &self.t[self.m];
        let mut best: Option<usize> = None;
        for j in 0..self.n {
            if obj[j] < -COST_EPS {
                best = match best {
                    None => Some(j),
                    Some(b) if bland && self.nonbasic[j] < self.nonbasic[b] => Some(j),
                    Some(b) if !bland && obj[j] < obj[b] => Some(j),
                    keep => keep,
                };
            }
        }
        best
    }

    /// Leaving row by the minimum-ratio test; ties go to the largest pivot
    /// element or, under Bland's rule, the smallest label.
    fn leaving(&self, s: usize, bland: bool) -> Option<usize> {
        let n = self.n;
        let mut best: Option<(usize, f64)> = None;
        for i in 0..self.m {
            let piv = self.t[i][s];
            if piv > PIVOT_EPS {
                // Round-off can leave a degenerate right-hand side at -1e-17.
                let ratio = self.t[i][n].max(0.0) / piv;
                best = match best {
                    None => Some((i, ratio)),
                    Some((_, r)) if ratio < r - RATIO_TIE => Some((i, ratio)),
                    Some((b, r)) if ratio <= r + RATIO_TIE => {
                        let better = if bland {
                            self.basic[i] < self.basic[b]
                        } else {
                            piv > self.t[b][s]
                        };
                        if better {
                            Some((i, ratio.min(r)))
                        } else {
                            Some((b, r))
                        }
                    }
                    keep => keep,
                };
            }
        }
        best.map(|(i, _)| i)
    }

    fn pivot(&mut self, r: usize, s: usize) {
        let (m, n) = (self.m, self.n);
        let inv = 1.0 / self.t[r][s];
        let prow = {
            let row = &mut self.t[r];
            for x in row[..=n].iter_mut() {
                *x *= inv;
            }
            row[s] = inv;
            *row
        };
        for (i, row) in self.t[..=m].iter_mut().enumerate() {
            if i == r {
                continue;
            }
            let f = row[s];
            if f != 0.0 {
                for (x, &pr) in row[..=n].iter_mut().zip(&prow[..=n]) {
                    *x -= f * pr;
                }
                row[s] = -f * inv;
            }
        }
        core::mem::swap(&mut self.basic[r], &mut self.nonbasic[s]);
    }
}

/// Solves a normalised (entries in `[1, 2]`) game without saddle point by
/// the simplex method; returns unnormalised row and column weights and the
/// normalised value.
fn simplex(w: &[f64], m: usize, n: usize) -> (Weights, Weights, f64) {
    let mut tab = Tableau::new(w, m, n);
    let mut bland = false;
    let mut stalled = 0;
    for _ in 0..MAX_PIVOTS {
        let Some(s) = tab.entering(bland) else { break };
        // Impossible in exact arithmetic (the LP is bounded since W > 0);
        // if round-off ever gets here, the current basis is the best answer.
        let Some(r) = tab.leaving(s, bland) else { break };
        let before = tab.t[m][n];
        tab.pivot(r, s);
        if tab.t[m][n] > before {
            stalled = 0;
        } else {
            stalled += 1;
            // Cycling needs a run of degenerate pivots; m + n of them in a
            // row is already suspicious for games this small.
            if stalled > m + n {
                bland = true;
            }
        }
    }
    let mut p = [0.0; MAX_ACTIONS];
    let mut q = [0.0; MAX_ACTIONS];
    for i in 0..m {
        let l = tab.basic[i] as usize;
        if l < MAX_ACTIONS {
            q[l] = tab.t[i][n];
        }
    }
    for j in 0..n {
        let l = tab.nonbasic[j] as usize;
        if l >= MAX_ACTIONS {
            p[l - MAX_ACTIONS] = tab.t[m][j];
        }
    }
    (p, q, 1.0 / tab.t[m][n])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiny_prescale_is_a_power_of_two() {
        assert_eq!(TINY_PRESCALE, 2f64.powi(600));
    }
}
