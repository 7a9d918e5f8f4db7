//! The playout's discount and horizon (the paper's Eq. 10) and the normalisation of
//! playout values onto [0, 1]: generic over games, so the engine needs nothing of the
//! dogfight's rules.

use serde::{Deserialize, Serialize};

use crate::error::{Range, Result};

/// Discount and horizon of the playout value (Eq. 10).
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default, deny_unknown_fields)]
pub struct Discount {
    /// Discount factor `gamma`, in (0, 1].
    pub gamma: f64,
    /// Playout horizon `K_sim`, maneuvers (1 to 1000).
    pub horizon: u32,
}

impl Discount {
    /// Section 6: gamma = 0.8, K_sim = 10.
    pub const PAPER: Discount = Discount {
        gamma: 0.8,
        horizon: 10,
    };

    /// Allowed discounts `gamma`.
    pub const GAMMA: Range = Range::open_closed(0.0, 1.0);
    /// Allowed horizons `K_sim`, maneuvers.
    pub const HORIZON: Range = Range::integers(1, 1000);

    /// Checks ranges; the error names the field.
    pub fn validate(&self) -> Result<()> {
        Self::GAMMA.check("gamma", self.gamma)?;
        Self::HORIZON.check_int("horizon", u64::from(self.horizon))?;
        Ok(())
    }

    /// `sum_{k<K} gamma^k`, the largest weight a reward sequence can get.
    pub fn total_weight(&self) -> f64 {
        let mut w = 0.0;
        let mut g = 1.0;
        for _ in 0..self.horizon {
            w += g;
            g *= self.gamma;
        }
        w
    }

    /// Discounted value of the per-step rewards `r(s(0)), r(s(1)), ...`. Only the first
    /// `horizon` are used; if the sequence is shorter (the playout hit a terminal
    /// state), its last reward is repeated for the remaining steps: terminal states are
    /// absorbing. An empty sequence is worth 0.
    pub fn value(&self, rewards: &[f64]) -> f64 {
        let Some(&last) = rewards.last() else {
            return 0.0;
        };
        let mut v = 0.0;
        let mut g = 1.0;
        for k in 0..self.horizon as usize {
            v += g * rewards.get(k).copied().unwrap_or(last);
            g *= self.gamma;
        }
        v
    }

    /// Maps a discounted value of rewards in `[lo, hi]` onto [0, 1]: divide by the
    /// total weight, then map `[lo, hi]` affinely (docs/model.md, "Rewards"). With the
    /// shaped reward's `[-w, 1]` the two players' normalised values sum to 1.
    pub fn normalise(&self, value: f64, lo: f64, hi: f64) -> f64 {
        normalise_mean(value / self.total_weight(), lo, hi)
    }
}

/// Maps a per-step mean reward in `[lo, hi]` affinely onto [0, 1] (0.5 for a
/// degenerate range): the normalisation of [`Discount::normalise`] and of every playout.
#[inline]
pub fn normalise_mean(mean: f64, lo: f64, hi: f64) -> f64 {
    if hi > lo {
        let span = hi - lo;
        if span.is_finite() {
            (mean - lo) / span
        } else {
            // Bounds near +-f64::MAX: halving is exact, and the halves' span fits.
            (mean * 0.5 - lo * 0.5) / (hi * 0.5 - lo * 0.5)
        }
    } else {
        0.5
    }
}

/// Payoffs below this in magnitude are scaled up by [`payoff_scale`]: their sums and
/// differences would otherwise lose bits to subnormal numbers.
const TINY_PAYOFF: f64 = 1.0e-270;

/// The exact power of two by which payoffs of magnitude up to `m`, summed with
/// weights adding up to `weight`, are multiplied before any arithmetic on them: 1
/// for ordinary magnitudes (so that their results keep every bit), and otherwise
/// the one that brings `m` into `[1/2, 1)`, where neither a weighted sum nor a span
/// (`hi - lo`, up to `2 m`) overflows and no bit is lost to subnormal numbers.
/// Optimal strategies and normalised values are invariant under the scale, and
/// multiplying by a power of two is exact, so a search on scaled payoffs sees the
/// same numbers as on ordinary ones.
pub fn payoff_scale(m: f64, weight: f64) -> f64 {
    let fits = (4.0 * m * weight.max(1.0)).is_finite() && m >= TINY_PAYOFF;
    if fits || m == 0.0 || !m.is_finite() {
        return 1.0;
    }
    let (_, e) = libm::frexp(m);
    // 2^1000 at most: a scale of 2^-e would overflow for the smallest subnormals.
    libm::scalbn(1.0, (-e).min(1000))
}

impl Default for Discount {
    fn default() -> Self {
        Discount::PAPER
    }
}
