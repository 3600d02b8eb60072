//! The library's deterministic random numbers, in one place, so the same model gives the same result on every
//! machine: splitmix64 for the random states most checks evaluate at (value numbering, the closure's vanishing
//! test, the levels' check), and xorshift64 for the rank's states (`identify`), whose ranks and groupings
//! follow its exact sequence.

pub struct SplitMix(pub u64);

impl SplitMix {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
}

/// xorshift64 (shifts 13, 7, 17); the state must not be 0.
pub struct XorShift(pub u64);

impl XorShift {
    /// The next state (which is the number drawn).
    pub fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        self.0 = x;
        x
    }

    /// Uniform in [-a, a): `a` times a 53-bit fraction mapped onto [-1, 1).
    pub fn symmetric(&mut self, a: f64) -> f64 {
        a * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0)
    }
}
