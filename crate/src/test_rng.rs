//! The unit tests' random numbers: xorshift64 (G. Marsaglia, "Xorshift RNGs", 2003), seeded,
//! so every run draws the same cases.

/// The generator's successive 64-bit words from `seed` (≠ 0).
pub(crate) fn bits(mut seed: u64) -> impl FnMut() -> u64 {
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    }
}

/// Uniform numbers in [0, 1) from the top 53 bits of [`bits`].
pub(crate) fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut next = bits(seed);
    move || (next() >> 11) as f64 / (1u64 << 53) as f64
}
