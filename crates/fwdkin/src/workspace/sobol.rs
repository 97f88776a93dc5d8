//! Sobol low-discrepancy points in up to [`MAX_DIMS`] dimensions, with the
//! direction numbers of Joe & Kuo (`new-joe-kuo-6.21201`, dimensions 2–32),
//! 32-bit, in Gray-code order (Antonov–Saleev), optionally digitally shifted.
//!
//! S. Joe and F. Y. Kuo, "Constructing Sobol sequences with better
//! two-dimensional projections", SIAM J. Sci. Comput. 30 (2008) 2635–2654.

/// The most dimensions this generator supports.
pub const MAX_DIMS: usize = 32;

/// `(s, a, m_1..m_s)` for dimensions 2..=32: degree of the primitive
/// polynomial, its inner coefficients as bits, and the initial direction
/// numbers (Joe & Kuo's table, `new-joe-kuo-6.21201`).
const JOE_KUO: [(u32, u32, &[u32]); MAX_DIMS - 1] = [
    (1, 0, &[1]),
    (2, 1, &[1, 3]),
    (3, 1, &[1, 3, 1]),
    (3, 2, &[1, 1, 1]),
    (4, 1, &[1, 1, 3, 3]),
    (4, 4, &[1, 3, 5, 13]),
    (5, 2, &[1, 1, 5, 5, 17]),
    (5, 4, &[1, 1, 5, 5, 5]),
    (5, 7, &[1, 1, 7, 11, 19]),
    (5, 11, &[1, 1, 5, 1, 1]),
    (5, 13, &[1, 1, 1, 3, 11]),
    (5, 14, &[1, 3, 5, 5, 31]),
    (6, 1, &[1, 3, 3, 9, 7, 49]),
    (6, 13, &[1, 1, 1, 15, 21, 21]),
    (6, 16, &[1, 3, 1, 13, 27, 49]),
    (6, 19, &[1, 1, 1, 15, 7, 5]),
    (6, 22, &[1, 3, 1, 15, 13, 25]),
    (6, 25, &[1, 1, 5, 5, 19, 61]),
    (7, 1, &[1, 3, 7, 11, 23, 15, 103]),
    (7, 4, &[1, 3, 7, 13, 13, 15, 69]),
    (7, 7, &[1, 1, 3, 13, 7, 35, 63]),
    (7, 8, &[1, 3, 5, 9, 1, 25, 53]),
    (7, 14, &[1, 3, 1, 13, 9, 35, 107]),
    (7, 19, &[1, 3, 1, 5, 27, 61, 31]),
    (7, 21, &[1, 1, 5, 11, 19, 41, 61]),
    (7, 28, &[1, 3, 5, 3, 3, 13, 69]),
    (7, 31, &[1, 1, 7, 13, 1, 19, 1]),
    (7, 32, &[1, 3, 7, 5, 13, 19, 59]),
    (7, 37, &[1, 1, 3, 9, 25, 29, 41]),
    (7, 41, &[1, 3, 5, 13, 23, 1, 55]),
    (7, 42, &[1, 3, 7, 3, 13, 59, 17]),
];

/// Direction numbers of one dimension: `v[k]` is XORed in when bit `k` of the
/// Gray code of the index is set.
fn direction_numbers(dim: usize) -> [u32; 32] {
    let mut v = [0u32; 32];
    if dim == 0 {
        for (k, vk) in v.iter_mut().enumerate() {
            *vk = 1 << (31 - k);
        }
        return v;
    }
    let (s, a, m) = JOE_KUO[dim - 1];
    let s = s as usize;
    for k in 0..32 {
        v[k] = if k < s {
            m[k] << (31 - k)
        } else {
            let mut x = v[k - s] ^ (v[k - s] >> s);
            for j in 1..s {
                if (a >> (s - 1 - j)) & 1 == 1 {
                    x ^= v[k - j];
                }
            }
            x
        };
    }
    v
}

/// A Sobol sequence generator; [`Sobol::seek`] then [`Sobol::next_point`].
#[derive(Clone, Debug)]
pub struct Sobol {
    v: Vec<[u32; 32]>,
    shift: Vec<u32>,
    x: Vec<u32>,
    index: u64,
}

impl Sobol {
    /// A generator for `dims` dimensions (`1..=MAX_DIMS`), unshifted.
    pub fn new(dims: usize) -> Sobol {
        assert!(
            dims <= MAX_DIMS,
            "Sobol supports up to {MAX_DIMS} dimensions"
        );
        Sobol {
            v: (0..dims).map(direction_numbers).collect(),
            shift: vec![0; dims],
            x: vec![0; dims],
            index: 0,
        }
    }

