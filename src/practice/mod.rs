//! Exercises with feedback for a student working alone: find the angles of a ghost frame,
//! read θ and k off a matrix, predict Q. Generation from a seed (so a teacher can hand a
//! class the same set), checking, hints, and a running score; pure, no egui, no wgpu.

pub mod exercise;

pub use exercise::{Answer, Degenerate, Exercise, Feedback, Gives, Hint, Kind, UnknownKind};

use crate::math::axis_angle::rodrigues;
use crate::scene::Construction;
use glam::DVec3;
use std::f64::consts::PI;

/// Every fourth exercise of each kind is a degenerate case, on purpose, from the kind's
/// `FIRST_DEGENERATE`-th on (counted from 0): the third of each kind, so that a sheet of ten
/// problems of all three kinds has each kind's hardest case, the half turn first.
pub const DEGENERATE_EVERY: u64 = 4;
pub const FIRST_DEGENERATE: u64 = 2;
/// And the one before each of those is near a singular place, not at it (θ = 1° or 179°,
/// ZYX θ = ±89°, θₖ = 1° or 179°): where acos and asin of the printed entries miss by a
/// degree and the hints' atan2 does not.
pub const FIRST_NEAR: u64 = 1;

/// How far from a singular place a near one is.
pub const NEAR_DEG: f64 = 1.0;

/// SplitMix64: a tiny generator whose sequence is fixed by this code, not by a crate's
/// version, so a seed gives the same exercises everywhere and for ever.
#[derive(Clone, Debug)]
struct SplitMix(u64);

impl SplitMix {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A whole number in `low..=high`.
    fn between(&mut self, low: i64, high: i64) -> i64 {
        low + (self.next() % (high - low + 1) as u64) as i64
    }

    /// A multiple of 5° in `low..=high` degrees, as radians.
    fn angle(&mut self, low: i64, high: i64) -> f64 {
        (self.between(low / 5, high / 5) as f64 * 5.0).to_radians()
    }
}

/// The exercise at `index` of the set for `seed` and these kinds (taken in turn).
pub fn exercise(kinds: &[Kind], seed: u64, index: u64) -> Exercise {
    let kinds = if kinds.is_empty() { Kind::ALL } else { kinds };
    let kind = kinds[(index % kinds.len() as u64) as usize];
    let mut rng = SplitMix(seed ^ index.wrapping_mul(0xD1B5_4A32_D192_ED03));
    // Which degenerate case, cycling through those the kind has, counted within the kind.
    let of_its_kind = index / kinds.len() as u64;
    let special = (of_its_kind % DEGENERATE_EVERY == FIRST_DEGENERATE)
        .then_some(of_its_kind / DEGENERATE_EVERY);
    let near =
        (of_its_kind % DEGENERATE_EVERY == FIRST_NEAR).then_some(of_its_kind / DEGENERATE_EVERY);
    // Near an end of [low, high]: the n-th near case alternates between the two ends.
    let near_end = |n: u64, low: f64, high: f64| {
        let near = NEAR_DEG.to_radians();
        if n.is_multiple_of(2) {
            low + near
        } else {
            high - near
        }
    };
    match kind {
        Kind::FindAngles => {
            let construction = if rng.next().is_multiple_of(2) {
                Construction::Zyz
            } else {
                Construction::Zyx
            };
            let (phi, psi) = (rng.angle(0, 355), rng.angle(0, 355));
            let (low, high) = construction.sequence().middle_range();
            let theta = match (special, near, construction) {
                (Some(n), _, Construction::Zyz) => [0.0, PI][(n % 2) as usize],
                (Some(n), _, Construction::Zyx) => [90f64, -90.0][(n % 2) as usize].to_radians(),
                (None, Some(n), _) => near_end(n, low, high),
                (None, None, Construction::Zyz) => rng.angle(15, 165),
                (None, None, Construction::Zyx) => rng.angle(-75, 75),
            };
            let angles = [phi, theta, psi];
            let target = match special {
                Some(_) => at_the_lock(construction, angles),
                None => construction.sequence().compose(angles),
            };
            Exercise::FindAngles {
                construction,
                angles,
                target,
                degenerate: special.map(|_| Degenerate::GimbalLock),
            }
        }
        Kind::ReadMatrix => {
            let axis = random_axis(&mut rng);
            let (angle, degenerate) = match special {
                Some(n) if n % 2 == 0 => (180f64.to_radians(), Some(Degenerate::HalfTurn)),
                Some(_) => (0.0, Some(Degenerate::NoTurn)),
                None => match near {
                    Some(n) => (near_end(n + 1, 0.0, PI), None),
                    None => (rng.angle(20, 170), None),
                },
            };
            // The half turn exact: Rodrigues' sin π would leave k readable from its differences.
            let matrix = if degenerate == Some(Degenerate::HalfTurn) {
                crate::math::axis_angle::half_turn(axis)
            } else {
                rodrigues(axis, angle)
            };
            Exercise::ReadMatrix { matrix, degenerate }
        }
        Kind::PredictQ => {
            let phi = rng.angle(0, 355);
            let theta = match (special, near) {
                (Some(n), _) => [0.0, PI][(n % 2) as usize],
                (None, Some(n)) => near_end(n, 0.0, PI),
                (None, None) => rng.angle(10, 170),
            };
            Exercise::PredictQ { phi, theta }
        }
    }
}

