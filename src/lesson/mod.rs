//! The lesson: the lecture as a sequence of steps, each with its title, text, formula, live
//! numbers and the scene set up for it. The steps live in one data file, the lecture's
//! (`assets/lesson/lecture-9.toml`, built in) or a teacher's own (`lesson --file`), read and
//! checked here, each error placed at its step, key and line; pure, no egui, no I/O.

pub mod errata;
pub mod numbers;

use crate::figure_format::parse_animation_kind;
use crate::input::rotation::{resolve_spec, resolve_spec_as_typed};
use crate::input::scene_file::{line_at, syntax};
use crate::input::{AngleUnit, InputError};
use crate::scene::{AnimationKind, Construction, ElementSet, Params};
use glam::DMat3;
use serde::Deserialize;
use serde::de::DeserializeOwned;
use std::collections::BTreeMap;
use toml::Spanned;

/// The lesson that comes with the program.
pub const BUILT_IN: &str = include_str!("../../assets/lesson/lecture-9.toml");

/// One step, checked.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    pub title: String,
    /// What the slide says: a few sentences, one of them saying what to look at.
    pub text: String,
    /// The argument in full, for a student reading alone (folded away in presenter mode).
    pub details: Option<String>,
    pub formula: String,
    /// Which live numbers (one of [`numbers::KEYS`]).
    pub numbers: String,
    pub show: ElementSet,
    /// Azimuth and elevation, degrees.
    pub view: (f64, f64),
    pub animate: Option<AnimationKind>,
    /// The rotation the step is about, where it has its own.
    pub rotation: Option<DMat3>,
    /// Its angles as the lesson file gives them, where it names the lecture's ZYZ or ZYX:
    /// the figure, the sliders and the numbers keep them (a lock's φ and ψ included).
    pub typed: Option<crate::input::rotation::TypedAngles>,
    /// A solid carried by the frame (`body`), shown with the step's elements.
    pub body: Option<crate::scene::BodyModel>,
    /// Two rotations A and B composed both ways (`compose = [A, B]`, as `render --compose A
    /// --then B`): the step's rotation is then B·A, and A·B is drawn as a ghost frame.
    pub compose: Option<crate::scene::order::Order>,
}

impl Step {
    /// The step's scene, still: its rotation (or `own`, the student's where it has none),
    /// with `view`'s background and camera turned to the step's view, and its elements.
    pub fn params(&self, own: Params, view: &Params) -> Params {
        let rotation = self.compose.map(|order| order.ba()).or(self.rotation);
        let mut params = match rotation {
            Some(r) => {
                let construction = if self.numbers == "zyx" {
                    Construction::Zyx
                } else {
                    Construction::Zyz
                };
                match self.typed.filter(|t| t.construction == construction) {
                    Some(typed) if self.compose.is_none() => {
                        Params::from_angles(typed.construction, typed.angles)
                    }
                    _ => Params::from_matrix(r).with_construction(construction),
                }
            }
            None => own,
        }
        .keeping_view_of(view);
        params.show = self.show;
        params.compose = self.compose;
        if let Some(model) = self.body {
            params.body = model;
            params.show.set(crate::scene::Element::Body, true);
        }
        params.camera.azimuth_deg = self.view.0;
        params.camera.elevation_deg = self.view.1;
        params
    }
}

/// How many of [`STEP_KEYS`], from the first, every step has.
pub const REQUIRED_KEYS: usize = 6;

/// The keys of a `[[step]]`, the required ones first.
pub const STEP_KEYS: [&str; 11] = [
    "title", "text", "formula", "numbers", "show", "view", "animate", "rotation", "details",
    "body", "compose",
];

/// A step's keys as written, each value with where it starts.
type StepTable = BTreeMap<String, Spanned<toml::Value>>;

/// The file's shape: its `[[step]]` tables, each with where it starts.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LessonText {
    #[serde(default)]
    step: Vec<Spanned<StepTable>>,
}

