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
//!    maximin rows and the minimax columns are optimal (their uniform mixtures
//!    are returned, so that ties are not broken by index) and the value is that
//!    entry, with no rounding at all. This is the common case in the
//!    dogfight and it also settles every 1 x n and m x 1 game.
//! 3. **Normalisation**: entries are mapped by the affine map
//!    `a' = 1 + (a - lo) / (hi - lo)` onto `[1, 2]`. Optimal strategies are
//!    invariant under a positive affine map and the value maps back as
//!    `v = lo + (v' - 1) (hi - lo)`. Working on `[1, 2]` makes the game's
//!    value positive (so the LP below is bounded and has the slack basis as a
//!    feasible start) and makes every tolerance below scale-free. (When
//!    `hi - lo` overflows or is subnormal, the entries are first scaled by an
//!    exact power of two.)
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
//! 7. **Fallback**: if that bracket is wider than `1e-12` (normalised), the
//!    game is solved again by the same simplex in double-double arithmetic
//!    (~106 bits, from error-free f64 transformations), and the better-proving
//!    row and column strategies of the two runs are kept. Why: on nearly
//!    degenerate games (say integer payoffs plus noise of 1e-10) the f64
//!    simplex can be forced to pivot on an element that is tiny but real,
//!    say 2e-11, which wrecks the tableau: no f64 pivot tolerance both
//!    avoids that and stays below the 1e-9 accuracy asked. The fallback
//!    costs ~0.7 us (3 x 3) to ~7 us (9 x 9) and runs for about 1 game in
//!    500 even when every game is built that way, and for none of plain
//!    random games; a healthy f64 solve leaves a bracket of `~1e-14`.
//!
//! The 3 x 3 games of the dogfight run through a copy of this path whose
//! sizes are compile-time constants, so the loops unroll; it performs the
//! same operations in the same order and so returns the same bits. On the
//! development machine a 3 x 3 game without saddle point takes ~0.17 us,
//! one with a saddle point ~0.03 us, a random 9 x 9 ~1.7 us (microlp:
//! ~16 us for the 3 x 3).
//!
//! Everything is plain `f64` arithmetic in a fixed order on fixed-size stack
//! arrays: no allocation, no randomness, no platform-dependent state, so the
//! same input gives the same bits natively and on `wasm32`.

use serde::{Deserialize, Serialize, Serializer};

/// Largest number of actions (rows or columns) a game may have.
pub const MAX_ACTIONS: usize = 9;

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
    #[inline(always)]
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
        // Dividing (rather than multiplying by 1 / sum) costs little and
        // makes a single-action support exactly 1.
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

/// A zero-sum game solved in mixed strategies: its value to the row player (who
/// maximises) and both players' optimal strategies. The one type of every solution in
/// the crate: the solver's (with [`Strategy`], no allocation), the LP's, a stage game's,
/// a search's root, the pages' (with `Vec<f64>`, the default).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MixedSolution<S = Vec<f64>> {
    /// Value of the game to the row player.
    pub value: f64,
    /// Optimal (maximin) strategy of the row player.
    pub row: S,
    /// Optimal (minimax) strategy of the column player.
    pub col: S,
}

/// Solution of a zero-sum game given as the row player's payoff matrix `A`
/// (row maximises, column minimises), as the solver returns it.
pub type Solution = MixedSolution<Strategy>;

impl Solution {
    /// The solution with its strategies as vectors.
    pub fn to_mixed(&self) -> MixedSolution {
        MixedSolution {
            value: self.value,
            row: self.row.as_slice().to_vec(),
            col: self.col.as_slice().to_vec(),
        }
    }
}

// The refusals live with the crate's error type (below every layer) so that it needs
// nothing from the engine; their paths here stay.
pub use crate::error::{NonFinite, SolverError};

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
    let (flat, m, n) = flatten(rows)?;
    solve(&flat[..m * n], m, n)
}

