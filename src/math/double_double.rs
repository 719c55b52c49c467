//! Double-double arithmetic (a value as hi + lo, about 32 significant digits), for one job:
//! an independent truth for how far a rotation's angle is from 0 or 180°, computed from the
//! matrix's own entries without forming the angle first, against which the lesson measures
//! acos and atan2 (a claim about accuracy needs a yardstick that is not one of the methods).

use glam::DMat3;

/// hi + lo, |lo| at most half an ulp of hi.
#[derive(Clone, Copy, Debug)]
struct Dd(f64, f64);

impl Dd {
    fn of(a: f64) -> Dd {
        Dd(a, 0.0)
    }

    /// a + b exactly, as the rounded sum and its error (Knuth's two-sum).
    fn two_sum(a: f64, b: f64) -> Dd {
        let s = a + b;
        let bb = s - a;
        Dd(s, (a - (s - bb)) + (b - bb))
    }

    fn add(self, o: Dd) -> Dd {
        let Dd(s, e) = Dd::two_sum(self.0, o.0);
        Dd::two_sum(s, e + self.1 + o.1)
    }

    fn neg(self) -> Dd {
        Dd(-self.0, -self.1)
    }

    /// The product, its error from a fused multiply-add.
    fn mul(self, o: Dd) -> Dd {
        let p = self.0 * o.0;
        let e = self.0.mul_add(o.0, -p) + self.0 * o.1 + self.1 * o.0;
        Dd::two_sum(p, e)
    }

    /// One Newton step from the f64 quotient: q + (self − q o)/o.
    fn div(self, o: Dd) -> Dd {
        let q = self.0 / o.0;
        let r = self.add(Dd::of(q).mul(o).neg());
        Dd::of(q).add(Dd::of(r.0 / o.0))
    }

    /// One Newton step from the f64 root.
    fn sqrt(self) -> Dd {
        let y = self.0.sqrt();
        if y == 0.0 {
            return Dd::of(0.0);
        }
        let r = self.add(Dd::of(y).mul(Dd::of(y)).neg());
        Dd::of(y).add(Dd::of(r.0 / (2.0 * y)))
    }

    fn value(self) -> f64 {
        self.0 + self.1
    }
}

/// atan t for |t| < 0.02, by its series t − t³/3 + t⁵/5 − … to 32 digits.
fn small_atan(t: Dd) -> Dd {
    let t2 = t.mul(t);
    let (mut term, mut sum) = (t, t);
    for n in 1..16 {
        term = term.mul(t2).neg();
        sum = sum.add(term.mul(Dd::of(1.0 / f64::from(2 * n + 1))));
    }
    sum
}

/// How far the angle that `x` turns is from 0 (`from_half_turn` false) or from 180°
/// (true), in radians: atan(s/c) with s = ‖vee(x − xᵀ)‖/2 and c = ±(tr x − 1)/2, every step
/// in double-double arithmetic on the entries as they are. For angles within about 1° of
/// that end (where the series converges to 32 digits); `None` farther away.
pub fn gap_from_end(x: &DMat3, from_half_turn: bool) -> Option<f64> {
    let e = |row: usize, col: usize| x.col(col)[row];
    let difference = |a: f64, b: f64| Dd::two_sum(a, -b);
    let d = [
        difference(e(2, 1), e(1, 2)),
        difference(e(0, 2), e(2, 0)),
        difference(e(1, 0), e(0, 1)),
    ];
    let half_sin = d[0]
        .mul(d[0])
        .add(d[1].mul(d[1]))
        .add(d[2].mul(d[2]))
        .sqrt()
        .mul(Dd::of(0.5));
    let trace = Dd::of(e(0, 0)).add(Dd::of(e(1, 1))).add(Dd::of(e(2, 2)));
    let sign = if from_half_turn { -0.5 } else { 0.5 };
    let cos = trace.add(Dd::of(-1.0)).mul(Dd::of(sign));
    if cos.0 <= 0.0 {
        return None;
    }
    let t = half_sin.div(cos);
    (t.0.abs() < 0.02).then(|| small_atan(t).value())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn double_double_keeps_the_digits_f64_drops() {
        // (1 + 2⁻⁶⁰)² − 1 = 2⁻⁵⁹ + 2⁻¹²⁰, which f64 rounds to 0.
        let a = Dd::of(1.0).add(Dd::of(2f64.powi(-60)));
        let square = a.mul(a).add(Dd::of(-1.0));
        assert_eq!(square.value(), 2f64.powi(-59) + 2f64.powi(-120));
        let two = Dd::of(2.0).sqrt();
        assert!(two.mul(two).add(Dd::of(-2.0)).value().abs() < 1e-31);
        let third = Dd::of(1.0).div(Dd::of(3.0));
        assert!(third.mul(Dd::of(3.0)).add(Dd::of(-1.0)).value().abs() < 1e-31);
        // The series against f64's atan where f64 is exact enough to compare.
        for t in [1e-3, 0.01, 0.019] {
            let a = small_atan(Dd::of(t)).value();
            assert!((a - t.atan()).abs() <= 2.0 * f64::EPSILON * t, "{t}");
        }
    }

    #[test]
    fn the_gap_agrees_with_f64_where_f64_is_exact_and_is_none_far_from_an_end() {
        use crate::math::axis_angle::rodrigues;
        let k = glam::DVec3::new(1.0, 2.0, 2.0) / 3.0;
        // 0.5°: the gap atan2 forms directly in f64 keeps about 15 digits.
        let near = rodrigues(k, std::f64::consts::PI - 0.5f64.to_radians());
        let gap = gap_from_end(&near, true).unwrap();
        assert!((gap - 0.5f64.to_radians()).abs() < 1e-14, "{gap}");
        let small = rodrigues(k, 0.5f64.to_radians());
        assert!((gap_from_end(&small, false).unwrap() - 0.5f64.to_radians()).abs() < 1e-14);
        assert_eq!(gap_from_end(&rodrigues(k, 1.0), true), None);
        assert_eq!(gap_from_end(&rodrigues(k, 1.0), false), None);
    }
}
