//! The one seeded random number generator used everywhere.
//!
//! Xoshiro256++ (from `rand_xoshiro`) behind a small newtype. Every draw goes through
//! 64-bit integer arithmetic and never through `usize`, so wasm32 and x86_64 draw the
//! same numbers from the same seed. Independent streams (one per player, one per game of
//! a study) come from hashing `(seed, stream)` with SplitMix64, so that results never
//! depend on the order in which games or threads run.

use rand_core::{Rng as _, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// Deterministic, portable PRNG (Xoshiro256++).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rng(Xoshiro256PlusPlus);

/// SplitMix64's finaliser: a bijective mixer of 64-bit words.
#[inline]
pub fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The seed of stream `stream` under `seed` (what [`Rng::stream`] seeds with): for
/// deriving per-game seeds from a study seed, independent of order and thread count.
#[inline]
pub fn derive_seed(seed: u64, stream: u64) -> u64 {
    mix64(seed ^ mix64(stream.wrapping_add(0x9e37_79b9_7f4a_7c15)))
}

impl Rng {
    /// A generator from a 64-bit seed.
    pub fn new(seed: u64) -> Self {
        Rng(Xoshiro256PlusPlus::seed_from_u64(seed))
    }

    /// The generator of stream `stream` under `seed`: streams of one seed are
    /// independent of each other and of the order in which they are made.
    pub fn stream(seed: u64, stream: u64) -> Self {
        Rng::new(derive_seed(seed, stream))
    }

    /// 64 random bits.
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        self.0.next_u64()
    }

    /// A uniform integer in `0..n` (`n >= 1`), unbiased (Lemire's method on 32 bits).
    #[inline]
    pub fn below(&mut self, n: u32) -> u32 {
        debug_assert!(n > 0);
        let n = n.max(1);
        loop {
            let x = (self.next_u64() >> 32) as u32;
            let m = u64::from(x) * u64::from(n);
            let low = m as u32;
            if low >= n || low >= n.wrapping_neg() % n {
                return (m >> 32) as u32;
            }
        }
    }

    /// A uniform float in `[0, 1)` with 53 random bits.
    #[inline]
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A uniform float in `[lo, hi)`.
    #[inline]
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// True with probability `p`.
    #[inline]
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    /// The index of a maximum of `values`, ties broken uniformly at random
    /// (never by index, which would bias every search toward "left").
    pub fn argmax_tie_random(&mut self, values: &[f64]) -> usize {
        let mut best = f64::NEG_INFINITY;
        let mut chosen = 0;
        let mut ties = 0u32;
        for (i, &v) in values.iter().enumerate() {
            if v > best {
                best = v;
                chosen = i;
                ties = 1;
            } else if v == best {
                ties += 1;
                // Reservoir sampling keeps each tied index with probability 1/ties.
                if self.below(ties) == 0 {
                    chosen = i;
                }
            }
        }
        chosen
    }
}
