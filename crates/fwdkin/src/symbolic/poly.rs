//! The representation: sums of terms `coefficient × monomial`, where a
//! monomial is a product of powers of symbols (lengths, prismatic joint
//! variables) and of sines and cosines of angle sums.
//!
//! An angle is a linear form `Σ kᵢ·xᵢ + offset` in angle symbols (joint
//! angles, angle parameters). Every trigonometric factor is kept canonical:
//! a right-angle offset is folded out (`cos(θ + π/2) = −sin θ`) and the first
//! coefficient is positive (`sin(θ2 − θ1)` is `−sin(θ1 − θ2)`), so that equal
//! factors compare equal and like terms collect.

use std::cmp::Ordering;
use std::collections::BTreeMap;
use std::f64::consts::FRAC_PI_2;
use std::hash::{Hash, Hasher};

/// Index of a symbol in a [`super::Symbols`] table.
pub type SymbolId = usize;

/// An `f64` with a total order, for use in keys (`-0.0` is stored as `0.0`).
#[derive(Clone, Copy, Debug)]
pub struct Real(f64);

impl Real {
    /// Wraps a value.
    pub fn new(v: f64) -> Real {
        Real(if v == 0.0 { 0.0 } else { v })
    }
    /// The value.
    pub fn get(self) -> f64 {
        self.0
    }
}

impl PartialEq for Real {
    fn eq(&self, other: &Real) -> bool {
        self.0.to_bits() == other.0.to_bits()
    }
}
impl Eq for Real {}
impl PartialOrd for Real {
    fn partial_cmp(&self, other: &Real) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Real {
    fn cmp(&self, other: &Real) -> Ordering {
        self.0.total_cmp(&other.0)
    }
}
impl Hash for Real {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.0.to_bits().hash(state)
    }
}

/// Whether two coefficients are equal up to rounding (relative 1e-12).
pub(crate) fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * a.abs().max(b.abs())
}

/// An angle: `Σ kᵢ·xᵢ + offset`, terms sorted by symbol, no zero coefficient.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Angle {
    terms: Vec<(SymbolId, Real)>,
    offset: Real,
}

impl Angle {
    /// The angle `k·x + offset`.
    pub fn new(terms: impl IntoIterator<Item = (SymbolId, f64)>, offset: f64) -> Angle {
        let mut map: BTreeMap<SymbolId, f64> = BTreeMap::new();
        for (s, k) in terms {
            *map.entry(s).or_insert(0.0) += k;
        }
        Angle {
            terms: map
                .into_iter()
                .filter(|(_, k)| *k != 0.0)
                .map(|(s, k)| (s, Real::new(k)))
                .collect(),
            offset: Real::new(offset),
        }
    }

    /// A constant angle.
    pub fn constant(offset: f64) -> Angle {
        Angle::new([], offset)
    }

    /// `(symbol, coefficient)` pairs, sorted by symbol.
    pub fn terms(&self) -> impl Iterator<Item = (SymbolId, f64)> + '_ {
        self.terms.iter().map(|&(s, k)| (s, k.get()))
    }

    /// The constant part.
    pub fn offset(&self) -> f64 {
        self.offset.get()
    }

    /// The coefficient of symbol `s` (0 if absent).
    pub fn coefficient(&self, s: SymbolId) -> f64 {
        self.terms
            .iter()
            .find(|(t, _)| *t == s)
            .map_or(0.0, |(_, k)| k.get())
    }

    /// Whether the angle has no symbol.
    pub fn is_constant(&self) -> bool {
        self.terms.is_empty()
    }

    /// `self + sign·other`.
    pub fn combine(&self, other: &Angle, sign: f64) -> Angle {
        Angle::new(
            self.terms()
                .chain(other.terms().map(|(s, k)| (s, sign * k))),
            self.offset() + sign * other.offset(),
        )
    }

    /// `−self`.
    pub fn neg(&self) -> Angle {
        Angle::new(self.terms().map(|(s, k)| (s, -k)), -self.offset())
    }

    /// `k·self`.
    pub fn scale(&self, k: f64) -> Angle {
        Angle::new(self.terms().map(|(s, c)| (s, k * c)), k * self.offset())
    }

    /// The value for symbol values `values`.
    pub fn eval(&self, values: &[f64]) -> f64 {
        self.terms
            .iter()
            .fold(self.offset(), |acc, &(s, k)| acc + k.get() * values[s])
    }
}

/// Sine or cosine.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Trig {
    /// cos (ordered first, so `c1s2` prints as a textbook writes it).
    Cos,
    /// sin.
    Sin,
}

impl Trig {
    /// The other function.
    pub fn other(self) -> Trig {
        match self {
            Trig::Cos => Trig::Sin,
            Trig::Sin => Trig::Cos,
        }
    }
}