    /// The same generator with a digital shift (each coordinate XORed with a
    /// fixed random word): still a (t, s)-sequence, different for each seed.
    pub fn with_shift(mut self, shift: Vec<u32>) -> Sobol {
        assert_eq!(shift.len(), self.v.len());
        self.shift = shift;
        self
    }

    /// Positions the generator so that the next point is point `index`.
    pub fn seek(&mut self, index: u64) {
        assert!(index < 1 << 32, "a 32-bit Sobol sequence has 2^32 points");
        let gray = index ^ (index >> 1);
        for (x, v) in self.x.iter_mut().zip(&self.v) {
            *x = 0;
            for (k, vk) in v.iter().enumerate() {
                if (gray >> k) & 1 == 1 {
                    *x ^= vk;
                }
            }
        }
        self.index = index;
    }

    /// Writes the current point (coordinates in `[0, 1)`) into `out` and advances.
    #[inline]
    pub fn next_point(&mut self, out: &mut [f64]) {
        const SCALE: f64 = 1.0 / 4_294_967_296.0;
        for ((o, &x), &s) in out.iter_mut().zip(&self.x).zip(&self.shift) {
            *o = (x ^ s) as f64 * SCALE;
        }
        self.index += 1;
        // Gray-code order: point i differs from point i−1 by v[ctz(i)].
        let c = self.index.trailing_zeros() as usize;
        if c < 32 {
            for (x, v) in self.x.iter_mut().zip(&self.v) {
                *x ^= v[c];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_points_match_joe_kuo() {
        // The first points of Joe & Kuo's generator in 3 dimensions.
        let expected = [
            [0.0, 0.0, 0.0],
            [0.5, 0.5, 0.5],
            [0.75, 0.25, 0.25],
            [0.25, 0.75, 0.75],
            [0.375, 0.375, 0.625],
            [0.875, 0.875, 0.125],
            [0.625, 0.125, 0.875],
            [0.125, 0.625, 0.375],
            [0.1875, 0.3125, 0.9375],
            [0.6875, 0.8125, 0.4375],
        ];
        let mut s = Sobol::new(3);
        let mut p = [0.0; 3];
        for e in expected {
            s.next_point(&mut p);
            assert_eq!(p, e);
        }
    }

    #[test]
    fn seek_gives_the_same_points_as_stepping() {
        let mut a = Sobol::new(MAX_DIMS);
        let mut b = Sobol::new(MAX_DIMS);
        let (mut pa, mut pb) = ([0.0; MAX_DIMS], [0.0; MAX_DIMS]);
        for _ in 0..1000 {
            a.next_point(&mut pa);
        }
        b.seek(1000);
        a.next_point(&mut pa);
        b.next_point(&mut pb);
        assert_eq!(pa, pb);
    }

    /// Whether the degree-`s` polynomial `x^s + a_1 x^{s-1} + … + 1` is
    /// primitive over GF(2): `x` has multiplicative order exactly `2^s − 1`.
    fn is_primitive(s: u32, a: u32) -> bool {
        let poly = (1u64 << s) | ((a as u64) << 1) | 1;
        let order = (1u64 << s) - 1;
        let mulx = |p: u64| {
            let q = p << 1;
            if q >> s & 1 == 1 {
                q ^ poly
            } else {
                q
            }
        };
        let mut p = 1u64;
        for k in 1..=order {
            p = mulx(p);
            if p == 1 {
                return k == order;
            }
        }
        false
    }

    #[test]
    fn table_polynomials_are_primitive_and_direction_numbers_valid() {
        for (d, &(s, a, m)) in JOE_KUO.iter().enumerate() {
            assert!(is_primitive(s, a), "dimension {}: s={s} a={a}", d + 2);
            assert_eq!(m.len(), s as usize);
            for (k, &mk) in m.iter().enumerate() {
                assert!(mk % 2 == 1 && mk < 1 << (k + 1), "dimension {}", d + 2);
            }
        }
    }

    #[test]
    fn every_dimension_stratifies_each_dyadic_interval() {
        // A Sobol sequence is a (0,1)-sequence in each coordinate: the first
        // 2^m points put exactly one point in each interval [k/2^m, (k+1)/2^m).
        let m = 10;
        let mut s = Sobol::new(MAX_DIMS);
        let mut p = [0.0; MAX_DIMS];
        let mut counts = vec![[0u32; 1 << 10]; MAX_DIMS];
        for _ in 0..1 << m {
            s.next_point(&mut p);
            for (c, x) in counts.iter_mut().zip(p) {
                c[(x * (1 << m) as f64) as usize] += 1;
            }
        }
        assert!(counts.iter().all(|c| c.iter().all(|&n| n == 1)));
    }
}
