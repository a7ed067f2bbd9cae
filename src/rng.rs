//! The Mersenne Twister MT19937 (Matsumoto & Nishimura 1998), the generator of both CPython's
//! `random` module and ESyS's packers (boost's `mt19937`). Two seedings: `init_genrand(s)` (boost
//! `seed(s)`, and ESyS's default state, seed 5489) and `init_by_array(key)` (CPython's
//! `random.seed(n)`, with `key` the 32-bit words of |n|, least significant first).

const N: usize = 624;
const M: usize = 397;

#[derive(Clone)]
pub struct Mt19937 {
    mt: [u32; N],
    i: usize,
}

impl Mt19937 {
    /// `init_genrand(s)`.
    pub fn new(seed: u32) -> Mt19937 {
        let mut mt = [0u32; N];
        mt[0] = seed;
        for k in 1..N {
            mt[k] = 1_812_433_253u32
                .wrapping_mul(mt[k - 1] ^ (mt[k - 1] >> 30))
                .wrapping_add(k as u32);
        }
        Mt19937 { mt, i: N }
    }

    /// `init_by_array(key)`.
    pub fn by_array(key: &[u32]) -> Mt19937 {
        let mut g = Mt19937::new(19_650_218);
        let mt = &mut g.mt;
        let (mut i, mut j) = (1usize, 0usize);
        let len = key.len().max(1);
        for _ in 0..N.max(len) {
            let prev = mt[i - 1] ^ (mt[i - 1] >> 30);
            mt[i] = (mt[i] ^ prev.wrapping_mul(1_664_525))
                .wrapping_add(key.get(j).copied().unwrap_or(0))
                .wrapping_add(j as u32);
            i += 1;
            j += 1;
            if i >= N {
                mt[0] = mt[N - 1];
                i = 1;
            }
            if j >= len {
                j = 0;
            }
        }
        for _ in 0..N - 1 {
            let prev = mt[i - 1] ^ (mt[i - 1] >> 30);
            mt[i] = (mt[i] ^ prev.wrapping_mul(1_566_083_941)).wrapping_sub(i as u32);
            i += 1;
            if i >= N {
                mt[0] = mt[N - 1];
                i = 1;
            }
        }
        mt[0] = 0x8000_0000;
        g
    }

    pub fn next_u32(&mut self) -> u32 {
        if self.i >= N {
            for k in 0..N {
                let y = (self.mt[k] & 0x8000_0000) | (self.mt[(k + 1) % N] & 0x7fff_ffff);
                let mag = if y & 1 == 1 { 0x9908_b0df } else { 0 };
                self.mt[k] = self.mt[(k + M) % N] ^ (y >> 1) ^ mag;
            }
            self.i = 0;
        }
        let mut y = self.mt[self.i];
        self.i += 1;
        y ^= y >> 11;
        y ^= (y << 7) & 0x9d2c_5680;
        y ^= (y << 15) & 0xefc6_0000;
        y ^ (y >> 18)
    }

    /// CPython's `random.random()`: 53 bits, `(a 2^26 + b) / 2^53`.
    pub fn random(&mut self) -> f64 {
        let a = (self.next_u32() >> 5) as f64;
        let b = (self.next_u32() >> 6) as f64;
        (a * 67_108_864.0 + b) * (1.0 / 9_007_199_254_740_992.0)
    }

    /// CPython's `getrandbits(k)` for 1 <= k <= 64.
    pub fn bits(&mut self, k: u32) -> u64 {
        if k <= 32 {
            return (self.next_u32() >> (32 - k)) as u64;
        }
        let lo = self.next_u32() as u64;
        let hi = (self.next_u32() >> (64 - k)) as u64;
        (hi << 32) | lo
    }

    /// CPython's `_randbelow(n)` (n >= 1): rejection sampling on `n.bit_length()` bits.
    pub fn below(&mut self, n: u64) -> u64 {
        let k = 64 - n.leading_zeros();
        loop {
            let r = self.bits(k);
            if r < n {
                return r;
            }
        }
    }
}

/// CPython's `random.seed(n)` for an int: the words of |n|.
pub fn python_seeded(n: i64) -> Mt19937 {
    let mut a = n.unsigned_abs();
    let mut key = Vec::new();
    while a > 0 {
        key.push(a as u32);
        a >>= 32;
    }
    if key.is_empty() {
        key.push(0);
    }
    Mt19937::by_array(&key)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_streams() {
        // the first output of init_genrand(5489) (boost's default mt19937)
        assert_eq!(Mt19937::new(5489).next_u32(), 3_499_211_612);
        // CPython 3: random.seed(42); random.random() == 0.6394267984578837
        assert_eq!(python_seeded(42).random(), 0.6394267984578837);
    }
}
