//! Seeded pseudo-random numbers: SplitMix64 as a stream, and the same
//! finaliser as a stateless hash of lattice coordinates.
//!
//! Everything here is integer arithmetic, so a seed gives the same numbers on
//! every machine. The `f64` conversions are exact (53 bits divided by a power of
//! two). Nothing in this module depends on the rest of the crate.

/// The SplitMix64 increment: the odd integer closest to 2^64 / φ.
const GOLDEN_GAMMA: u64 = 0x9e37_79b9_7f4a_7c15;

/// The SplitMix64 output function: a bijective avalanche of 64 bits.
pub(crate) fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// Maps the top 53 bits of `bits` to a uniform `f64` in `[0, 1)`.
pub(crate) fn unit(bits: u64) -> f64 {
    (bits >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// A stateless hash of a seed and a lattice point, for noise that must be
/// evaluated in any order.
pub(crate) fn hash2(seed: u64, i: u32, j: u32) -> u64 {
    let key = (u64::from(i) << 32) | u64::from(j);
    mix(key ^ mix(seed.wrapping_add(GOLDEN_GAMMA)))
}

/// A seed for one generator, derived from the user's seed and a fixed tag, so
/// that adding or reordering generators never shifts another one's numbers.
pub(crate) fn sub_seed(seed: u64, tag: &str) -> u64 {
    // FNV-1a over the tag's bytes, then mixed with the seed.
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in tag.bytes() {
        h = (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
    }
    mix(h ^ mix(seed))
}

/// A SplitMix64 stream (Steele, Lea and Flood, 2014): 64 bits of state, one add
/// and one [`mix`] per number.
#[derive(Clone, Debug)]
pub(crate) struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A stream starting from `seed`.
    pub(crate) fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// The next 64 random bits.
    pub(crate) fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(GOLDEN_GAMMA);
        mix(self.state)
    }

    /// A uniform `f64` in `[0, 1)`.
    pub(crate) fn next_f64(&mut self) -> f64 {
        unit(self.next_u64())
    }

    /// A uniform `f64` in `[lo, hi)`.
    pub(crate) fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }

    /// A uniform integer in `0..n` (`n > 0`), by multiply-shift of 32 bits,
    /// whose bias (below 2^-32 · n) is irrelevant here.
    pub(crate) fn below(&mut self, n: u32) -> u32 {
        (((self.next_u64() >> 32) * u64::from(n)) >> 32) as u32
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix64_matches_the_reference_stream() {
        // First outputs of the reference C implementation seeded with 0.
        let mut rng = SplitMix64::new(0);
        assert_eq!(rng.next_u64(), 0xe220_a839_7b1d_cdaf);
        assert_eq!(rng.next_u64(), 0x6e78_9e6a_a1b9_65f4);
        assert_eq!(rng.next_u64(), 0x06c4_5d18_8009_454f);
    }

    #[test]
    fn ranges_stay_in_bounds() {
        let mut rng = SplitMix64::new(7);
        for _ in 0..10_000 {
            let x = rng.range(-2.0, 3.0);
            assert!((-2.0..3.0).contains(&x));
            assert!(rng.below(5) < 5);
        }
    }

    #[test]
    fn sub_seeds_differ_by_tag_and_seed() {
        assert_ne!(sub_seed(1, "wall"), sub_seed(1, "metal"));
        assert_ne!(sub_seed(1, "wall"), sub_seed(2, "wall"));
        assert_eq!(sub_seed(1, "wall"), sub_seed(1, "wall"));
    }
}
