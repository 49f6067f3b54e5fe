//! The seeded Gaussian noise of the turbulence Monte Carlo: xoshiro256** (Blackman &
//! Vigna 2018, "Scrambled linear pseudorandom number generators") seeded by splitmix64,
//! and standard normal deviates by the Box–Muller transform (both of its pair used).
//!
//! Record `r` of seed `s` has its own stream, seeded from `s` and `r` alone
//! ([`Noise::for_record`]): the same record gets the same numbers at every intensity
//! (common random numbers) and on any number of threads.

/// One step of splitmix64 (Steele, Lea & Flood 2014): the seeder of xoshiro.
fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A standard normal generator.
#[derive(Debug, Clone)]
pub struct Noise {
    s: [u64; 4],
    /// The second deviate of the last Box–Muller pair, not yet used.
    spare: Option<f64>,
}

impl Noise {
    /// The stream of record `record` under `seed`.
    pub fn for_record(seed: u64, record: u64) -> Self {
        let mut sm = seed ^ record.wrapping_mul(0xD1B5_4A32_D192_ED03).rotate_left(17);
        // splitmix64 never gives four zeros in a row, so the state is never all zero.
        let s = [
            splitmix64(&mut sm),
            splitmix64(&mut sm),
            splitmix64(&mut sm),
            splitmix64(&mut sm),
        ];
        Self { s, spare: None }
    }

    /// The next 64 random bits (xoshiro256**).
    pub fn next_u64(&mut self) -> u64 {
        let result = self.s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = self.s[1] << 17;
        self.s[2] ^= self.s[0];
        self.s[3] ^= self.s[1];
        self.s[1] ^= self.s[2];
        self.s[0] ^= self.s[3];
        self.s[2] ^= t;
        self.s[3] = self.s[3].rotate_left(45);
        result
    }

    /// Uniform on (0, 1]: 53 random bits, never 0 (the logarithm of Box–Muller).
    fn uniform_open_zero(&mut self) -> f64 {
        ((self.next_u64() >> 11) + 1) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A standard normal deviate.
    pub fn normal(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        let r = (-2.0 * self.uniform_open_zero().ln()).sqrt();
        let phase = std::f64::consts::TAU * self.uniform_open_zero();
        let (s, c) = phase.sin_cos();
        self.spare = Some(r * s);
        r * c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The reference output of xoshiro256** from the state (1, 2, 3, 4) (the authors' C code).
    #[test]
    fn xoshiro_matches_the_reference_sequence() {
        let mut n = Noise {
            s: [1, 2, 3, 4],
            spare: None,
        };
        let first: Vec<u64> = (0..3).map(|_| n.next_u64()).collect();
        assert_eq!(first, [11520, 0, 1509978240]);
    }

    /// Mean and variance of 200 000 deviates: within 5 standard errors of 0 and 1
    /// (SE 1/√N = 2.2e-3 for the mean, √(2/N) = 3.2e-3 for the variance).
    #[test]
    fn deviates_are_standard_normal() {
        let mut n = Noise::for_record(7, 3);
        let count = 200_000;
        let x: Vec<f64> = (0..count).map(|_| n.normal()).collect();
        let mean = x.iter().sum::<f64>() / count as f64;
        let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / count as f64;
        let se = 1.0 / (count as f64).sqrt();
        assert!(mean.abs() < 5.0 * se, "mean {mean}");
        assert!((var - 1.0).abs() < 5.0 * se * 2f64.sqrt(), "variance {var}");
    }

    #[test]
    fn records_have_their_own_streams() {
        let a: Vec<u64> = (0..4).map(|_| Noise::for_record(1, 0).next_u64()).collect();
        let mut r0 = Noise::for_record(1, 0);
        let mut r1 = Noise::for_record(1, 1);
        let mut s2 = Noise::for_record(2, 0);
        assert_eq!(a[0], a[1]);
        let x = r0.next_u64();
        assert_ne!(x, r1.next_u64());
        assert_ne!(x, s2.next_u64());
    }
}
