//! The lesson: the lecture as a sequence of steps, each with its title, text, formula, live
//! numbers and the scene set up for it. The steps live in one data file
//! (`assets/lesson/lecture-9.toml`, built in), read and checked here; pure, no egui.

pub mod numbers;

use crate::figure_format::parse_animation_kind;
use crate::input::rotation::resolve_spec;
use crate::input::{AngleUnit, InputError};
use crate::scene::{AnimationKind, ElementSet};
use glam::DMat3;
use serde::Deserialize;

/// The lesson that comes with the program.
pub const BUILT_IN: &str = include_str!("../../assets/lesson/lecture-9.toml");

/// One step, checked.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    pub title: String,
    pub text: String,
    pub formula: String,
    /// Which live numbers (one of [`numbers::KEYS`]).
    pub numbers: String,
    pub show: ElementSet,
    /// Azimuth and elevation, degrees.
    pub view: (f64, f64),
    pub animate: Option<AnimationKind>,
    /// The rotation the step is about, where it has its own.
    pub rotation: Option<DMat3>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct StepText {
    title: String,
    text: String,
    formula: String,
    numbers: String,
    show: Vec<String>,
    view: [f64; 2],
    animate: Option<String>,
    rotation: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LessonText {
    step: Vec<StepText>,
}

/// The steps in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Lesson {
    pub steps: Vec<Step>,
}

impl Lesson {
    /// The built-in lesson (checked by the tests, so it always reads).
    pub fn built_in() -> Lesson {
        Lesson::parse(BUILT_IN).expect("the built-in lesson is valid")
    }

    /// Reads a lesson file; an error names the step and the key at fault.
    pub fn parse(text: &str) -> Result<Lesson, InputError> {
        let raw: LessonText = toml::from_str(text).map_err(|e| InputError::SceneSyntax {
            message: e.message().to_string(),
        })?;
        if raw.step.is_empty() {
            return Err(InputError::invalid("lesson", "it has no [[step]]"));
        }
        let steps = raw
            .step
            .into_iter()
            .enumerate()
            .map(|(i, s)| Step::check(i + 1, s))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Lesson { steps })
    }

    pub fn len(&self) -> usize {
        self.steps.len()
    }

    pub fn is_empty(&self) -> bool {
        self.steps.is_empty()
    }

    /// `--step N` (counted from 1), checked against the lesson's length; as an index.
    pub fn step_index(&self, text: &str) -> Result<usize, InputError> {
        let out_of_range = || {
            InputError::invalid(
                "--step",
                format!(
                    "'{}' is not a step: give 1 to {}",
                    crate::shown::shown_text(text),
                    self.len()
                ),
            )
        };
        let n: usize = text.trim().parse().map_err(|_| out_of_range())?;
        (1..=self.len())
            .contains(&n)
            .then(|| n - 1)
            .ok_or_else(out_of_range)
    }
}

impl Step {
    fn check(number: usize, s: StepText) -> Result<Step, InputError> {
        let label = |key: &str| format!("step {number}: {key}");
        if !numbers::KEYS.contains(&s.numbers.as_str()) {
            return Err(InputError::invalid(
                label("numbers"),
                format!(
                    "unknown '{}' (known: {})",
                    crate::shown::shown_text(&s.numbers),
                    numbers::KEYS.join(", ")
                ),
            ));
        }
        let show = ElementSet::parse_list(&s.show.join(","))
            .map_err(|e| InputError::invalid(label("show"), e.to_string()))?;
        let animate = s
            .animate
            .as_deref()
            .map(|a| parse_animation_kind(a).map_err(|e| InputError::invalid(label("animate"), e)))
            .transpose()?;
        let rotation = s
            .rotation
            .as_deref()
            .map(|r| resolve_spec(&label("rotation"), r, AngleUnit::Degrees))
            .transpose()?;
        Ok(Step {
            title: s.title,
            text: s.text,
            formula: s.formula,
            numbers: s.numbers,
            show,
            view: (s.view[0], s.view[1]),
            animate,
            rotation,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Readout;
    use crate::scene::Element;

    #[test]
    fn the_built_in_lesson_walks_the_lecture() {
        let lesson = Lesson::built_in();
        assert_eq!(lesson.len(), 7);
        let titles: Vec<&str> = lesson.steps.iter().map(|s| s.title.as_str()).collect();
        assert_eq!(titles[0], "Rotations act on points");
        assert_eq!(
            titles[1], "The isotropy subgroup of N",
            "isotropy before Euler's theorem"
        );
        assert!(titles[5].starts_with("Euler's theorem"));
        for step in &lesson.steps {
            let sentences = step.text.matches(". ").count() + 1;
            assert!(
                (2..=5).contains(&sentences),
                "{}: {sentences} sentences",
                step.title
            );
            assert!(!step.formula.is_empty());
            let lines = numbers::live_numbers(
                &step.numbers,
                &Readout::of(&DMat3::IDENTITY),
                AngleUnit::Degrees,
            );
            assert!(!lines.is_empty(), "{}", step.title);
        }
        // The steps that matter say where the lecture's prose is wrong.
        assert!(lesson.steps[0].text.contains("ERRATA 1"));
        assert!(lesson.steps[3].text.contains("ERRATA 3"));
        assert!(lesson.steps[5].text.contains("ERRATA 4"));
        // Step 4's rotation is one the lecture's range cannot reach.
        let r = lesson.steps[3].rotation.unwrap();
        assert!(r.x_axis.z > 0.4, "R₃₁ = sin 30°");
        assert!(lesson.steps[4].show.contains(Element::Gimbal));
        assert_eq!(lesson.steps[4].animate, Some(AnimationKind::GimbalLock));
        assert!(
            lesson.steps[5].show.contains(Element::FrameC),
            "Euler's theorem draws C"
        );
    }

    #[test]
    fn bad_lesson_files_name_the_step_and_key() {
        let step = |extra: &str| {
            format!(
                "[[step]]\ntitle = \"t\"\ntext = \"a. b.\"\nformula = \"f\"\nnumbers = \"zyz\"\nshow = [\"sphere\"]\nview = [25, 20]\n{extra}"
            )
        };
        assert!(Lesson::parse(&step("")).is_ok());
        let e = Lesson::parse(&step("animate = \"spin\""))
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("step 1: animate: unknown animation 'spin'"),
            "{e}"
        );
        let e = Lesson::parse(&step("rotation = \"ZYZ:1,2\""))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("step 1: rotation: expected 3 numbers"), "{e}");
        let e = Lesson::parse(&step("").replace("\"sphere\"", "\"spheres\""))
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("step 1: show: unknown element 'spheres'"),
            "{e}"
        );
        let e = Lesson::parse(&step("").replace("\"zyz\"", "\"abc\""))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("step 1: numbers: unknown 'abc'"), "{e}");
        assert!(Lesson::parse("").is_err());
        assert!(Lesson::parse(&step("colour = 1")).is_err());
    }

    #[test]
    fn steps_are_counted_from_one() {
        let lesson = Lesson::built_in();
        assert_eq!(lesson.step_index("3").unwrap(), 2);
        for bad in ["0", "99", "two", "-1"] {
            let e = lesson.step_index(bad).unwrap_err().to_string();
            assert!(e.contains("is not a step: give 1 to 7"), "{bad}: {e}");
        }
    }
}
