//! The lecture's errata in this project's words, numbered as the lecture's ERRATA.md numbers
//! them, so that a step citing "ERRATA 3" can be read by a student who has only the program.

/// One correction: its number, what the lecture says, and what holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Erratum {
    pub number: u8,
    pub text: &'static str,
}

/// The four corrections the lesson's steps cite.
pub const ERRATA: [Erratum; 4] = [
    Erratum {
        number: 1,
        text: "The prose turns the north pole about z by θ first, then about y by φ. Its matrices, Q = Rz(φ) Ry(θ) N, turn about y by θ first (down the meridian), then about z by φ; a first turn about z would not move N at all.",
    },
    Erratum {
        number: 2,
        text: "The left action is g₁∘(g₂∘m) = (g₁g₂)∘m, not g₁∘(g₁∘m) = (g₁∘g₂)m, and the isotropy subgroup belongs to the point m, not to the manifold M.",
    },
    Erratum {
        number: 3,
        text: "For Rz(φ) Ry(θ) Rx(ψ) the lecture gives 0 ≤ θ ≤ π; since R₃₁ = −sin θ, that misses every rotation with R₃₁ > 0 (Ry(−30°), say). θ belongs in [−90°, 90°], with φ and ψ over a full turn.",
    },
    Erratum {
        number: 4,
        text: "In the first line of the product C Rz(θ) Cᵀ the last factor is printed as C; it is Cᵀ, as the next line has it.",
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_erratum_the_lesson_or_a_hint_cites_is_here() {
        let mut cited = crate::lesson::BUILT_IN.to_string();
        for seed in 0..8 {
            for i in 0..12 {
                let e = crate::practice::exercise(&[], seed, i);
                for hint in e.hints() {
                    cited.push_str(&hint.text);
                }
            }
        }
        let mut found = 0;
        for (at, _) in cited.match_indices("ERRATA ") {
            let digit = cited[at + 7..].chars().next().and_then(|c| c.to_digit(10));
            let number = digit.expect("ERRATA is followed by its number") as u8;
            assert!(ERRATA.iter().any(|e| e.number == number), "ERRATA {number}");
            found += 1;
        }
        assert!(found >= 4, "the lesson cites them: {found}");
    }
}