/// A gimbal-lock target as the lock makes it: the middle turn's cosine or sine exactly 0
/// (cos 90° and sin 180° in floating point are 6e−17 and 1.2e−16, from which atan2 would
/// read the angles that a lock does not fix).
pub(crate) fn at_the_lock(construction: Construction, [phi, theta, psi]: [f64; 3]) -> glam::DMat3 {
    use crate::math::rotation::{elementary, rz};
    let (c, s) = (theta.cos().round(), theta.sin().round());
    let middle = glam::DMat3::from_cols(
        glam::DVec3::new(c, 0.0, -s),
        glam::DVec3::Y,
        glam::DVec3::new(s, 0.0, c),
    );
    rz(phi) * middle * elementary(construction.sequence().axes[2], psi)
}

/// A unit axis with small whole-number components (so it can be recognised when read off).
fn random_axis(rng: &mut SplitMix) -> DVec3 {
    loop {
        let v = DVec3::new(
            rng.between(-2, 2) as f64,
            rng.between(-2, 2) as f64,
            rng.between(-2, 2) as f64,
        );
        if let Some(axis) = v.try_normalize() {
            return axis;
        }
    }
}

/// The running score.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Score {
    /// Exercises solved without Reveal.
    pub solved: u32,
    /// Exercises finished (solved, revealed, or skipped with Next).
    pub done: u32,
    /// Hints taken in all.
    pub hints: u32,
}

/// A practice session: the set, where the student is in it, and how it is going.
#[derive(Clone, Debug, PartialEq)]
pub struct Session {
    pub kinds: Vec<Kind>,
    pub seed: u64,
    pub index: u64,
    pub current: Exercise,
    /// How many of the current exercise's hints are shown.
    pub hints_shown: usize,
    pub revealed: bool,
    pub solved: bool,
    /// The last check's feedback.
    pub feedback: Option<Feedback>,
    pub score: Score,
}

impl Session {
    /// `kinds` empty means all of them.
    pub fn new(kinds: &[Kind], seed: u64) -> Session {
        let kinds = if kinds.is_empty() {
            Kind::ALL.to_vec()
        } else {
            kinds.to_vec()
        };
        Session {
            current: exercise(&kinds, seed, 0),
            kinds,
            seed,
            index: 0,
            hints_shown: 0,
            revealed: false,
            solved: false,
            feedback: None,
            score: Score::default(),
        }
    }

    /// Checks an answer; the first solve of an exercise counts in the score, unless it was
    /// revealed first.
    pub fn check(&mut self, answer: &Answer) -> &Feedback {
        let feedback = self.current.check(answer);
        if feedback.solved && !self.solved && !self.revealed {
            self.solved = true;
            self.score.solved += 1;
        }
        self.feedback.insert(feedback)
    }

    /// The hints shown so far, one more each call while there are more.
    pub fn hint(&mut self) {
        if self.hints_shown < self.current.hints().len() {
            self.hints_shown += 1;
            self.score.hints += 1;
        }
    }

    /// The running score, the exercise in hand counted among those tried.
    pub fn score_text(&self) -> String {
        format!(
            "Score: {} solved of {} ({} hints)",
            self.score.solved,
            self.index + 1,
            self.score.hints
        )
    }

    pub fn reveal(&mut self) {
        self.revealed = true;
    }

    /// On to the next exercise; this one counts as done.
    pub fn next(&mut self) {
        self.score.done += 1;
        self.index += 1;
        self.current = exercise(&self.kinds, self.seed, self.index);
        self.hints_shown = 0;
        self.revealed = false;
        self.solved = false;
        self.feedback = None;
    }
}

#[cfg(test)]
mod tests;
