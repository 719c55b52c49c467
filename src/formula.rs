//! A formula of the lecture as data (a hint's, a lesson step's): one definition gives the text a student reads ("atan2(R₂₃, R₁₃)"),
//! the same text with the exercise's numbers put in, and the value a student who follows it
//! gets, so that a test can follow every hint the way its text says. Pure.

use crate::shown::{degrees_label, fixed, true_minus};
use glam::{DMat3, DVec3};

/// A scalar expression in the entries of R and the exercise's given angles.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    /// R's entry in row `.0`, column `.1`, counted from 1 as the lecture counts.
    Entry(usize, usize),
    /// An angle the exercise gives: its symbol and its value (radians).
    Given(&'static str, f64),
    /// A plain number (1, 2).
    Number(f64),
    /// tr R.
    Trace,
    Neg(Box<Expr>),
    Add(Box<Expr>, Box<Expr>),
    Sub(Box<Expr>, Box<Expr>),
    Mul(Box<Expr>, Box<Expr>),
    Div(Box<Expr>, Box<Expr>),
    Atan2(Box<Expr>, Box<Expr>),
    Acos(Box<Expr>),
    Asin(Box<Expr>),
    Sqrt(Box<Expr>),
    Square(Box<Expr>),
    Cos(Box<Expr>),
    Sin(Box<Expr>),
}

/// `R_ij`, counted from 1.
pub fn entry(row: usize, col: usize) -> Expr {
    Expr::Entry(row, col)
}

pub fn number(value: f64) -> Expr {
    Expr::Number(value)
}

pub fn given(symbol: &'static str, radians: f64) -> Expr {
    Expr::Given(symbol, radians)
}

impl Expr {
    pub fn negative(self) -> Expr {
        Expr::Neg(Box::new(self))
    }
    pub fn plus(self, other: Expr) -> Expr {
        Expr::Add(Box::new(self), Box::new(other))
    }
    pub fn minus(self, other: Expr) -> Expr {
        Expr::Sub(Box::new(self), Box::new(other))
    }
    pub fn times(self, other: Expr) -> Expr {
        Expr::Mul(Box::new(self), Box::new(other))
    }
    pub fn over(self, other: Expr) -> Expr {
        Expr::Div(Box::new(self), Box::new(other))
    }
    pub fn atan2(y: Expr, x: Expr) -> Expr {
        Expr::Atan2(Box::new(y), Box::new(x))
    }
    pub fn acos(self) -> Expr {
        Expr::Acos(Box::new(self))
    }
    pub fn asin(self) -> Expr {
        Expr::Asin(Box::new(self))
    }
    pub fn sqrt(self) -> Expr {
        Expr::Sqrt(Box::new(self))
    }
    pub fn squared(self) -> Expr {
        Expr::Square(Box::new(self))
    }
    pub fn cos(self) -> Expr {
        Expr::Cos(Box::new(self))
    }
    pub fn sin(self) -> Expr {
        Expr::Sin(Box::new(self))
    }

    /// Its value for the matrix `r`, as a student following the text computes it (atan2 is
    /// atan2, acos is acos).
    pub fn eval(&self, r: &DMat3) -> f64 {
        let e = |x: &Expr| x.eval(r);
        match self {
            Expr::Entry(row, col) => r.col(col - 1)[row - 1],
            Expr::Given(_, v) | Expr::Number(v) => *v,
            Expr::Trace => r.x_axis.x + r.y_axis.y + r.z_axis.z,
            Expr::Neg(a) => -e(a),
            Expr::Add(a, b) => e(a) + e(b),
            Expr::Sub(a, b) => e(a) - e(b),
            Expr::Mul(a, b) => e(a) * e(b),
            Expr::Div(a, b) => e(a) / e(b),
            Expr::Atan2(y, x) => e(y).atan2(e(x)),
            // A student's calculator takes acos(1.0000001) as 1: clamp as it would round.
            Expr::Acos(a) => e(a).clamp(-1.0, 1.0).acos(),
            Expr::Asin(a) => e(a).clamp(-1.0, 1.0).asin(),
            Expr::Sqrt(a) => e(a).max(0.0).sqrt(),
            Expr::Square(a) => e(a) * e(a),
            Expr::Cos(a) => e(a).cos(),
            Expr::Sin(a) => e(a).sin(),
        }
    }