/// A factor of a monomial.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Factor {
    /// A symbol (a length parameter, a prismatic joint variable).
    Symbol(SymbolId),
    /// `sin(angle)` or `cos(angle)`, canonical (see the module docs).
    Trig(Angle, Trig),
}

/// A product of factors with positive integer powers, sorted by factor.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub struct Monomial(Vec<(Factor, u32)>);

impl Monomial {
    /// The empty product, 1.
    pub fn one() -> Monomial {
        Monomial(Vec::new())
    }

    /// One factor, power 1.
    pub fn of(f: Factor) -> Monomial {
        Monomial(vec![(f, 1)])
    }

    /// One factor to a power (`p ≥ 1`).
    pub fn power(f: Factor, p: u32) -> Monomial {
        Monomial(vec![(f, p.max(1))])
    }

    /// The factors and their powers, sorted.
    pub fn factors(&self) -> &[(Factor, u32)] {
        &self.0
    }

    /// Whether this is the empty product.
    pub fn is_one(&self) -> bool {
        self.0.is_empty()
    }

    /// The product of two monomials.
    pub fn mul(&self, other: &Monomial) -> Monomial {
        let (a, b) = (&self.0, &other.0);
        let mut out = Vec::with_capacity(a.len() + b.len());
        let (mut i, mut j) = (0, 0);
        while i < a.len() && j < b.len() {
            match a[i].0.cmp(&b[j].0) {
                Ordering::Less => {
                    out.push(a[i].clone());
                    i += 1;
                }
                Ordering::Greater => {
                    out.push(b[j].clone());
                    j += 1;
                }
                Ordering::Equal => {
                    out.push((a[i].0.clone(), a[i].1 + b[j].1));
                    i += 1;
                    j += 1;
                }
            }
        }
        out.extend_from_slice(&a[i..]);
        out.extend_from_slice(&b[j..]);
        Monomial(out)
    }

    /// This monomial with the power of `f` lowered by `by` (`None` if it is lower than `by`).
    pub fn without(&self, f: &Factor, by: u32) -> Option<Monomial> {
        let mut out = self.0.clone();
        let i = out.iter().position(|(g, _)| g == f)?;
        match out[i].1.cmp(&by) {
            Ordering::Less => return None,
            Ordering::Equal => {
                out.remove(i);
            }
            Ordering::Greater => out[i].1 -= by,
        }
        Some(Monomial(out))
    }

    /// The largest symbol this monomial uses (`None` for 1): orders terms as
    /// a textbook does, along the chain.
    pub fn last_symbol(&self) -> Option<SymbolId> {
        self.0
            .iter()
            .flat_map(|(f, _)| match f {
                Factor::Symbol(s) => vec![*s],
                Factor::Trig(a, _) => a.terms().map(|(s, _)| s).collect(),
            })
            .max()
    }

    fn eval(&self, values: &[f64]) -> f64 {
        self.0.iter().fold(1.0, |acc, (f, p)| {
            let v = match f {
                Factor::Symbol(s) => values[*s],
                Factor::Trig(a, Trig::Cos) => a.eval(values).cos(),
                Factor::Trig(a, Trig::Sin) => a.eval(values).sin(),
            };
            acc * v.powi(*p as i32)
        })
    }
}

/// A symbolic expression: a sum of `coefficient × monomial` terms.
///
/// Build it from constants, symbols and [`SymExpr::trig`], combine it with
/// `+ - *` (on references), evaluate it with [`SymExpr::eval`], differentiate
/// it with [`SymExpr::diff`]; [`super::SymbolicFk`] prints it.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct SymExpr {
    terms: BTreeMap<Monomial, f64>,
}

impl SymExpr {
    /// This expression simplified as the symbolic back end simplifies every
    /// result: angle-sum identities folded (`c1c2 − s1s2 → c12`) and
    /// `sin² + cos²` folded to 1.
    pub fn simplified(&self) -> SymExpr {
        let mut e = self.clone();
        super::simplify::fold(&mut e);
        e
    }

    /// 0.
    pub fn zero() -> SymExpr {
        SymExpr::default()
    }

    /// A number.
    pub fn constant(v: f64) -> SymExpr {
        let mut e = SymExpr::zero();
        if v != 0.0 {
            e.terms.insert(Monomial::one(), v);
        }
        e
    }

    /// A symbol.
    pub fn symbol(s: SymbolId) -> SymExpr {
        SymExpr::term(1.0, Monomial::of(Factor::Symbol(s)))
    }

    /// `k · m`.
    pub fn term(k: f64, m: Monomial) -> SymExpr {
        let mut e = SymExpr::zero();
        if k != 0.0 {
            e.terms.insert(m, k);
        }
        e
    }

