//! Simplification to the textbook form: pairs of terms that make an
//! angle-sum identity fold into one term (`c1c2 − s1s2 → c12`,
//! `s1c2 + c1s2 → s12`, `c1c2 + s1s2 → cos(θ1 − θ2)`), and `s² + c²` folds to 1.
//!
//! Working on whole terms (coefficient and the rest of the monomial must
//! match) keeps this a cheap pattern match on the representation, with no
//! general rewriting.

use super::poly::{close, Factor, Monomial, SymExpr, Trig};

/// Folds angle-sum identities and `sin² + cos²` until nothing changes.
pub fn fold(e: &mut SymExpr) {
    loop {
        let mut changed = false;
        let keys: Vec<Monomial> = e.terms().map(|(m, _)| m.clone()).collect();
        for m in keys {
            let k = e.coefficient(&m);
            if k == 0.0 {
                continue; // already folded into another term in this pass
            }
            if fold_pair(e, &m, k) || fold_pythagoras(e, &m, k) {
                changed = true;
            }
        }
        if !changed {
            return;
        }
    }
}

/// Tries every pair of trig factors of term `k·m` against its partner term.
fn fold_pair(e: &mut SymExpr, m: &Monomial, k: f64) -> bool {
    let trig: Vec<(usize, &Factor)> = m
        .factors()
        .iter()
        .enumerate()
        .filter(|(_, (f, p))| *p == 1 && matches!(f, Factor::Trig(..)))
        .map(|(i, (f, _))| (i, f))
        .collect();
    for x in 0..trig.len() {
        for y in x + 1..trig.len() {
            let (Factor::Trig(a, fa), Factor::Trig(b, fb)) = (trig[x].1, trig[y].1) else {
                unreachable!()
            };
            let rest = m
                .without(trig[x].1, 1)
                .and_then(|r| r.without(trig[y].1, 1))
                .expect("both factors are in the monomial");
            let partner = rest
                .mul(&Monomial::of(Factor::Trig(a.clone(), fa.other())))
                .mul(&Monomial::of(Factor::Trig(b.clone(), fb.other())));
            // `c(A)·s(A)` is its own partner: one term, not the two of an
            // identity (folding it gave `s(2A)`, twice its value).
            if partner == *m {
                continue;
            }
            let k2 = e.coefficient(&partner);
            if k2 == 0.0 {
                continue;
            }
            let same = close(k2, k);
            if !same && !close(k2, -k) {
                continue;
            }
            // k·f(A)g(B) + k2·f'(A)g'(B), with k2 = ±k.
            let folded = match (fa, fb, same) {
                // c c − s s = c(A+B); c c + s s = c(A−B)
                (Trig::Cos, Trig::Cos, false) => SymExpr::cos(&a.combine(b, 1.0)).scale(k),
                (Trig::Cos, Trig::Cos, true) => SymExpr::cos(&a.combine(b, -1.0)).scale(k),
                // s s − c c = −c(A+B); s s + c c = c(A−B)
                (Trig::Sin, Trig::Sin, false) => SymExpr::cos(&a.combine(b, 1.0)).scale(-k),
                (Trig::Sin, Trig::Sin, true) => SymExpr::cos(&a.combine(b, -1.0)).scale(k),
                // s c + c s = s(A+B); s c − c s = s(A−B)
                (Trig::Sin, Trig::Cos, true) | (Trig::Cos, Trig::Sin, true) => {
                    SymExpr::sin(&a.combine(b, 1.0)).scale(k)
                }
                (Trig::Sin, Trig::Cos, false) => SymExpr::sin(&a.combine(b, -1.0)).scale(k),
                (Trig::Cos, Trig::Sin, false) => SymExpr::sin(&b.combine(a, -1.0)).scale(k),
            };
            e.remove(m);
            e.remove(&partner);
            e.add_scaled(1.0, &folded.mul(&SymExpr::term(1.0, rest)));
            return true;
        }
    }
    false
}

/// `k·M·s(A)² + k·M·c(A)² → k·M`.
fn fold_pythagoras(e: &mut SymExpr, m: &Monomial, k: f64) -> bool {
    for (f, p) in m.factors() {
        let Factor::Trig(a, Trig::Sin) = f else {
            continue;
        };
        if *p < 2 {
            continue;
        }
        let rest = m.without(f, 2).expect("power checked");
        let partner = rest.mul(&Monomial::power(Factor::Trig(a.clone(), Trig::Cos), 2));
        let k2 = e.coefficient(&partner);
        if k2 != 0.0 && close(k, k2) {
            e.remove(m);
            e.remove(&partner);
            e.add_term(k, rest);
            return true;
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::super::poly::Angle;
    use super::*;

    fn th(i: usize) -> Angle {
        Angle::new([(i, 1.0)], 0.0)
    }

    #[test]
    fn angle_sums_fold_through_three_joints() {
        // Rz(θ1)·Rz(θ2)·Rz(θ3) entry (0,0), expanded by hand.
        let (c, s) = (|i| SymExpr::cos(&th(i)), |i| SymExpr::sin(&th(i)));
        let c12 = &(&c(0) * &c(1)) - &(&s(0) * &s(1));
        let s12 = &(&s(0) * &c(1)) + &(&c(0) * &s(1));
        let mut e = &(&c12 * &c(2)) - &(&s12 * &s(2));
        // Expand fully first, so that the fold has to find the pairs itself.
        assert_eq!(e.len(), 4);
        fold(&mut e);
        assert_eq!(
            e,
            SymExpr::cos(&Angle::new([(0, 1.0), (1, 1.0), (2, 1.0)], 0.0))
        );
    }

    #[test]
    fn difference_angles_and_pythagoras() {
        let (c, s) = (|i| SymExpr::cos(&th(i)), |i| SymExpr::sin(&th(i)));
        // s2c1 − c2s1 = sin(θ2 − θ1) = −sin(θ1 − θ2)
        let mut e = &(&s(1) * &c(0)) - &(&c(1) * &s(0));
        fold(&mut e);
        assert_eq!(
            e,
            SymExpr::sin(&Angle::new([(0, 1.0), (1, -1.0)], 0.0)).scale(-1.0)
        );
        // l·(s1² + c1²) = l
        let l = SymExpr::symbol(5);
        let mut e = &(&(&s(0) * &s(0)) + &(&c(0) * &c(0))) * &l;
        fold(&mut e);
        assert_eq!(e, l);
    }

    #[test]
    fn unequal_coefficients_do_not_fold() {
        let (c, s) = (|i| SymExpr::cos(&th(i)), |i| SymExpr::sin(&th(i)));
        let mut e = &(&c(0) * &c(1)) - &(&s(0) * &s(1)).scale(2.0);
        fold(&mut e);
        assert_eq!(e.len(), 2);
    }
}