    /// The formula in symbols: "atan2(−R₁₂, R₂₂)".
    pub fn symbols(&self) -> String {
        self.write(&Symbols)
    }

    /// The formula with the exercise's numbers put in: "atan2(−0.500, 0.866)".
    pub fn numbers(&self, r: &DMat3) -> String {
        self.numbers_to(r, 3)
    }

    /// The same with each entry to `decimals` decimals, as the matrix beside it is printed.
    pub fn numbers_to(&self, r: &DMat3, decimals: usize) -> String {
        self.write(&Numbers(r, decimals))
    }

    fn is_sum(&self) -> bool {
        matches!(self, Expr::Add(..) | Expr::Sub(..))
    }

    fn is_atom(&self) -> bool {
        !matches!(
            self,
            Expr::Neg(_) | Expr::Add(..) | Expr::Sub(..) | Expr::Mul(..) | Expr::Div(..)
        )
    }

    fn write(&self, leaf: &dyn Leaf) -> String {
        let w = |x: &Expr| x.write(leaf);
        let grouped = |x: &Expr, when: bool| {
            if when { format!("({})", w(x)) } else { w(x) }
        };
        match self {
            Expr::Entry(row, col) => leaf.entry(*row, *col),
            Expr::Given(symbol, v) => leaf.given(symbol, *v),
            Expr::Number(v) => plain(*v),
            Expr::Trace => leaf.trace(),
            Expr::Neg(a) => match (&**a, leaf.negated_entry(a)) {
                (_, Some(value)) => value,
                _ => format!("−{}", grouped(a, !a.is_atom())),
            },
            // "0.5 − (−0.8)", not "0.5 − −0.8".
            Expr::Add(a, b) => format!("{} + {}", w(a), signed(w(b))),
            Expr::Sub(a, b) => format!("{} − {}", w(a), signed(grouped(b, b.is_sum()))),
            Expr::Mul(a, b) => format!("{} {}", grouped(a, a.is_sum()), grouped(b, b.is_sum())),
            Expr::Div(a, b) => format!("{}/{}", grouped(a, !a.is_atom()), grouped(b, !b.is_atom())),
            Expr::Atan2(y, x) => format!("atan2({}, {})", w(y), w(x)),
            Expr::Acos(a) => format!("acos({})", w(a)),
            Expr::Asin(a) => format!("asin({})", w(a)),
            Expr::Sqrt(a) => format!("√({})", w(a)),
            Expr::Square(a) => {
                let inner = w(a);
                // (−0.354)², not −0.354², which reads as −(0.354²).
                if matches!(**a, Expr::Entry(..)) && !inner.starts_with('−') {
                    format!("{inner}²")
                } else {
                    format!("({inner})²")
                }
            }
            Expr::Cos(a) => leaf.trig("cos", a, &w(a)),
            Expr::Sin(a) => leaf.trig("sin", a, &w(a)),
        }
    }
}

/// How the leaves of a formula are written: as symbols or as the exercise's numbers.
trait Leaf {
    fn entry(&self, row: usize, col: usize) -> String;
    fn given(&self, symbol: &str, radians: f64) -> String;
    fn trace(&self) -> String;
    /// "cos φ" in symbols, "cos(30°)" in numbers.
    fn trig(&self, name: &str, arg: &Expr, written: &str) -> String;
    /// −R₁₂ in numbers is the value of −R₁₂ ("0.500" for R₁₂ = −0.5), not "−−0.500".
    fn negated_entry(&self, _: &Expr) -> Option<String> {
        None
    }
}

struct Symbols;
struct Numbers<'a>(&'a DMat3, usize);

const SUBSCRIPTS: [char; 4] = ['₀', '₁', '₂', '₃'];