    /// `cos(angle)` or `sin(angle)`, canonical: an offset within 1e-12 of a
    /// multiple of π/2 folds exactly, the first coefficient is made positive,
    /// and a constant angle gives a number.
    pub fn trig(kind: Trig, angle: &Angle) -> SymExpr {
        let mut angle = angle.clone();
        let mut kind = kind;
        let mut sign = 1.0;
        let k = (angle.offset() / FRAC_PI_2).round();
        if k != 0.0 && (angle.offset() - k * FRAC_PI_2).abs() < 1e-12 && k.abs() < 1e6 {
            angle.offset = Real::new(0.0);
            // cos(x + kπ/2), sin(x + kπ/2) in terms of cos x, sin x.
            let (new_kind, s) = match ((k as i64).rem_euclid(4), kind) {
                (1, Trig::Cos) => (Trig::Sin, -1.0),
                (1, Trig::Sin) => (Trig::Cos, 1.0),
                (2, t) => (t, -1.0),
                (3, Trig::Cos) => (Trig::Sin, 1.0),
                (3, Trig::Sin) => (Trig::Cos, -1.0),
                (_, t) => (t, 1.0),
            };
            kind = new_kind;
            sign = s;
        } else if angle.offset().abs() < 1e-12 {
            angle.offset = Real::new(0.0);
        }
        if angle.is_constant() {
            let (s, c) = crate::pose::exact_sin_cos(angle.offset());
            return SymExpr::constant(sign * if kind == Trig::Cos { c } else { s });
        }
        if angle.terms[0].1.get() < 0.0 {
            angle = angle.neg();
            if kind == Trig::Sin {
                sign = -sign;
            }
        }
        SymExpr::term(sign, Monomial::of(Factor::Trig(angle, kind)))
    }

    /// `cos(angle)`.
    pub fn cos(angle: &Angle) -> SymExpr {
        SymExpr::trig(Trig::Cos, angle)
    }

    /// `sin(angle)`.
    pub fn sin(angle: &Angle) -> SymExpr {
        SymExpr::trig(Trig::Sin, angle)
    }

    /// The terms, in the map's order.
    pub fn terms(&self) -> impl Iterator<Item = (&Monomial, f64)> {
        self.terms.iter().map(|(m, k)| (m, *k))
    }

    /// Number of terms.
    #[allow(clippy::len_without_is_empty)] // `is_zero` is the emptiness test
    pub fn len(&self) -> usize {
        self.terms.len()
    }

    /// Whether this is 0.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// The value, if this is a number.
    pub fn as_constant(&self) -> Option<f64> {
        match self.terms.len() {
            0 => Some(0.0),
            1 => self.terms.get(&Monomial::one()).copied(),
            _ => None,
        }
    }

    /// The coefficient of monomial `m` (0 if absent).
    pub fn coefficient(&self, m: &Monomial) -> f64 {
        self.terms.get(m).copied().unwrap_or(0.0)
    }

    /// Adds `k · m`, dropping a coefficient that cancels to rounding noise.
    pub fn add_term(&mut self, k: f64, m: Monomial) {
        if k == 0.0 {
            return;
        }
        match self.terms.get_mut(&m) {
            None => {
                self.terms.insert(m, k);
            }
            Some(c) => {
                let sum = *c + k;
                if sum.abs() <= 1e-14 * (c.abs() + k.abs()) {
                    self.terms.remove(&m);
                } else {
                    *c = sum;
                }
            }
        }
    }

    /// Removes the term of monomial `m`, returning its coefficient.
    pub(crate) fn remove(&mut self, m: &Monomial) -> Option<f64> {
        self.terms.remove(m)
    }

    /// `self += k · other`.
    pub fn add_scaled(&mut self, k: f64, other: &SymExpr) {
        for (m, c) in &other.terms {
            self.add_term(k * c, m.clone());
        }
    }

    /// `k · self`.
    pub fn scale(&self, k: f64) -> SymExpr {
        let mut out = SymExpr::zero();
        out.add_scaled(k, self);
        out
    }

    /// `self · other`.
    pub fn mul(&self, other: &SymExpr) -> SymExpr {
        let mut out = SymExpr::zero();
        for (ma, ka) in &self.terms {
            for (mb, kb) in &other.terms {
                out.add_term(ka * kb, ma.mul(mb));
            }
        }
        out
    }

    /// The value for symbol values `values` (indexed by [`SymbolId`]).
    pub fn eval(&self, values: &[f64]) -> f64 {
        self.terms
            .iter()
            .map(|(m, k)| k * m.eval(values))
            .sum::<f64>()
    }