/// Checks payoff rows as [`solve_rows`] takes them (1 to [`MAX_ACTIONS`] rows of one
/// length 1 to [`MAX_ACTIONS`], finite entries) without solving: a page refuses a bad
/// game before it starts a search of it, with the solver's own words.
///
/// # Errors
///
/// The [`SolverError`] that [`solve_rows`] would return.
pub fn check_rows(rows: &[Vec<f64>]) -> Result<(), SolverError> {
    let (flat, m, n) = flatten(rows)?;
    scan(&flat[..m * n], n).map(|_| ())
}

/// Nested rows as one row-major array, their sizes checked.
fn flatten(
    rows: &[Vec<f64>],
) -> Result<([f64; MAX_ACTIONS * MAX_ACTIONS], usize, usize), SolverError> {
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
    Ok((flat, m, n))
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
    row_guarantee_of(a, rows, cols, p)
}

/// [`row_guarantee`] for sizes known to fit. Indexed loops over `rows`
/// and `cols` (not over `p`) so that constant sizes unroll.
#[inline(always)]
#[allow(clippy::needless_range_loop)]
fn row_guarantee_of(a: &[f64], rows: usize, cols: usize, p: &[f64]) -> f64 {
    let mut worst = f64::INFINITY;
    for j in 0..cols {
        let mut s = 0.0;
        for i in 0..rows {
            s += p[i] * a[i * cols + j];
        }
        // Written so that a NaN payoff propagates instead of being skipped.
        if s < worst || s.is_nan() {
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
    col_guarantee_of(a, rows, cols, q)
}

/// [`col_guarantee`] for sizes known to fit; indexed loops as in
/// [`row_guarantee_of`].
#[inline(always)]
#[allow(clippy::needless_range_loop)]
fn col_guarantee_of(a: &[f64], rows: usize, cols: usize, q: &[f64]) -> f64 {
    let mut worst = f64::NEG_INFINITY;
    for i in 0..rows {
        let mut s = 0.0;
        for j in 0..cols {
            s += a[i * cols + j] * q[j];
        }
        if s > worst || s.is_nan() {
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
    if m == 3 && n == 3 {
        // The dogfight's games are 3 x 3. A copy of the path with the sizes
        // known at compile time lets the compiler unroll every loop and use a
        // 4 x 4 tableau; it does the same operations in the same order, so it
        // gives the same bits as the general path.
        solve_sized::<4, 9>(a, 3, 3, lo, hi)
    } else {
        solve_sized::<{ MAX_ACTIONS + 1 }, { MAX_ACTIONS * MAX_ACTIONS }>(a, m, n, lo, hi)
    }
}

/// [`solve_valid`] with a tableau of `S x S` (`S > max(m, n)`) and room for
/// `W >= m n` normalised entries.
#[inline(always)]
fn solve_sized<const S: usize, const W: usize>(
    a: &[f64],
    m: usize,
    n: usize,
    lo: f64,
    hi: f64,
) -> Solution {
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
    let mut w = [0.0; W];
    for (wk, &x) in w.iter_mut().zip(a) {
        *wk = norm.map(x);
    }
    let w = &w[..m * n];
    let fast = if m == 2 && n == 2 {
        mixed_2x2(w)
    } else {
        simplex::<f64, S>(w, m, n)
    };
    let mut best = Certified::new(w, m, n, fast);
    let gap = best.gap();
    if gap > CERT_GAP || gap.is_nan() {
        // Near-degenerate games can make the f64 simplex pivot on an element
        // that is tiny but real, which wrecks the tableau; the double-double
        // simplex has 50 more bits to absorb that. Keep whichever strategy of
        // either run proves more.
        let slow = Certified::new(w, m, n, simplex_dd(w, m, n));
        best = best.merge(slow);
    }
    Solution {
        value: norm.unmap(best.value()),
        row: best.row,
        col: best.col,
    }
}

/// Largest gap `cg - rg` (in normalised units, entries in `[1, 2]`) accepted
/// from the f64 simplex before trying the double-double one. The reported
/// value is within the gap of the true one, so this is `~2e-12` relative to
/// the matrix's scale: far inside the `1e-9` asked. A healthy f64 solve of a
/// 9 x 9 game leaves gaps up to `~1e-13`, so the slow path stays rare (about
/// 1 in 500 games even when every entry is an integer plus noise between
/// 1e-17 and 1e-3, none in plain random games).
const CERT_GAP: f64 = 1e-12;

/// Candidate strategies with the payoffs they guarantee in the normalised
/// game, and the LP's own value.
struct Certified {
    row: Strategy,
    col: Strategy,
    rg: f64,
    cg: f64,
    lp_value: f64,
}

impl Certified {
    #[inline(always)]
    fn new(w: &[f64], m: usize, n: usize, (p, q, lp_value): (Weights, Weights, f64)) -> Self {
        let row = Strategy::from_weights(&p, m);
        let col = Strategy::from_weights(&q, n);
        Certified {
            rg: row_guarantee_of(w, m, n, &row.probs),
            cg: col_guarantee_of(w, m, n, &col.probs),
            row,
            col,
            lp_value,
        }
    }

    fn gap(&self) -> f64 {
        self.cg - self.rg
    }

    /// The better-proving row strategy and column strategy of two
    /// candidates; any pair still brackets the value.
    fn merge(self, other: Certified) -> Certified {
        let lp_value = if other.gap() < self.gap() {
            other.lp_value
        } else {
            self.lp_value
        };
        let (row, rg) = if other.rg > self.rg {
            (other.row, other.rg)
        } else {
            (self.row, self.rg)
        };
        let (col, cg) = if other.cg < self.cg {
            (other.col, other.cg)
        } else {
            (self.col, self.cg)
        };
        Certified {
            row,
            col,
            rg,
            cg,
            lp_value,
        }
    }

    /// The LP's value clamped into the bracket `[rg, cg]` that the strategies
    /// prove: never less exact than the strategies themselves.
    fn value(&self) -> f64 {
        let (rg, cg, v) = (self.rg, self.cg, self.lp_value);
        if rg <= cg && !v.is_nan() {
            v.clamp(rg, cg)
        } else {
            // rg > cg: both are the value up to round-off.
            0.5 * rg + 0.5 * cg
        }
    }
}

/// Pure saddle point, if any. Every maximin row (and every minimax column) is then
/// optimal, and so is any mixture of them: the uniform mixture is returned, so that ties
/// are never broken by index (a player sampling from it would otherwise always prefer
/// its first action, e.g. always turn left in a mirror-symmetric position).
#[inline(always)]
fn saddle_point(a: &[f64], m: usize, n: usize) -> Option<Solution> {
    let mut row_min = [0.0f64; MAX_ACTIONS];
    let mut maxmin = f64::NEG_INFINITY;
    for (i, row) in a.chunks_exact(n).enumerate() {
        let mut rmin = row[0];
        for &x in &row[1..] {
            // Entries are finite here, so a plain comparison is enough and
            // cheaper than `f64::min`'s NaN handling.
            if x < rmin {
                rmin = x;
            }
        }
        row_min[i] = rmin;
        if rmin > maxmin {
            maxmin = rmin;
        }
    }
    let mut col_max = [0.0f64; MAX_ACTIONS];
    let mut minmax = f64::INFINITY;
    for j in 0..n {
        let mut cmax = a[j];
        for i in 1..m {
            let x = a[i * n + j];
            if x > cmax {
                cmax = x;
            }
        }
        col_max[j] = cmax;
        if cmax < minmax {
            minmax = cmax;
        }
    }
    // maxmin <= minmax always holds exactly, as both are matrix entries.
    if maxmin != minmax {
        return None;
    }
    let uniform_over = |len: usize, hit: &dyn Fn(usize) -> bool| {
        let mut probs = [0.0f64; MAX_ACTIONS];
        let count = (0..len).filter(|&i| hit(i)).count();
        for (i, p) in probs.iter_mut().enumerate().take(len) {
            if hit(i) {
                *p = 1.0 / count as f64;
            }
        }
        Strategy {
            probs,
            len: len as u8,
        }
    };
    Some(Solution {
        value: maxmin,
        row: uniform_over(m, &|i| row_min[i] == maxmin),
        col: uniform_over(n, &|j| col_max[j] == minmax),
    })
}

type Weights = [f64; MAX_ACTIONS];

/// Closed form for a 2 x 2 game known to have no pure saddle point, in which
/// case both players mix strictly. Without a saddle point `a - b` and `d - c`
/// have the same sign, so the denominator suffers no cancellation.
#[inline(always)]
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

/// Arithmetic the simplex runs in: `f64` for the fast path, [`Dd`] for the
/// rare near-degenerate game. Tolerances are per type because they must sit
/// just above that type's round-off.
trait Scalar:
    Copy
    + PartialOrd
    + core::ops::Add<Output = Self>
    + core::ops::Sub<Output = Self>
    + core::ops::Mul<Output = Self>
    + core::ops::Div<Output = Self>
    + core::ops::Neg<Output = Self>
{
    /// A reduced cost below `-COST_EPS` means the objective can still
    /// improve. Normalised games have objective in `[1/2, 1]` and `y_j <= 1`,
    /// so stopping at this threshold costs at most `~MAX_ACTIONS * COST_EPS`
    /// in the value.
    const COST_EPS: f64;
    /// Pivot elements at or below this are treated as zero: dividing by a
    /// noise-dominated element would wreck the tableau, while ignoring it
    /// only leaves a primal infeasibility of the same tiny size.
    const PIVOT_EPS: f64;
    /// Ratios within this of the minimum count as tied in the ratio test.
    const RATIO_TIE: f64;
    fn from_f64(x: f64) -> Self;
    fn to_f64(self) -> f64;
}

impl Scalar for f64 {
    const COST_EPS: f64 = 1e-12;
    const PIVOT_EPS: f64 = 1e-11;
    const RATIO_TIE: f64 = 1e-12;
    #[inline(always)]
    fn from_f64(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn to_f64(self) -> f64 {
        self
    }
}

impl Scalar for Dd {
    // Double-double round-off is ~1e-32 times the tableau's growth; pivots
    // down to 1e-18 keep that growth harmless, and skipping smaller ones
    // leaves infeasibilities no f64 can see.
    const COST_EPS: f64 = 1e-26;
    const PIVOT_EPS: f64 = 1e-18;
    const RATIO_TIE: f64 = 1e-26;
    fn from_f64(x: f64) -> Self {
        Dd { hi: x, lo: 0.0 }
    }
    fn to_f64(self) -> f64 {
        self.hi + self.lo
    }
}

/// Double-double number `hi + lo`, `|lo| <= ulp(hi) / 2`: about 106 bits of
/// precision from plain f64 operations (error-free transformations of Knuth
/// and Dekker, no FMA, so the bits are the same on every IEEE platform).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Dd {
    hi: f64,
    lo: f64,
}

impl Dd {
    #[inline]
    fn two_sum(a: f64, b: f64) -> Dd {
        let s = a + b;
        let bb = s - a;
        Dd {
            hi: s,
            lo: (a - (s - bb)) + (b - bb),
        }
    }

    #[inline]
    fn quick_two_sum(a: f64, b: f64) -> Dd {
        let s = a + b;
        Dd {
            hi: s,
            lo: b - (s - a),
        }
    }

    #[inline]
    fn split(a: f64) -> (f64, f64) {
        // 2^27 + 1 splits a double into two 26-bit halves.
        let t = 134_217_729.0 * a;
        let hi = t - (t - a);
        (hi, a - hi)
    }

    #[inline]
    fn two_prod(a: f64, b: f64) -> Dd {
        let p = a * b;
        let (ah, al) = Dd::split(a);
        let (bh, bl) = Dd::split(b);
        Dd {
            hi: p,
            lo: ((ah * bh - p) + ah * bl + al * bh) + al * bl,
        }
    }

    #[inline]
    fn mul_f64(self, b: f64) -> Dd {
        let p = Dd::two_prod(self.hi, b);
        Dd::quick_two_sum(p.hi, p.lo + self.lo * b)
    }
}

impl core::ops::Add for Dd {
    type Output = Dd;
    #[inline]
    fn add(self, b: Dd) -> Dd {
        let s = Dd::two_sum(self.hi, b.hi);
        let t = Dd::two_sum(self.lo, b.lo);
        let s = Dd::quick_two_sum(s.hi, s.lo + t.hi);
        Dd::quick_two_sum(s.hi, s.lo + t.lo)
    }
}

impl core::ops::Neg for Dd {
    type Output = Dd;
    #[inline]
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl core::ops::Sub for Dd {
    type Output = Dd;
    #[inline]
    fn sub(self, b: Dd) -> Dd {
        self + (-b)
    }
}

impl core::ops::Mul for Dd {
    type Output = Dd;
    #[inline]
    fn mul(self, b: Dd) -> Dd {
        let p = Dd::two_prod(self.hi, b.hi);
        Dd::quick_two_sum(p.hi, p.lo + (self.hi * b.lo + self.lo * b.hi))
    }
}

impl core::ops::Div for Dd {
    type Output = Dd;
    #[inline]
    fn div(self, b: Dd) -> Dd {
        // Long division: three f64 quotient digits.
        let q1 = self.hi / b.hi;
        let r = self - b.mul_f64(q1);
        let q2 = r.hi / b.hi;
        let r = r - b.mul_f64(q2);
        let q3 = r.hi / b.hi;
        let q = Dd::quick_two_sum(q1, q2);
        q + Dd::from_f64(q3)
    }
}

impl PartialOrd for Dd {
    fn partial_cmp(&self, b: &Dd) -> Option<core::cmp::Ordering> {
        match self.hi.partial_cmp(&b.hi) {
            Some(core::cmp::Ordering::Equal) => self.lo.partial_cmp(&b.lo),
            other => other,
        }
    }
}

/// Compact (Tucker) simplex tableau for `max 1^T y s.t. W y <= 1, y >= 0`.
///
/// Rows `0..m` are the constraints, row `m` the objective; columns `0..n`
/// are the non-basic variables, column `n` the right-hand side.
struct Tableau<T, const S: usize> {
    t: [[T; S]; S],
    /// Label of the basic variable of each constraint row.
    basic: [u8; MAX_ACTIONS],
    /// Label of the non-basic variable of each column.
    nonbasic: [u8; MAX_ACTIONS],
    m: usize,
    n: usize,
}

impl<T: Scalar, const S: usize> Tableau<T, S> {
    #[inline(always)]
    fn new(w: &[f64], m: usize, n: usize) -> Tableau<T, S> {
        let zero = T::from_f64(0.0);
        let mut t = [[zero; S]; S];
        for (trow, wrow) in t.iter_mut().zip(w.chunks_exact(n)) {
            for (x, &wij) in trow.iter_mut().zip(wrow) {
                *x = T::from_f64(wij);
            }
            trow[n] = T::from_f64(1.0);
        }
        t[m][..n].fill(T::from_f64(-1.0));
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
    #[inline(always)]
    fn entering(&self, bland: bool) -> Option<usize> {
        let obj = &self.t[self.m];
        let limit = T::from_f64(-T::COST_EPS);
        let mut best: Option<usize> = None;
        for j in 0..self.n {
            if obj[j] < limit {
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
    #[inline(always)]
    fn leaving(&self, s: usize, bland: bool) -> Option<usize> {
        let n = self.n;
        let zero = T::from_f64(0.0);
        let eps = T::from_f64(T::PIVOT_EPS);
        let tie = T::from_f64(T::RATIO_TIE);
        let mut best: Option<(usize, T)> = None;
        for i in 0..self.m {
            let piv = self.t[i][s];
            if piv > eps {
                // Round-off can leave a degenerate right-hand side at -1e-17.
                let rhs = self.t[i][n];
                let ratio = if rhs > zero { rhs / piv } else { zero };
                best = match best {
                    None => Some((i, ratio)),
                    Some((_, r)) if ratio < r - tie => Some((i, ratio)),
                    Some((b, r)) if ratio <= r + tie => {
                        let better = if bland {
                            self.basic[i] < self.basic[b]
                        } else {
                            piv > self.t[b][s]
                        };
                        if better {
                            Some((i, if ratio < r { ratio } else { r }))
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

    #[inline(always)]
    fn pivot(&mut self, r: usize, s: usize) {
        let (m, n) = (self.m, self.n);
        let inv = T::from_f64(1.0) / self.t[r][s];
        let prow = {
            let row = &mut self.t[r];
            for x in row[..=n].iter_mut() {
                *x = *x * inv;
            }
            row[s] = inv;
            *row
        };
        let zero = T::from_f64(0.0);
        for (i, row) in self.t[..=m].iter_mut().enumerate() {
            if i == r {
                continue;
            }
            let f = row[s];
            if f != zero {
                for (x, &pr) in row[..=n].iter_mut().zip(&prow[..=n]) {
                    *x = *x - f * pr;
                }
                row[s] = -(f * inv);
            }
        }
        core::mem::swap(&mut self.basic[r], &mut self.nonbasic[s]);
    }
}

/// Solves a normalised (entries in `[1, 2]`) game without saddle point by
/// the simplex method; returns unnormalised row and column weights and the
/// normalised value.
#[inline(always)]
fn simplex<T: Scalar, const S: usize>(w: &[f64], m: usize, n: usize) -> (Weights, Weights, f64) {
    // Cycling needs a run of degenerate pivots; m + n of them in a row is
    // already suspicious for games this small.
    simplex_with::<T, S>(w, m, n, m + n)
}

/// [`simplex`], switching to Bland's rule after more than `patience`
/// degenerate pivots in a row (tests use 0 to run Bland's rule throughout).
#[inline(always)]
fn simplex_with<T: Scalar, const S: usize>(
    w: &[f64],
    m: usize,
    n: usize,
    patience: usize,
) -> (Weights, Weights, f64) {
    let mut tab = Tableau::<T, S>::new(w, m, n);
    let mut bland = patience == 0;
    let mut stalled = 0;
    for _ in 0..MAX_PIVOTS {
        let Some(s) = tab.entering(bland) else { break };
        // Impossible in exact arithmetic (the LP is bounded since W > 0);
        // if round-off ever gets here, the current basis is the best answer.
        let Some(r) = tab.leaving(s, bland) else {
            break;
        };
        let before = tab.t[m][n];
        tab.pivot(r, s);
        if tab.t[m][n] > before {
            stalled = 0;
        } else {
            stalled += 1;
            if stalled > patience {
                bland = true;
            }
        }
    }
    let mut p = [0.0; MAX_ACTIONS];
    let mut q = [0.0; MAX_ACTIONS];
    for i in 0..m {
        let l = tab.basic[i] as usize;
        if l < MAX_ACTIONS {
            q[l] = tab.t[i][n].to_f64();
        }
    }
    for j in 0..n {
        let l = tab.nonbasic[j] as usize;
        if l >= MAX_ACTIONS {
            p[l - MAX_ACTIONS] = tab.t[m][j].to_f64();
        }
    }
    (p, q, 1.0 / tab.t[m][n].to_f64())
}

/// The double-double simplex, kept out of line: it is the rare slow path.
#[inline(never)]
fn simplex_dd(w: &[f64], m: usize, n: usize) -> (Weights, Weights, f64) {
    simplex::<Dd, { MAX_ACTIONS + 1 }>(w, m, n)
}

#[cfg(test)]
mod tests {
    use super::*;
    // The crate's own generator: test inputs need only be reproducible.
    use crate::engine::rng::Rng;

    /// Games that reach every path: 2 x 2, f64 simplex, and near-degenerate
    /// ones (integers plus noise) that need the double-double fallback.
    fn games(count: usize) -> impl Iterator<Item = [f64; 9]> {
        let mut rng = Rng::new(0x1234_5678_9abc_def0);
        let mut next = move || rng.unit();
        (0..count).map(move |k| {
            let mut a = [0.0; 9];
            for x in &mut a {
                *x = match k % 3 {
                    0 => next() * 2.0 - 1.0,
                    1 => (next() * 5.0).floor() - 2.0,
                    _ => (next() * 5.0).floor() - 2.0 + (next() - 0.5) * 1e-9,
                };
            }
            a
        })
    }

    fn bits(s: &Solution) -> Vec<u64> {
        let mut v = vec![s.value.to_bits()];
        v.extend(s.row.as_slice().iter().map(|x| x.to_bits()));
        v.extend(s.col.as_slice().iter().map(|x| x.to_bits()));
        v
    }

    #[test]
    fn specialised_3x3_path_gives_the_same_bits_as_the_general_one() {
        for a in games(3000) {
            let (lo, hi) = scan(&a, 3).unwrap();
            // black_box hides the sizes, so this runs the general code.
            let (m, n) = (core::hint::black_box(3), core::hint::black_box(3));
            let general =
                solve_sized::<{ MAX_ACTIONS + 1 }, { MAX_ACTIONS * MAX_ACTIONS }>(&a, m, n, lo, hi);
            let special = solve(&a, 3, 3).unwrap();
            assert_eq!(bits(&general), bits(&special), "{a:?}");
        }
    }

    /// Random normalised games of every size, half of them with small
    /// integer entries (ties, degenerate vertices), none with a saddle point.
    fn normalised_games(count: usize, seed: u64) -> Vec<(Vec<f64>, usize, usize)> {
        let mut rng = Rng::new(seed);
        let mut next = move || rng.next_u64() >> 11;
        let mut out = Vec::new();
        while out.len() < count {
            let (m, n) = (2 + next() as usize % 8, 2 + next() as usize % 8);
            let ints = out.len() % 2 == 1;
            let a: Vec<f64> = (0..m * n)
                .map(|_| {
                    if ints {
                        (next() % 4) as f64
                    } else {
                        next() as f64 / (1u64 << 53) as f64
                    }
                })
                .collect();
            let (lo, hi) = scan(&a, n).unwrap();
            if lo == hi || saddle_point(&a, m, n).is_some() {
                continue;
            }
            let norm = Normaliser::new(lo, hi);
            out.push((a.iter().map(|&x| norm.map(x)).collect(), m, n));
        }
        out
    }

    // The fallback hides a broken fast path from the public API, so each
    // path is checked here on its own.

    #[test]
    fn closed_form_2x2_is_exact_on_its_own() {
        let mut rng = Rng::new(99);
        let mut next = move || rng.unit();
        let mut tested = 0;
        while tested < 2000 {
            let a = [next(), next(), next(), next()];
            if saddle_point(&a, 2, 2).is_some() {
                continue;
            }
            tested += 1;
            let c = Certified::new(&a, 2, 2, mixed_2x2(&a));
            assert!(c.gap() <= 1e-14, "gap {} for {a:?}", c.gap());
            assert!(c.rg <= c.lp_value + 1e-14 && c.lp_value <= c.cg + 1e-14);
        }
    }

    #[test]
    fn f64_simplex_certifies_ordinary_games_on_its_own() {
        for (w, m, n) in normalised_games(3000, 7) {
            let c = Certified::new(&w, m, n, simplex::<f64, 10>(&w, m, n));
            assert!(c.gap() <= CERT_GAP, "gap {} for {w:?} ({m}x{n})", c.gap());
            assert!((c.value() - c.lp_value).abs() <= CERT_GAP);
        }
    }

    #[test]
    fn blands_rule_alone_reaches_the_optimum() {
        for (w, m, n) in normalised_games(3000, 8) {
            let c = Certified::new(&w, m, n, simplex_with::<f64, 10>(&w, m, n, 0));
            assert!(c.gap() <= CERT_GAP, "gap {} for {w:?} ({m}x{n})", c.gap());
        }
    }

    #[test]
    fn double_double_simplex_certifies_on_its_own() {
        for (w, m, n) in normalised_games(1000, 9) {
            let c = Certified::new(&w, m, n, simplex_dd(&w, m, n));
            assert!(c.gap() <= 1e-14, "gap {} for {w:?} ({m}x{n})", c.gap());
        }
    }

    #[test]
    fn double_double_fallback_repairs_what_f64_gets_wrong() {
        // Integers plus 1e-10 noise: the f64 simplex pivots on a tiny element
        // (2.4e-11) and ends 0.4 away from the value; the fallback fixes it.
        let a = [
            -0.9999999995301211,
            -1.1949487535713367e-10,
            2.000000000401968,
            -9.865481773403518e-12,
            0.9999999997623193,
            1.9999999998293259,
            1.9999999999370806,
            1.9999999996063427,
            0.9999999998388037,
            -1.0000000003564142,
            0.9999999999098755,
            -0.9999999995529942,
            1.999999999941608,
            -0.9999999998228086,
            0.9999999997701612,
            4.1796258424170576e-10,
            2.0000000001217444,
            -4.3258040389244527e-11,
            -1.999999999659432,
            0.9999999997376022,
            -0.9999999998955191,
            -1.122099550055209e-10,
            2.0000000002844693,
            3.4124557697307647e-10,
            -2.0000000004652017,
            -1.9999999998700053,
            1.9999999995057136,
        ];
        let (lo, hi) = scan(&a, 3).unwrap();
        let norm = Normaliser::new(lo, hi);
        let w: Vec<f64> = a.iter().map(|&x| norm.map(x)).collect();
        let fast = Certified::new(&w, 9, 3, simplex::<f64, 10>(&w, 9, 3));
        assert!(
            fast.gap() > 0.01,
            "the f64 path no longer fails here: {}",
            fast.gap()
        );
        let slow = Certified::new(&w, 9, 3, simplex_dd(&w, 9, 3));
        assert!(slow.gap() <= CERT_GAP, "gap {}", slow.gap());
        let sol = solve(&a, 9, 3).unwrap();
        let rg = row_guarantee(&a, 9, 3, sol.row.as_slice());
        let cg = col_guarantee(&a, 9, 3, sol.col.as_slice());
        assert!(cg - rg <= 1e-11, "{rg} {cg}");
    }

    #[test]
    fn tiny_prescale_is_a_power_of_two() {
        assert_eq!(TINY_PRESCALE, 2f64.powi(600));
    }

    #[test]
    fn double_double_is_more_precise_than_f64() {
        let third = Dd::from_f64(1.0) / Dd::from_f64(3.0);
        let back = third * Dd::from_f64(3.0) - Dd::from_f64(1.0);
        assert!(back.to_f64().abs() < 1e-31, "{back:?}");
        // 1 + 2^-80 is lost in f64 but kept in double-double.
        let tiny = Dd::from_f64(2f64.powi(-80));
        let sum = Dd::from_f64(1.0) + tiny;
        assert_eq!((sum - Dd::from_f64(1.0)).to_f64(), 2f64.powi(-80));
        assert!(sum > Dd::from_f64(1.0));
    }
}