impl Leaf for Symbols {
    fn entry(&self, row: usize, col: usize) -> String {
        format!("R{}{}", SUBSCRIPTS[row], SUBSCRIPTS[col])
    }
    fn given(&self, symbol: &str, _: f64) -> String {
        symbol.into()
    }
    fn trace(&self) -> String {
        "tr R".into()
    }
    fn trig(&self, name: &str, arg: &Expr, written: &str) -> String {
        if matches!(arg, Expr::Given(..)) {
            format!("{name} {written}")
        } else {
            format!("{name}({written})")
        }
    }
}

impl Leaf for Numbers<'_> {
    fn entry(&self, row: usize, col: usize) -> String {
        shown_to(entry(row, col).eval(self.0), self.1)
    }
    fn given(&self, _: &str, radians: f64) -> String {
        degrees_label(radians)
    }
    fn trace(&self) -> String {
        shown_to(Expr::Trace.eval(self.0), self.1)
    }
    fn trig(&self, name: &str, _: &Expr, written: &str) -> String {
        format!("{name}({written})")
    }
    fn negated_entry(&self, a: &Expr) -> Option<String> {
        matches!(a, Expr::Entry(..)).then(|| shown_to(-a.eval(self.0), self.1))
    }
}

/// A term after + or −, in parentheses where it starts with a minus sign of its own.
fn signed(term: String) -> String {
    if term.starts_with('−') {
        format!("({term})")
    } else {
        term
    }
}

/// A number as a hint shows it: three decimals, a true minus sign.
pub fn shown(value: f64) -> String {
    shown_to(value, 3)
}

/// A number to `decimals` decimals, a true minus sign.
pub fn shown_to(value: f64, decimals: usize) -> String {
    true_minus(&fixed(value, decimals))
}

/// A matrix as a reader has it when it is printed to `decimals` decimals: what a student
/// who follows a hint computes with.
pub fn printed(r: &DMat3, decimals: usize) -> DMat3 {
    // The printed text read back: the rounding is the one the reader sees, ties included.
    DMat3::from_cols_array(&r.to_cols_array().map(|v| {
        fixed(v, decimals)
            .parse()
            .expect("a fixed-point number reads back")
    }))
}

/// A whole number as written in a formula ("1", "2").
fn plain(value: f64) -> String {
    if value.fract() == 0.0 && value.abs() < 1e6 {
        true_minus(&format!("{}", value as i64))
    } else {
        shown(value)
    }
}

/// The three angles of a decomposition, each as the formula that gives it back from R.
#[derive(Clone, Debug, PartialEq)]
pub struct AngleFormulas {
    pub theta: Expr,
    pub phi: Expr,
    pub psi: Expr,
}