/// What is wrong with a lesson file, and the byte where it is (where it has a place).
struct Located {
    at: Option<usize>,
    error: InputError,
}

impl Located {
    fn at(offset: usize, error: InputError) -> Located {
        Located {
            at: Some(offset),
            error,
        }
    }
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
        Lesson::parse_located(text).map_err(|located| located.error)
    }

    /// Reads a teacher's lesson file: as [`Lesson::parse`], each error also naming the file
    /// (`path`, as the user gave it) and its line where it has one: `MY.toml:40: step 3: …`.
    pub fn parse_file(path: &str, text: &str) -> Result<Lesson, InputError> {
        Lesson::parse_located(text).map_err(|located| InputError::AtLine {
            path: path.to_string(),
            line: located.at.map(|offset| line_at(text, offset)),
            error: Box::new(located.error),
        })
    }

    fn parse_located(text: &str) -> Result<Lesson, Located> {
        let raw: LessonText = toml::from_str(text).map_err(|e| Located {
            at: e.span().map(|s| s.start),
            error: not_a_lesson(text, &e),
        })?;
        if raw.step.is_empty() {
            return Err(Located {
                at: None,
                error: InputError::invalid(
                    "lesson",
                    "it has no [[step]]: give each step a [[step]] table",
                ),
            });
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

/// Why `text` does not read as a lesson: toml's message, and, where the text is TOML but not
/// a lesson's shape (a key outside the steps, `step` not an array of tables), what is.
fn not_a_lesson(text: &str, error: &toml::de::Error) -> InputError {
    match toml::from_str::<toml::Table>(text) {
        Err(_) => syntax(error),
        Ok(_) => InputError::invalid(
            "lesson",
            format!("it holds only [[step]] tables ({})", syntax(error)),
        ),
    }
}

/// One key's value as read: its label (`step 3: show`) and where it starts.
struct Entry<T> {
    value: T,
    label: String,
    at: usize,
}

impl<T> Entry<T> {
    /// The value checked by `check`, an error placed at the value.
    fn check<U>(self, check: impl FnOnce(T, &str) -> Result<U, InputError>) -> Result<U, Located> {
        check(self.value, &self.label).map_err(|error| Located::at(self.at, error))
    }
}

/// A `[[step]]` table being read, one key at a time.
struct Fields {
    number: usize,
    /// Where the table starts (its `[[step]]` header).
    header: usize,
    table: StepTable,
}

impl Fields {
    /// The table, its keys checked against [`STEP_KEYS`].
    fn new(number: usize, spanned: Spanned<StepTable>) -> Result<Fields, Located> {
        let fields = Fields {
            number,
            header: spanned.span().start,
            table: spanned.into_inner(),
        };
        match fields
            .table
            .iter()
            .find(|(key, _)| !STEP_KEYS.contains(&key.as_str()))
        {
            Some((key, value)) => Err(Located::at(
                value.span().start,
                InputError::invalid(
                    fields.label(&crate::shown::shown_text(key)),
                    format!("unknown key (known: {})", STEP_KEYS.join(", ")),
                ),
            )),
            None => Ok(fields),
        }
    }

    fn label(&self, key: &str) -> String {
        format!("step {}: {key}", self.number)
    }

    /// The value of `key` as a `T`, where the step has it.
    fn optional<T: DeserializeOwned>(&mut self, key: &str) -> Result<Option<Entry<T>>, Located> {
        let Some(spanned) = self.table.remove(key) else {
            return Ok(None);
        };
        let (label, at) = (self.label(key), spanned.span().start);
        let value = spanned
            .into_inner()
            .try_into::<T>()
            .map_err(|e| Located::at(at, InputError::invalid(&label, syntax(&e).to_string())))?;
        Ok(Some(Entry { value, label, at }))
    }

    /// The value of `key` as a `T`; its absence is placed at the step's header.
    fn required<T: DeserializeOwned>(&mut self, key: &str) -> Result<Entry<T>, Located> {
        self.optional(key)?.ok_or_else(|| {
            Located::at(
                self.header,
                InputError::invalid(
                    self.label(key),
                    format!(
                        "missing (every step has {})",
                        STEP_KEYS[..REQUIRED_KEYS].join(", ")
                    ),
                ),
            )
        })
    }
}

/// `numbers`: one of [`numbers::KEYS`].
fn known_numbers(key: String, label: &str) -> Result<String, InputError> {
    if numbers::KEYS.contains(&key.as_str()) {
        return Ok(key);
    }
    Err(InputError::invalid(
        label,
        format!(
            "unknown '{}' (known: {})",
            crate::shown::shown_text(&key),
            numbers::KEYS.join(", ")
        ),
    ))
}

/// `view`: azimuth and elevation, finite.
fn finite_view([azimuth, elevation]: [f64; 2], label: &str) -> Result<(f64, f64), InputError> {
    if azimuth.is_finite() && elevation.is_finite() {
        return Ok((azimuth, elevation));
    }
    Err(InputError::invalid(
        label,
        "give two finite numbers, [azimuth, elevation] in degrees",
    ))
}

impl Step {
    fn check(number: usize, table: Spanned<StepTable>) -> Result<Step, Located> {
        let mut fields = Fields::new(number, table)?;
        let title = fields.required("title")?.value;
        let text = fields.required("text")?.value;
        let formula = fields.required("formula")?.value;
        let numbers = fields.required("numbers")?.check(known_numbers)?;
        let show = fields
            .required::<Vec<String>>("show")?
            .check(|names, label| {
                ElementSet::parse_list(&names.join(","))
                    .map_err(|e| InputError::invalid(label, e.to_string()))
            })?;
        let view = fields.required("view")?.check(finite_view)?;
        let resolved = fields
            .optional::<String>("rotation")?
            .map(|entry| {
                entry.check(|spec, label| resolve_spec_as_typed(label, &spec, AngleUnit::Degrees))
            })
            .transpose()?;
        let typed = resolved.as_ref().and_then(|r| r.typed);
        let rotation = resolved.map(|r| r.matrix);
        let compose = fields
            .optional::<[String; 2]>("compose")?
            .map(|entry| {
                let given_rotation = rotation.is_some();
                entry.check(|[a, b], label| {
                    if given_rotation {
                        return Err(InputError::invalid(
                            label,
                            "gives the step's rotation (B·A): leave out rotation",
                        ));
                    }
                    Ok(crate::scene::order::Order {
                        a: resolve_spec(label, &a, AngleUnit::Degrees)?,
                        b: resolve_spec(label, &b, AngleUnit::Degrees)?,
                    })
                })
            })
            .transpose()?;
        let has_compose = compose.is_some();
        let animate = fields
            .optional::<String>("animate")?
            .map(|entry| {
                entry.check(|name, label| {
                    let kind =
                        parse_animation_kind(&name).map_err(|e| InputError::invalid(label, e))?;
                    if kind == AnimationKind::Compose && !has_compose {
                        return Err(InputError::invalid(
                            label,
                            "compose plays the two orders of the step's compose = [A, B]: give it",
                        ));
                    }
                    Ok(kind)
                })
            })
            .transpose()?;
        let details = fields
            .optional::<String>("details")?
            .map(|entry| entry.value);
        let body = fields
            .optional::<String>("body")?
            .map(|entry| {
                entry.check(|name, label| {
                    name.parse::<crate::scene::BodyModel>()
                        .map_err(|e| InputError::invalid(label, e))
                })
            })
            .transpose()?;
        Ok(Step {
            title,
            text,
            details,
            formula,
            numbers,
            show,
            view,
            animate,
            rotation,
            typed,
            body,
            compose,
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
        let titles: Vec<&str> = lesson.steps.iter().map(|s| s.title.as_str()).collect();
        assert_eq!(
            titles,
            [
                "Rotations act on points",
                "The frame n, o, a: the columns of R",
                "The isotropy subgroup of N",
                "ZYZ Euler angles",
                "Order matters",
                "Three orders, one matrix",
                "Getting the angles back",
                "Gimbal lock",
                "Tait–Bryan angles: ZYX",
                "Euler's theorem",
                "Rodrigues' formula",
                "Recovering θₖ and k from X",
            ],
            "isotropy before ZYZ, gimbal lock right after it, Rodrigues after Euler's theorem"
        );
        for step in &lesson.steps {
            // The slide's text is short enough for presenter mode; the argument in full is
            // in the details.
            let sentences = step.text.matches(". ").count() + 1;
            assert!(
                (2..=3).contains(&sentences) && step.text.split_whitespace().count() <= 56,
                "{}: {sentences} sentences, {} words",
                step.title,
                step.text.split_whitespace().count()
            );
            assert!(
                step.text.to_lowercase().contains("look at")
                    || step.text.to_lowercase().contains("watch"),
                "{}: says what to look at",
                step.title
            );
            assert!(!step.formula.is_empty());
            let lines = numbers::live_numbers(
                &step.numbers,
                &numbers::OnScreen::still(&DMat3::IDENTITY),
                AngleUnit::Degrees,
            );
            assert!(!lines.is_empty(), "{}", step.title);
        }
        let step = |title: &str| {
            lesson
                .steps
                .iter()
                .find(|s| s.title.starts_with(title))
                .unwrap_or_else(|| panic!("{title}"))
        };
        // The steps that matter say where the lecture's prose is wrong.
        let all = |title: &str| {
            let s = step(title);
            format!("{} {}", s.text, s.details.as_deref().unwrap_or(""))
        };
        assert!(all("Rotations").contains("ERRATA 1"));
        assert!(all("The isotropy").contains("ERRATA 2"));
        // The order step states the left action as ERRATA 2 corrects it, and draws both
        // products: its rotation is BA, the ghost AB.
        let order = step("Order matters");
        assert!(order.text.contains("g₁∘(g₂∘m) = (g₁g₂)∘m"));
        let compose = order
            .compose
            .expect("the order step composes two rotations");
        let params = order.params(Params::default(), &Params::default());
        assert_eq!(params.compose, Some(compose));
        assert!(crate::math::max_abs_difference(&params.rotation, &compose.ba()) < 1e-15);
        assert!(!compose.commutes());
        assert!(all("The isotropy").contains("stabilizer"));
        assert!(
            all("The isotropy").contains("det g = 1"),
            "the converse, argued"
        );
        assert!(all("Tait").contains("ERRATA 3"));
        assert!(all("Euler's theorem").contains("ERRATA 4"));
        assert!(all("Rodrigues").contains("right-handed"));
        // The Tait–Bryan step's rotation is Ry(−30°), which the lecture's range cannot reach,
        // and it is written as the lecture's ZYX (upper case: intrinsic).
        let r = step("Tait").rotation.unwrap();
        let ry = crate::math::rotation::ry(-30f64.to_radians());
        assert!(crate::math::max_abs_difference(&r, &ry) < 1e-15);
        assert!(r.x_axis.z > 0.4, "R₃₁ = sin 30°");
        assert!(BUILT_IN.contains("rotation = \"ZYX:0,-30,0\""));
        let gimbal = step("Gimbal lock");
        assert!(gimbal.show.contains(Element::Gimbal));
        assert_eq!(gimbal.animate, Some(AnimationKind::GimbalLock));
        assert!(
            step("Euler's theorem").show.contains(Element::FrameC),
            "draws C"
        );
        // The recovery step's rotation is one where acos of the trace and atan2 part in the
        // tenth decimal of a degree, as its text says to look there.
        let recovery = Readout::of(&step("Recovering").rotation.unwrap()).recovery;
        let ten = |r: f64| format!("{:.10}", r.to_degrees());
        assert_ne!(
            ten(recovery.theta_acos),
            ten(recovery.theta),
            "acos loses digits here"
        );
        assert_eq!(ten(recovery.theta), "179.9999000000");
    }

    #[test]
    fn step_12_s_accuracy_claims_are_measured_against_32_digit_arithmetic() {
        let lesson = Lesson::built_in();
        let step = lesson
            .steps
            .iter()
            .find(|s| s.title.starts_with("Recovering"))
            .unwrap();
        let params = step.params(Params::default(), &Params::default());
        let lines = numbers::live_numbers(
            &step.numbers,
            &numbers::OnScreen::of(&params, None),
            AngleUnit::Degrees,
        );
        let against = lines
            .iter()
            .find(|l| l.starts_with("against 32-digit arithmetic"))
            .unwrap_or_else(|| panic!("{lines:#?}"));
        // What the truth says of each method, recomputed here from the same entries.
        let rec = crate::math::lecture::recovery(&params.rotation);
        let truth = crate::math::double_double::gap_from_end(&params.rotation, true).unwrap();
        let digits = |approximation: f64| {
            let error = (approximation - truth).abs();
            (error != 0.0).then(|| (truth / error).log10().floor())
        };
        let pi = std::f64::consts::PI;
        assert_eq!(digits(pi - rec.theta_acos), Some(4.0), "{against}");
        let subtracted = digits(pi - rec.theta).unwrap();
        assert!((9.0..=10.0).contains(&subtracted), "{subtracted}");
        assert!(digits(rec.from_end).is_none_or(|d| d >= 15.0), "{against}");
        assert!(
            against.contains("acos gets 4 significant digits"),
            "{against}"
        );
        assert!(
            against.contains(&format!("minus it, {subtracted} significant digits")),
            "{against}"
        );
        // And the matrix's own limit is said, not hidden behind "every digit".
        assert!(
            lines
                .iter()
                .any(|l| l.contains("the matrix holds about 10 digits")),
            "{lines:#?}"
        );
    }

    #[test]
    fn the_lesson_s_numbers_follow_the_frame_on_screen() {
        // Step 7 (gimbal lock) at the moment its animation holds θ at 0: the panel says ZYZ is
        // locked, with the family's sum, and that the pair on screen is as right as ψ = 0.
        use crate::scene::{AnimationFrame, Params};
        let params = Params::from_angles(
            crate::scene::Construction::Zyz,
            [30f64, 45.0, 60.0].map(f64::to_radians),
        );
        let at_lock = AnimationFrame {
            kind: AnimationKind::GimbalLock,
            t: 0.5,
        };
        let shown = numbers::OnScreen::of(&params, Some(at_lock));
        assert!(
            shown.angles[1].abs() < 1e-12,
            "θ held at 0: {:?}",
            shown.angles
        );
        let lines = numbers::live_numbers("gimbal-lock", &shown, AngleUnit::Degrees);
        assert!(
            lines
                .iter()
                .any(|l| l == "ZYZ is locked: only φ + ψ = 90.00° is fixed"),
            "{lines:?}"
        );
        assert!(
            lines
                .iter()
                .any(|l| l.contains("ψ = 0 is chosen") && l.contains("just as right")),
            "{lines:?}"
        );
        assert!(
            !lines.iter().any(|l| l.contains("ZYZ is not locked")),
            "{lines:?}"
        );
        // Still, the step's rotation is not locked, and the panel says so.
        let still = numbers::OnScreen::of(&params, None);
        let lines = numbers::live_numbers("gimbal-lock", &still, AngleUnit::Degrees);
        assert!(
            lines.iter().any(|l| l == "ZYZ is not locked here"),
            "{lines:?}"
        );
        // A student who drags θ to 2°: near the lock, with how much faster φ and ψ move.
        let near = Params::from_angles(
            crate::scene::Construction::Zyz,
            [30f64, 2.0, 60.0].map(f64::to_radians),
        );
        let lines = numbers::live_numbers(
            "gimbal-lock",
            &numbers::OnScreen::of(&near, None),
            AngleUnit::Degrees,
        );
        assert!(
            lines
                .iter()
                .any(|l| l.starts_with("Near the lock: θ is 2.00° from 0.00°")),
            "{lines:?}"
        );
    }

    #[test]
    fn the_orders_numbers_show_the_step_s_rotation_and_each_reading_so_far() {
        let params = Params::from_angles(
            crate::scene::Construction::Zyz,
            [30f64, 45.0, 60.0].map(f64::to_radians),
        );
        // Mid-way through the second step of both readings: θ half turned in each, φ done
        // about the moving axes, ψ done about the fixed ones.
        let moment = crate::scene::AnimationFrame {
            kind: AnimationKind::Readings,
            t: 0.5,
        };
        let shown = numbers::OnScreen::of(&params, Some(moment));
        let lines = numbers::live_numbers("orders", &shown, AngleUnit::Degrees);
        assert_eq!(lines[0], "φ = 30.00°, θ = 45.00°, ψ = 60.00°", "{lines:?}");
        assert!(
            lines.iter().any(
                |l| l.starts_with("Rot(Q, ψ) Rz(φ) Ry(θ) − Rz(φ) Ry(θ) Rz(ψ)")
                    && l.contains("Q = (0.612, 0.354, 0.707)")
            ),
            "{lines:?}"
        );
        assert!(
            lines.contains(&"moving axes so far: Rz(30.00°) Ry(22.50°) Rz(0.00°)".to_string()),
            "{lines:?}"
        );
        assert!(
            lines.contains(&"fixed axes so far: Rz(0.00°) Ry(22.50°) Rz(60.00°)".to_string()),
            "{lines:?}"
        );
        // Still, no reading is under way.
        let still = numbers::live_numbers(
            "orders",
            &numbers::OnScreen::of(&params, None),
            AngleUnit::Degrees,
        );
        assert!(!still.iter().any(|l| l.contains("so far")), "{still:?}");
    }

    #[test]
    fn every_live_formula_gives_the_angles_it_names() {
        // The ZYZ and ZYX formulas the lesson shows, evaluated as written, give the angles
        // back; and at each lock the one formula gives the fixed combination.
        use crate::math::Sequence;
        let deg = |d: f64| d.to_radians();
        for (phi, theta, psi) in [
            (30.0, 45.0, 60.0),
            (200.0, 170.0, 10.0),
            (350.0, 5.0, 300.0),
        ] {
            let r = Sequence::ZYZ.compose([deg(phi), deg(theta), deg(psi)]);
            let got: Vec<f64> = crate::formula::zyz_angles()
                .named()
                .iter()
                .map(|(_, f)| crate::math::wrap_full_turn(f.eval(&r)).to_degrees())
                .collect();
            for (g, want) in got.iter().zip([theta, phi, psi]) {
                assert!((g - want).abs() < 1e-9, "{got:?} for {phi}, {theta}, {psi}");
            }
        }
        for (phi, theta, psi) in [(30.0, -45.0, 60.0), (200.0, 80.0, 10.0)] {
            let r = Sequence::ZYX.compose([deg(phi), deg(theta), deg(psi)]);
            let [t, p, s] = crate::formula::zyx_angles()
                .named()
                .map(|(_, f)| f.eval(&r).to_degrees());
            assert!((t - theta).abs() < 1e-9);
            assert!((p.rem_euclid(360.0) - phi).abs() < 1e-9);
            assert!((s.rem_euclid(360.0) - psi).abs() < 1e-9);
        }
        for (sequence, theta, sign) in [
            (Sequence::ZYZ, 0.0, 1.0),
            (Sequence::ZYZ, 180.0, -1.0),
            (Sequence::ZYX, 90.0, -1.0),
            (Sequence::ZYX, -90.0, 1.0),
        ] {
            let (phi, psi) = (100.0, 20.0);
            let r = sequence.compose([deg(phi), deg(theta), deg(psi)]);
            let fixed = crate::formula::lock_combination().eval(&r).to_degrees();
            let want = phi + sign * psi;
            assert!(
                ((fixed - want).rem_euclid(360.0)).min((want - fixed).rem_euclid(360.0)) < 1e-9,
                "{sequence} θ = {theta}: {fixed} against {want}"
            );
        }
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
        let e = Lesson::parse(&step("body = \"boat\""))
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("step 1: body: unknown body 'boat' (known: aircraft, gripper)"),
            "{e}"
        );
        let e = Lesson::parse(&step("animate = \"compose\""))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("step 1: animate: compose plays the two orders of the step's compose"),
            "{e}"
        );
        let with_body = Lesson::parse(&step("body = \"gripper\"")).unwrap();
        assert_eq!(
            with_body.steps[0].body,
            Some(crate::scene::BodyModel::Gripper)
        );
        let e = Lesson::parse(&step("rotation = \"ZYZ:1,2\""))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("step 1: rotation: expected 3 numbers"), "{e}");
        // A teacher's step at gimbal lock keeps the angles written: φ = 40°, ψ = 20° on the
        // sliders, the labels and the captions, not the ψ = 0 member R fixes (60°, 0°).
        let locked = Lesson::parse(&step("rotation = \"ZYZ:40,0,20\"").replace(
            "[\"sphere\"]",
            "[\"sphere\", \"axes\", \"frame\", \"path\", \"spin\", \"labels\"]",
        ))
        .unwrap();
        let params = locked.steps[0].params(Params::default(), &Params::default());
        assert_eq!(
            params.angles.map(|a| a.to_degrees().round()),
            [40.0, 0.0, 20.0]
        );
        let scene = crate::scene::build_scene(&params, 4.0 / 3.0);
        let words: Vec<&str> = scene.labels.iter().map(|l| l.text.as_str()).collect();
        assert!(!words.iter().any(|w| w.contains("60°")), "{words:?}");
        assert!(words.iter().any(|w| w.contains("40°")), "{words:?}");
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
            assert!(e.contains("is not a step: give 1 to 12"), "{bad}: {e}");
        }
    }

    /// The example lesson teachers start from.
    const EXAMPLE: &str = include_str!("../../assets/lesson/example.toml");

    #[test]
    fn the_example_lesson_is_right() {
        use crate::math::rotation::{ry, rz};
        use glam::DVec3;
        let lesson = Lesson::parse(EXAMPLE).unwrap();
        assert_eq!(lesson.len(), 3);
        let quarter_turns = rz(90f64.to_radians()) * ry(90f64.to_radians());
        for step in &lesson.steps[..2] {
            let r = step.rotation.expect("its own rotation");
            assert!(crate::math::max_abs_difference(&r, &quarter_turns) < 1e-12);
        }
        let q = lesson.steps[0].rotation.unwrap() * DVec3::Z;
        assert!(q.abs_diff_eq(DVec3::Y, 1e-12), "Q = (0, 1, 0): {q}");
        let one_turn = Readout::of(&quarter_turns).axis_angle;
        assert!((one_turn.angle.to_degrees() - 120.0).abs() < 1e-9);
        let k = DVec3::new(-1.0, 1.0, 1.0).normalize();
        assert!(one_turn.axis.abs_diff_eq(k, 1e-12), "{}", one_turn.axis);
        assert_eq!(lesson.steps[1].animate, Some(AnimationKind::EulerTheorem));
        assert!(lesson.steps[1].show.contains(Element::EulerAxis));
        let half = Readout::of(&lesson.steps[2].rotation.unwrap()).axis_angle;
        assert!((half.angle.to_degrees() - 180.0).abs() < 1e-9);
        let k = DVec3::new(1.0, 0.0, 1.0).normalize();
        assert!(half.axis.abs_diff_eq(k, 1e-12), "{}", half.axis);
        // Its header documents every key a step's numbers may name.
        for key in numbers::KEYS {
            assert!(
                EXAMPLE.contains(&format!(" {key},")) || EXAMPLE.contains(&format!(" {key};")),
                "{key}"
            );
        }
    }

    /// `text` read as the file `my.toml`: the error's line and its one-line message.
    fn located(text: &str) -> (Option<usize>, String) {
        let e = Lesson::parse_file("my.toml", text).unwrap_err();
        let message = e.to_string();
        assert_eq!(message.lines().count(), 1, "{message}");
        match e {
            InputError::AtLine { line, .. } => (line, message),
            other => panic!("not located: {other}"),
        }
    }

    #[test]
    fn a_lesson_file_error_names_the_file_line_step_and_key() {
        let good = "# two steps\n\n[[step]]\ntitle = \"a\"\ntext = \"a. b.\"\nformula = \"f\"\nnumbers = \"zyz\"\nshow = [\"sphere\"]\nview = [25, 20]\n";
        let two = format!("{good}\n{}", &good[12..]);
        assert_eq!(Lesson::parse_file("my.toml", &two).unwrap().len(), 2);
        let in_second = |from: &str, to: &str| {
            let (first, second) = two.split_at(good.len());
            located(&format!("{first}{}", second.replacen(from, to, 1)))
        };
        let cases = [
            (
                in_second("\"sphere\"", "\"spheres\""),
                17,
                "step 2: show: unknown element 'spheres'",
            ),
            (
                in_second("\"zyz\"", "\"abc\""),
                16,
                "step 2: numbers: unknown 'abc'",
            ),
            (
                in_second("view = [25, 20]", "view = [25, 20]\nanimate = \"spin\""),
                19,
                "step 2: animate: unknown animation 'spin'",
            ),
            (
                in_second("view = [25, 20]", "rotation = \"ZYZ:1,2\"\nview = [25, 20]"),
                18,
                "step 2: rotation: expected 3 numbers",
            ),
            (
                in_second("view = [25, 20]", "rotation = \"zyz:1,2,3\"\ncolour = 1"),
                19,
                "step 2: colour: unknown key (known: title, text,",
            ),
            (
                in_second("title = \"a\"\n", ""),
                12,
                "step 2: title: missing",
            ),
            (
                in_second("[\"sphere\"]", "\"sphere\""),
                17,
                "step 2: show: invalid type",
            ),
            (
                in_second("[25, 20]", "[nan, 20]"),
                18,
                "step 2: view: give two finite numbers",
            ),
            (in_second("[[step]]", "[[step]"), 12, "my.toml:12: "),
        ];
        for ((line, message), want_line, want) in cases {
            assert_eq!(line, Some(want_line), "{message}");
            assert!(
                message.starts_with(&format!("my.toml:{want_line}: ")),
                "{message}"
            );
            assert!(message.contains(want), "{message} lacks {want}");
        }
        let (line, message) = located("# nothing yet\n");
        assert_eq!(line, None);
        assert!(
            message.starts_with("my.toml: lesson: it has no [[step]]"),
            "{message}"
        );
        for outside in [
            "\ntitel = \"x\"\n",
            "\nstep = 3\n",
            "\n[step]\ntitle = \"x\"\n",
        ] {
            let (line, message) = located(outside);
            assert_eq!(line, Some(2), "{message}");
            assert!(
                message.starts_with("my.toml:2: lesson: it holds only [[step]] tables ("),
                "{message}"
            );
        }
    }
}