    /// `∂self/∂s`, angle-sum identities folded.
    pub fn diff(&self, s: SymbolId) -> SymExpr {
        let mut out = SymExpr::zero();
        for (m, k) in &self.terms {
            for (f, p) in m.factors() {
                let df = match f {
                    Factor::Symbol(t) if *t == s => SymExpr::constant(1.0),
                    Factor::Symbol(_) => continue,
                    Factor::Trig(a, kind) => {
                        let c = a.coefficient(s);
                        if c == 0.0 {
                            continue;
                        }
                        match kind {
                            Trig::Cos => SymExpr::sin(a).scale(-c),
                            Trig::Sin => SymExpr::cos(a).scale(c),
                        }
                    }
                };
                let rest = m.without(f, 1).expect("the factor is in the monomial");
                out.add_scaled(k * f64::from(*p), &df.mul(&SymExpr::term(1.0, rest)));
            }
        }
        super::simplify::fold(&mut out);
        out
    }

    /// Symbols used anywhere in the expression, sorted.
    pub fn symbols(&self) -> Vec<SymbolId> {
        let mut out: Vec<SymbolId> = self
            .terms
            .keys()
            .flat_map(|m| m.factors().iter())
            .flat_map(|(f, _)| match f {
                Factor::Symbol(s) => vec![*s],
                Factor::Trig(a, _) => a.terms().map(|(s, _)| s).collect(),
            })
            .collect();
        out.sort_unstable();
        out.dedup();
        out
    }
}

impl std::ops::Add for &SymExpr {
    type Output = SymExpr;
    fn add(self, rhs: &SymExpr) -> SymExpr {
        let mut out = self.clone();
        out.add_scaled(1.0, rhs);
        out
    }
}

impl std::ops::Sub for &SymExpr {
    type Output = SymExpr;
    fn sub(self, rhs: &SymExpr) -> SymExpr {
        let mut out = self.clone();
        out.add_scaled(-1.0, rhs);
        out
    }
}

impl std::ops::Mul for &SymExpr {
    type Output = SymExpr;
    fn mul(self, rhs: &SymExpr) -> SymExpr {
        SymExpr::mul(self, rhs)
    }
}

impl std::ops::Neg for &SymExpr {
    type Output = SymExpr;
    fn neg(self) -> SymExpr {
        self.scale(-1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn right_angle_offsets_fold_exactly_and_others_stay() {
        let a = Angle::new([(0, 1.0)], FRAC_PI_2);
        // cos(θ + π/2) = −sin θ
        assert_eq!(
            SymExpr::cos(&a),
            SymExpr::sin(&Angle::new([(0, 1.0)], 0.0)).scale(-1.0)
        );
        // A numeric π/2 that is 1e-13 off still folds; cos(π/2) is exactly 0.
        assert_eq!(
            SymExpr::cos(&Angle::constant(FRAC_PI_2 + 1e-13)),
            SymExpr::zero()
        );
        assert_eq!(
            SymExpr::sin(&Angle::constant(-PI / 2.0)).as_constant(),
            Some(-1.0)
        );
        // 0.3 stays.
        let b = Angle::new([(0, 1.0)], 0.3);
        let e = SymExpr::cos(&b);
        assert_eq!(e.len(), 1);
        assert_eq!(
            e.terms().next().unwrap().0.factors()[0].0,
            Factor::Trig(b, Trig::Cos)
        );
        assert_eq!(
            SymExpr::cos(&Angle::constant(0.3)).as_constant(),
            Some(0.3f64.cos())
        );
    }

    #[test]
    fn negative_first_coefficient_is_made_positive() {
        let a = Angle::new([(0, -1.0), (1, 1.0)], 0.0);
        let e = SymExpr::sin(&a);
        let (m, k) = e.terms().next().unwrap();
        assert_eq!(k, -1.0);
        assert_eq!(
            m.factors()[0].0,
            Factor::Trig(Angle::new([(0, 1.0), (1, -1.0)], 0.0), Trig::Sin)
        );
        assert_eq!(SymExpr::cos(&a.neg()), SymExpr::cos(&a));
    }

    #[test]
    fn products_collect_and_cancel() {
        let x = SymExpr::symbol(0);
        let y = SymExpr::symbol(1);
        let sum = &x + &y;
        let diff = &x - &y;
        // (x + y)(x − y) = x² − y²
        let p = &sum * &diff;
        assert_eq!(p.len(), 2);
        assert_eq!(p.eval(&[3.0, 2.0]), 5.0);
        assert!((&p - &p).is_zero());
    }

    #[test]
    fn derivative_of_trig_terms() {
        // d/dθ1 [l·cos(θ1 + θ2)] = −l·sin(θ1 + θ2)
        let a = Angle::new([(0, 1.0), (1, 1.0)], 0.0);
        let e = &SymExpr::symbol(2) * &SymExpr::cos(&a);
        let d = e.diff(0);
        let v = [0.3, -0.2, 1.5];
        assert!((d.eval(&v) + 1.5 * (0.1f64).sin()).abs() < 1e-15);
        assert!(e.diff(2).eval(&v) - (0.1f64).cos() == 0.0);
    }
}