impl AngleFormulas {
    /// θ, φ, ψ with their symbols, in the order they are read off.
    pub fn named(self) -> [(&'static str, Expr); 3] {
        [("θ", self.theta), ("φ", self.phi), ("ψ", self.psi)]
    }
}

/// The lecture's ZYZ angles back from R with atan2: θ from the third column's length and
/// height, φ from the third column, ψ from the third row. The lesson shows them and the hints
/// give them; one definition for both.
pub fn zyz_angles() -> AngleFormulas {
    AngleFormulas {
        theta: Expr::atan2(
            entry(1, 3).squared().plus(entry(2, 3).squared()).sqrt(),
            entry(3, 3),
        ),
        phi: Expr::atan2(entry(2, 3), entry(1, 3)),
        psi: Expr::atan2(entry(3, 2), entry(3, 1).negative()),
    }
}

/// The ZYX angles back from R: θ from R₃₁ = −sin θ and the first column's length across z,
/// √(R₁₁² + R₂₁²) = cos θ, with atan2 (asin(−R₃₁) alone loses digits near ±90°, where the
/// angles lock), φ from the first column, ψ from the third row.
pub fn zyx_angles() -> AngleFormulas {
    AngleFormulas {
        theta: Expr::atan2(
            entry(3, 1).negative(),
            entry(1, 1).squared().plus(entry(2, 1).squared()).sqrt(),
        ),
        phi: Expr::atan2(entry(2, 1), entry(1, 1)),
        psi: Expr::atan2(entry(3, 2), entry(3, 3)),
    }
}

/// At a lock, the one combination of φ and ψ the upper-left block fixes (φ + ψ at ZYZ θ = 0
/// and ZYX θ = −90°, φ − ψ at ZYZ θ = 180° and ZYX θ = +90°).
pub fn lock_combination() -> Expr {
    Expr::atan2(entry(1, 2).negative(), entry(2, 2))
}

/// A vector of three formulas, written "(a, b, c)".
#[derive(Clone, Debug, PartialEq)]
pub struct VectorExpr(pub [Expr; 3]);

impl VectorExpr {
    pub fn eval(&self, r: &DMat3) -> DVec3 {
        DVec3::from_array([0, 1, 2].map(|i| self.0[i].eval(r)))
    }
    pub fn symbols(&self) -> String {
        format!("({})", self.0.each_ref().map(|e| e.symbols()).join(", "))
    }
    pub fn numbers(&self, r: &DMat3) -> String {
        self.numbers_to(r, 3)
    }
    pub fn numbers_to(&self, r: &DMat3, decimals: usize) -> String {
        let each = self.0.each_ref().map(|e| e.numbers_to(r, decimals));
        format!("({})", each.join(", "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::rotation::{ry, rz};

    #[test]
    fn a_formula_reads_as_written_and_evaluates_as_read() {
        let r = rz(0.5) * ry(0.7);
        let quarter = rz(std::f64::consts::FRAC_PI_2);
        let phi = Expr::atan2(entry(2, 3), entry(1, 3));
        assert_eq!(phi.symbols(), "atan2(R₂₃, R₁₃)");
        assert!((phi.eval(&r) - 0.5).abs() < 1e-12);
        let lock = Expr::atan2(entry(1, 2).negative(), entry(2, 2));
        assert_eq!(lock.symbols(), "atan2(−R₁₂, R₂₂)");
        assert_eq!(
            lock.numbers(&quarter),
            "atan2(1.000, 0.000)",
            "−R₁₂ as its value"
        );
        let cos = Expr::Trace.minus(number(1.0)).over(number(2.0));
        assert_eq!(cos.symbols(), "(tr R − 1)/2");
        assert_eq!(cos.numbers(&DMat3::IDENTITY), "(3.000 − 1)/2");
        let half = entry(1, 1).plus(number(1.0)).over(number(2.0));
        assert_eq!(half.numbers(&(-DMat3::IDENTITY)), "(−1.000 + 1)/2");
        let difference = entry(1, 2).minus(entry(2, 1));
        assert_eq!(difference.numbers(&quarter), "−1.000 − 1.000");
        assert_eq!(
            entry(2, 1).minus(entry(1, 2)).numbers(&quarter),
            "1.000 − (−1.000)"
        );
        let q = given("φ", 0.5).cos().times(given("θ", 0.7).sin());
        assert_eq!(q.symbols(), "cos φ sin θ");
        assert_eq!(q.numbers(&r), "cos(28.6°) sin(40.1°)");
        assert!((q.eval(&r) - 0.5f64.cos() * 0.7f64.sin()).abs() < 1e-15);
        assert_eq!(
            entry(3, 2).minus(entry(2, 3).minus(entry(1, 1))).symbols(),
            "R₃₂ − (R₂₃ − R₁₁)"
        );
        assert_eq!(entry(3, 1).negative().asin().symbols(), "asin(−R₃₁)");
        let polar = Expr::atan2(
            entry(1, 3).squared().plus(entry(2, 3).squared()).sqrt(),
            entry(3, 3),
        );
        assert_eq!(polar.symbols(), "atan2(√(R₁₃² + R₂₃²), R₃₃)");
        assert_eq!(
            polar.numbers(&DMat3::IDENTITY),
            "atan2(√(0.000² + 0.000²), 1.000)"
        );
        assert!((polar.eval(&r) - 0.7).abs() < 1e-12);
        let v = VectorExpr([entry(1, 3), entry(2, 3), entry(3, 3)]);
        assert_eq!(v.symbols(), "(R₁₃, R₂₃, R₃₃)");
        assert_eq!(v.eval(&r), r.z_axis);
    }
}
