//! A portable Gaussian source: xoshiro256** (Blackman & Vigna 2018, "Scrambled linear
//! pseudorandom number generators") seeded through SplitMix64, and Marsaglia's polar method
//! (Marsaglia & Bray 1964) for N(0, 1) pairs.
//!
//! Written here rather than taken from `rand`/`rand_distr` because the Monte Carlo promises
//! the same numbers for the same seed on every machine and every version: `rand`'s `StdRng`
//! may change algorithm between releases, `rand_distr`'s ziggurat is a version detail, and
//! `f64::ln`/`cos` call the platform's libm, whose last bit differs between systems. The
//! polar method needs only `+ − × ÷ √` (correctly rounded by IEEE 754) and a logarithm,
//! which [`ln`] computes from the same operations.
//!
//! Independent streams: [`Xoshiro256StarStar::jump`] advances by 2¹²⁸ draws, so stream k
//! (k jumps from the seeded state) never overlaps another in any feasible run.

/// The xoshiro256** generator: 256 bits of state, period 2²⁵⁶ − 1.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Xoshiro256StarStar {
    s: [u64; 4],
}

impl Xoshiro256StarStar {
    /// The state from four SplitMix64 outputs of `seed` (never all zero).
    pub fn seed_from_u64(seed: u64) -> Self {
        let mut x = seed;
        let mut next = || {
            x = x.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = x;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            z ^ (z >> 31)
        };
        Self {
            s: [next(), next(), next(), next()],
        }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let result = s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    /// Uniform on [0, 1) with 53 random bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Advance by 2¹²⁸ draws (the reference jump polynomial).
    pub fn jump(&mut self) {
        const JUMP: [u64; 4] = [
            0x180e_c6d3_3cfd_0aba,
            0xd5a6_1266_f0c9_392c,
            0xa958_2618_e03f_c9aa,
            0x39ab_dc45_29b1_661c,
        ];
        let mut acc = [0u64; 4];
        for word in JUMP {
            for bit in 0..64 {
                if word & (1u64 << bit) != 0 {
                    for (a, s) in acc.iter_mut().zip(self.s) {
                        *a ^= s;
                    }
                }
                self.next_u64();
            }
        }
        self.s = acc;
    }
}

/// Standard normal draws by the polar method, keeping the second of each pair.
#[derive(Debug, Clone)]
pub struct Normal {
    rng: Xoshiro256StarStar,
    spare: Option<f64>,
}

impl Normal {
    pub fn new(rng: Xoshiro256StarStar) -> Self {
        Self { rng, spare: None }
    }

    /// One N(0, 1) draw.
    pub fn sample(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        loop {
            let u = 2.0 * self.rng.next_f64() - 1.0;
            let v = 2.0 * self.rng.next_f64() - 1.0;
            let s = u * u + v * v;
            if s > 0.0 && s < 1.0 {
                let factor = (-2.0 * ln(s) / s).sqrt();
                self.spare = Some(v * factor);
                return u * factor;
            }
        }
    }

    /// Fill `out` with N(0, 1) draws, in order.
    pub fn fill(&mut self, out: &mut [f64]) {
        for z in out {
            *z = self.sample();
        }
    }
}

/// The natural logarithm of a positive normal `x` from IEEE basic operations only:
/// `x = m 2^e` with `m ∈ [√½, √2)`, `ln m = 2 atanh f`, `f = (m − 1)/(m + 1)`, `|f| ≤ 0.1716`,
/// the odd series to f²³ (the next term is below 2⁻⁵⁶ of the sum), and `e ln 2` in two parts
/// (fdlibm's split). Within a few ulp of the correctly rounded value; the same bits everywhere.
/// Not for zero, negative, subnormal or non-finite `x` (the polar method never passes one).
pub fn ln(x: f64) -> f64 {
    const LN2_HI: f64 = 0.693_147_180_369_123_8;
    const LN2_LO: f64 = 1.908_214_929_270_587_7e-10;
    debug_assert!(x.is_normal() && x > 0.0);
    let bits = x.to_bits();
    let mut e = ((bits >> 52) & 0x7ff) as i64 - 1023;
    let mut m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
    if m > std::f64::consts::SQRT_2 {
        m *= 0.5;
        e += 1;
    }
    let f = (m - 1.0) / (m + 1.0);
    let f2 = f * f;
    let mut series = 1.0 / 23.0;
    for k in (0..11).rev() {
        series = series * f2 + 1.0 / (2 * k + 1) as f64;
    }
    let ln_m = 2.0 * f * series;
    let e = e as f64;
    e * LN2_HI + (ln_m + e * LN2_LO)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ln_is_within_a_few_ulp_of_libm() {
        let mut rng = Xoshiro256StarStar::seed_from_u64(7);
        for k in 0..100_000 {
            let x = if k % 2 == 0 {
                rng.next_f64().max(1e-300)
            } else {
                1.0 + 1e6 * rng.next_f64()
            };
            let (ours, libm) = (ln(x), x.ln());
            let ulp = libm.abs().max(f64::MIN_POSITIVE) * f64::EPSILON;
            assert!((ours - libm).abs() <= 4.0 * ulp, "ln({x}) = {ours}, libm {libm}");
        }
        assert_eq!(ln(1.0), 0.0);
    }

    #[test]
    fn reference_output_of_xoshiro() {
        // The reference C implementation's first outputs from the state [1, 2, 3, 4] (also
        // rand_xoshiro's test vector).
        let mut rng = Xoshiro256StarStar { s: [1, 2, 3, 4] };
        let first: Vec<u64> = (0..5).map(|_| rng.next_u64()).collect();
        assert_eq!(
            first,
            vec![11520, 0, 1509978240, 1215971899390074240, 1216172134540287360]
        );
    }

    #[test]
    fn normal_moments() {
        let mut normal = Normal::new(Xoshiro256StarStar::seed_from_u64(42));
        let n = 400_000;
        let (mut s1, mut s2, mut s4) = (0.0, 0.0, 0.0);
        for _ in 0..n {
            let z = normal.sample();
            s1 += z;
            s2 += z * z;
            s4 += z * z * z * z;
        }
        let n = n as f64;
        // Standard errors: mean 1/√n = 0.0016, variance √(2/n) = 0.0022, fourth moment √(96/n) = 0.015.
        assert!((s1 / n).abs() < 5.0 * (1.0 / n).sqrt());
        assert!((s2 / n - 1.0).abs() < 5.0 * (2.0 / n).sqrt());
        assert!((s4 / n - 3.0).abs() < 5.0 * (96.0 / n).sqrt());
    }

    #[test]
    fn jumped_streams_differ() {
        let a = Xoshiro256StarStar::seed_from_u64(1);
        let mut b = a.clone();
        b.jump();
        assert_ne!(a, b);
    }
}
