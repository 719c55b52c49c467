//! Worksheets: a problem set for homework or an exam, and its answer key, from the practice
//! generator (`crate::practice`), written as a whole LaTeX document (TikZ figures through
//! `tikz.rs` over `crate::projected`) or as one JSON object. The same seed and kinds give the
//! same problems, in the same order, as the window's practice, and byte-identical files.

use super::provenance::{Provenance, software};
use super::tikz::{TikzWidth, tikz_picture};
use crate::input::InputError;
use crate::math::{AxisAngle, rows_of};
use crate::practice::{Degenerate, Exercise, Kind, exercise};
use crate::projected::project;
use crate::render::view3d::{Captions, scene_for};
use crate::scene::describe::Description;
use crate::scene::{Construction, Element, ElementSet, Params};
use crate::shown::fixed;
use glam::DMat3;
use serde::Serialize;
use std::fmt::Write;
use std::path::Path;

/// Problems on a sheet unless `--count` says otherwise.
pub const DEFAULT_COUNT: u64 = 10;
/// The most problems a sheet takes.
pub const MAX_COUNT: u64 = 200;
/// The find-the-angles figure's size in pixels (1/96 in): 6.6 cm × 5.3 cm, so two fit
/// side by side with their text on a page.
const FIGURE_PIXELS: [u32; 2] = [250, 200];

/// What a sheet holds: the set (kinds and seed, as `practice` takes them), how many
/// problems, and whether the answer key goes with it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Worksheet {
    /// The kinds taken in turn; never empty (all of them when none were asked for).
    pub kinds: Vec<Kind>,
    pub seed: u64,
    pub count: u64,
    /// With the answers and hints (the teacher's copy).
    pub answers: bool,
}

/// The file a sheet is written as, from its extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WorksheetFormat {
    /// `.tex`: a whole LaTeX document.
    Latex,
    /// `.json`: one JSON object, numbers at full precision.
    Json,
}

impl WorksheetFormat {
    /// The format `path`'s extension names; `.tex` or `.json`.
    pub fn from_path(path: &Path) -> Result<WorksheetFormat, InputError> {
        let extension = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase());
        match extension.as_deref() {
            Some("tex") => Ok(WorksheetFormat::Latex),
            Some("json") => Ok(WorksheetFormat::Json),
            _ => Err(InputError::invalid(
                "--worksheet",
                format!(
                    "'{}' has no known extension (known: .tex for LaTeX, .json)",
                    crate::shown::shown_path(path)
                ),
            )),
        }
    }
}

/// `--count` as typed: a whole number from 1 to [`MAX_COUNT`]; [`DEFAULT_COUNT`] when absent.
pub fn parse_count(text: Option<&str>) -> Result<u64, InputError> {
    let Some(text) = text else {
        return Ok(DEFAULT_COUNT);
    };
    match text.trim().parse::<u64>() {
        Ok(n) if (1..=MAX_COUNT).contains(&n) => Ok(n),
        _ => Err(InputError::invalid(
            "--count",
            format!(
                "'{}' is not a whole number from 1 to {MAX_COUNT}",
                crate::shown::shown_text(text)
            ),
        )),
    }
}

impl Worksheet {
    /// A sheet of `count` problems; `kinds` empty means all of them, as in `practice`.
    pub fn new(kinds: &[Kind], seed: u64, count: u64, answers: bool) -> Worksheet {
        let kinds = if kinds.is_empty() {
            Kind::ALL.to_vec()
        } else {
            kinds.to_vec()
        };
        Worksheet {
            kinds,
            seed,
            count,
            answers,
        }
    }

    /// The problems: exercises 0, 1, 2, … of the set, as the window's practice shows them.
    pub fn problems(&self) -> Vec<Exercise> {
        (0..self.count)
            .map(|i| exercise(&self.kinds, self.seed, i))
            .collect()
    }

    /// The kinds as `--kind` takes them: one name, or `all` for all of them in turn.
    pub fn kind_flag(&self) -> &'static str {
        match self.kinds.as_slice() {
            [one] => one.name(),
            _ => "all",
        }
    }

    /// The command that writes this sheet again, to `file`.
    pub fn command(&self, file: &str) -> String {
        format!(
            "eulerlab practice --worksheet {file} --kind {} --count {} --seed {}{}",
            self.kind_flag(),
            self.count,
            self.seed,
            if self.answers { " --answers" } else { "" }
        )
    }

    /// The sheet in `format`.
    pub fn to_bytes(&self, format: WorksheetFormat) -> Vec<u8> {
        match format {
            WorksheetFormat::Latex => self.to_latex().into_bytes(),
            WorksheetFormat::Json => self.to_json().into_bytes(),
        }
    }
}

// ---------------------------------------------------------------------------------------
// The problems as data

/// The name a degenerate case has in JSON.
pub fn degenerate_name(degenerate: Degenerate) -> &'static str {
    match degenerate {
        Degenerate::GimbalLock => "gimbal-lock",
        Degenerate::HalfTurn => "half-turn",
        Degenerate::NoTurn => "no-turn",
        Degenerate::AtPole => "pole",
    }
}

/// The convention's name and its product, as the sheet states them ("R = Rz(φ) …").
fn convention(construction: Construction) -> (&'static str, String) {
    let (name, product) = crate::practice::exercise::convention_words(construction);
    (name, format!("R = {product}"))
}

/// One problem as the JSON file gives it.
#[derive(Clone, Debug, Serialize)]
pub struct ProblemJson {
    pub number: u64,
    pub kind: &'static str,
    pub text: String,
    /// Find the angles: ZYZ or ZYX.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub convention: Option<&'static str>,
    /// The matrix given (rows): the target (find the angles) or R (read the matrix); none
    /// for predict Q, whose matrix would give Q away.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub matrix: Option<[[f64; 3]; 3]>,
    /// The rest of what is given: the convention's product (find the angles), φ and θ in
    /// degrees (predict Q).
    pub given: serde_json::Value,
    /// The degenerate case put in on purpose, if any.
    pub degenerate: Option<&'static str>,
    /// Only with the answers.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub answer: Option<serde_json::Value>,
    /// Only with the answers.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hints: Option<Vec<String>>,
}

/// The whole sheet as the JSON file gives it.
#[derive(Clone, Debug, Serialize)]
pub struct WorksheetJson {
    pub seed: u64,
    pub kinds: Vec<&'static str>,
    pub count: u64,
    pub answers: bool,
    pub problems: Vec<ProblemJson>,
}

/// The answer, full precision, angles in degrees.
fn answer_json(exercise: &Exercise) -> serde_json::Value {
    let text = exercise.solution();
    match exercise {
        Exercise::FindAngles {
            construction,
            angles,
            target,
            ..
        } => {
            let [phi, theta, psi] = angles.map(f64::to_degrees);
            serde_json::json!({
                "convention": convention(*construction).0,
                "phi": phi,
                "theta": theta,
                "psi": psi,
                "matrix": rows_of(target),
                "text": text,
            })
        }
        Exercise::ReadMatrix { matrix, .. } => {
            let aa = AxisAngle::from_matrix(matrix);
            serde_json::json!({
                "angle": aa.angle.to_degrees(),
                "axis": aa.axis.to_array(),
                "axis_defined": aa.axis_defined,
                "sign_arbitrary": aa.sign_arbitrary,
                "text": text,
            })
        }
        Exercise::PredictQ { .. } => serde_json::json!({
            "point": exercise.rotation().z_axis.to_array(),
            "text": text,
        }),
    }
}

impl Worksheet {
    /// The sheet as data.
    pub fn to_data(&self) -> WorksheetJson {
        let problems = self
            .problems()
            .iter()
            .zip(1..)
            .map(|(e, number)| {
                let (convention_name, matrix, given) = match e {
                    Exercise::FindAngles {
                        construction,
                        target,
                        ..
                    } => {
                        let (name, product) = convention(*construction);
                        (
                            Some(name),
                            Some(rows_of(target)),
                            serde_json::json!({ "convention": name, "product": product }),
                        )
                    }
                    Exercise::ReadMatrix { matrix, .. } => {
                        (None, Some(rows_of(matrix)), serde_json::json!({}))
                    }
                    Exercise::PredictQ { phi, theta } => (
                        None,
                        None,
                        serde_json::json!({
                            "phi": phi.to_degrees(),
                            "theta": theta.to_degrees(),
                            "n": [0.0, 0.0, 1.0],
                        }),
                    ),
                };
                ProblemJson {
                    number,
                    kind: e.kind().name(),
                    text: e.paper_prompt(),
                    convention: convention_name,
                    matrix,
                    given,
                    degenerate: e.degenerate().map(degenerate_name),
                    answer: self.answers.then(|| answer_json(e)),
                    hints: self
                        .answers
                        .then(|| e.hints().into_iter().map(|h| h.text).collect()),
                }
            })
            .collect();
        WorksheetJson {
            seed: self.seed,
            kinds: self.kinds.iter().map(|k| k.name()).collect(),
            count: self.count,
            answers: self.answers,
            problems,
        }
    }

    /// The sheet as one JSON object (pretty-printed, numbers at full precision), ending in a
    /// newline.
    pub fn to_json(&self) -> String {
        let mut text =
            serde_json::to_string_pretty(&self.to_data()).expect("the sheet's data is plain JSON");
        text.push('\n');
        text
    }
}

// ---------------------------------------------------------------------------------------
// Text to LaTeX

/// How one character of the program's text is written in LaTeX.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Piece {
    /// Running text.
    Text(&'static str),
    /// Math (set between `$`s; neighbouring math pieces share one pair).
    Math(&'static str),
    /// A subscript (₂, ₖ): joins the subscripts around it in one `_{…}`.
    Sub(&'static str),
    /// A superscript (², ᵀ, °, ′): joins the superscripts around it in one `^{…}`.
    Sup(&'static str),
}

/// The LaTeX of one character, or `None` where the sheet does not know it (a test holds
/// every character the exercises write to this).
pub fn piece(c: char) -> Option<Piece> {
    use Piece::{Math, Sub, Sup, Text};
    Some(match c {
        '#' => Text("\\#"),
        '$' => Text("\\$"),
        '%' => Text("\\%"),
        '&' => Text("\\&"),
        '_' => Text("\\_"),
        '{' => Text("\\{"),
        '}' => Text("\\}"),
        '~' => Text("\\textasciitilde{}"),
        '^' => Text("\\textasciicircum{}"),
        '\\' => Text("\\textbackslash{}"),
        // Not in the OT1 text fonts: as math.
        '<' => Math("<"),
        '>' => Math(">"),
        '|' => Math("|"),
        '"' => Text("''"),
        '\n' | '\t' | '\r' => Text(" "),
        ' '..='~' => Text(ascii(c)),
        // Greek, lower case then upper case.
        'α' => Math("\\alpha"),
        'β' => Math("\\beta"),
        'γ' => Math("\\gamma"),
        'δ' => Math("\\delta"),
        'ε' => Math("\\epsilon"),
        'ζ' => Math("\\zeta"),
        'η' => Math("\\eta"),
        'θ' | 'ϑ' => Math("\\theta"),
        'ι' => Math("\\iota"),
        'κ' => Math("\\kappa"),
        'λ' => Math("\\lambda"),
        'μ' => Math("\\mu"),
        'ν' => Math("\\nu"),
        'ξ' => Math("\\xi"),
        'π' => Math("\\pi"),
        'ρ' => Math("\\rho"),
        'σ' => Math("\\sigma"),
        'τ' => Math("\\tau"),
        'υ' => Math("\\upsilon"),
        'φ' | 'ϕ' => Math("\\phi"),
        'χ' => Math("\\chi"),
        'ψ' => Math("\\psi"),
        'ω' => Math("\\omega"),
        'Γ' => Math("\\Gamma"),
        'Δ' => Math("\\Delta"),
        'Θ' => Math("\\Theta"),
        'Λ' => Math("\\Lambda"),
        'Ξ' => Math("\\Xi"),
        'Π' => Math("\\Pi"),
        'Σ' => Math("\\Sigma"),
        'Φ' => Math("\\Phi"),
        'Ψ' => Math("\\Psi"),
        'Ω' => Math("\\Omega"),
        // Subscripts.
        '₀' => Sub("0"),
        '₁' => Sub("1"),
        '₂' => Sub("2"),
        '₃' => Sub("3"),
        '₄' => Sub("4"),
        '₅' => Sub("5"),
        '₆' => Sub("6"),
        '₇' => Sub("7"),
        '₈' => Sub("8"),
        '₉' => Sub("9"),
        '₊' => Sub("+"),
        '₋' => Sub("-"),
        '₌' => Sub("="),
        '₍' => Sub("("),
        '₎' => Sub(")"),
        'ₐ' => Sub("a"),
        'ₑ' => Sub("e"),
        'ₕ' => Sub("h"),
        'ᵢ' => Sub("i"),
        'ⱼ' => Sub("j"),
        'ₖ' => Sub("k"),
        'ₗ' => Sub("l"),
        'ₘ' => Sub("m"),
        'ₙ' => Sub("n"),
        'ₒ' => Sub("o"),
        'ₚ' => Sub("p"),
        'ₛ' => Sub("s"),
        'ₜ' => Sub("t"),
        'ₓ' => Sub("x"),
        // Superscripts, the degree sign and primes among them.
        '⁰' => Sup("0"),
        '¹' => Sup("1"),
        '²' => Sup("2"),
        '³' => Sup("3"),
        '⁴' => Sup("4"),
        '⁵' => Sup("5"),
        '⁶' => Sup("6"),
        '⁷' => Sup("7"),
        '⁸' => Sup("8"),
        '⁹' => Sup("9"),
        '⁺' => Sup("+"),
        '⁻' => Sup("-"),
        '⁼' => Sup("="),
        '⁽' => Sup("("),
        '⁾' => Sup(")"),
        'ⁱ' => Sup("i"),
        'ⁿ' => Sup("n"),
        'ᵀ' => Sup("\\mathsf{T}"),
        '°' => Sup("\\circ"),
        '′' => Sup("\\prime"),
        '″' => Sup("\\prime\\prime"),
        '‴' => Sup("\\prime\\prime\\prime"),
        // Operators and relations.
        '−' => Math("-"),
        '±' => Math("\\pm"),
        '∓' => Math("\\mp"),
        '×' => Math("\\times"),
        '·' | '⋅' => Math("\\cdot"),
        '∘' => Math("\\circ"),
        '÷' => Math("\\div"),
        '∗' => Math("*"),
        '⁄' | '∕' => Math("/"),
        '√' => Math("\\surd"),
        '∞' => Math("\\infty"),
        '∂' => Math("\\partial"),
        '∇' => Math("\\nabla"),
        '∑' => Math("\\sum"),
        '∏' => Math("\\prod"),
        '∫' => Math("\\int"),
        '≤' | '⩽' => Math("\\le"),
        '≥' | '⩾' => Math("\\ge"),
        '≠' => Math("\\ne"),
        '≈' => Math("\\approx"),
        '≃' => Math("\\simeq"),
        '≅' => Math("\\cong"),
        '≡' => Math("\\equiv"),
        '∼' => Math("\\sim"),
        '∝' => Math("\\propto"),
        '≪' => Math("\\ll"),
        '≫' => Math("\\gg"),
        '∈' => Math("\\in"),
        '∉' => Math("\\notin"),
        '⊂' => Math("\\subset"),
        '⊆' => Math("\\subseteq"),
        '∩' => Math("\\cap"),
        '∪' => Math("\\cup"),
        '∅' => Math("\\emptyset"),
        '∀' => Math("\\forall"),
        '∃' => Math("\\exists"),
        '∧' => Math("\\wedge"),
        '∨' => Math("\\vee"),
        '¬' => Math("\\neg"),
        '⊥' => Math("\\perp"),
        '∥' | '‖' => Math("\\|"),
        '∠' => Math("\\angle"),
        '⟨' => Math("\\langle"),
        '⟩' => Math("\\rangle"),
        '→' | '⟶' => Math("\\to"),
        '←' => Math("\\leftarrow"),
        '↔' => Math("\\leftrightarrow"),
        '⇒' => Math("\\Rightarrow"),
        '⇔' => Math("\\Leftrightarrow"),
        '↦' => Math("\\mapsto"),
        'ℝ' => Math("\\mathbb{R}"),
        'ℓ' => Math("\\ell"),
        '…' => Text("\\ldots{}"),
        '⋯' => Math("\\cdots"),
        // Punctuation and spaces.
        '–' => Text("--"),
        '—' => Text("---"),
        '‐' | '‑' => Text("-"),
        '‘' => Text("`"),
        '’' => Text("'"),
        '“' => Text("``"),
        '”' => Text("''"),
        '«' => Text("<<"),
        '»' => Text(">>"),
        '\u{a0}' => Text("~"),
        '\u{2009}' | '\u{202f}' | '\u{2006}' => Text("\\,"),
        '\u{2002}'..='\u{2005}' => Text(" "),
        '\u{200b}' => Text(""),
        '•' => Math("\\bullet"),
        '§' => Text("\\S{}"),
        '¶' => Text("\\P{}"),
        '✓' | '✔' => Math("\\checkmark"),
        '✗' | '✘' => Math("\\times"),
        // Accented Latin letters (names).
        'é' => Text("\\'e"),
        'è' => Text("\\`e"),
        'ê' => Text("\\^e"),
        'ë' => Text("\\\"e"),
        'á' => Text("\\'a"),
        'à' => Text("\\`a"),
        'â' => Text("\\^a"),
        'ä' => Text("\\\"a"),
        'í' => Text("\\'{\\i}"),
        'ï' => Text("\\\"{\\i}"),
        'ó' => Text("\\'o"),
        'ô' => Text("\\^o"),
        'ö' => Text("\\\"o"),
        'ú' => Text("\\'u"),
        'ü' => Text("\\\"u"),
        'ç' => Text("\\c{c}"),
        'ñ' => Text("\\~n"),
        'ß' => Text("\\ss{}"),
        'É' => Text("\\'E"),
        'Ö' => Text("\\\"O"),
        'Ü' => Text("\\\"U"),
        'Ä' => Text("\\\"A"),
        _ => return None,
    })
}

/// A printable ASCII character that LaTeX sets as it is.
fn ascii(c: char) -> &'static str {
    const PRINTABLE: &str = " !\"#$%&'()*+,-./0123456789:;<=>?@ABCDEFGHIJKLMNOPQRSTUVWXYZ[\\]^_`abcdefghijklmnopqrstuvwxyz{|}~";
    let i = (c as usize).saturating_sub(32).min(PRINTABLE.len() - 1);
    &PRINTABLE[i..=i]
}

/// The program's text (a prompt, a hint, a solution) as LaTeX running text: every
/// character known to [`piece`] (anything else becomes a bold `?`), math where it needs
/// math, subscripts and superscripts grouped (R₂₃ is `R$_{23}$`, θₖ is `$\theta_{k}$`),
/// and a hyphen before a number set as a minus sign (`-90°`). Pure ASCII.
pub fn prose(text: &str) -> String {
    let mut out = String::new();
    let mut math = String::new();
    let mut script: Option<(bool, String)> = None; // (superscript, content)
    // Which scripts the current math atom has had, so a second subscript gets its own atom.
    let mut had = [false, false];
    let chars: Vec<char> = text.chars().collect();
    let close_script =
        |math: &mut String, script: &mut Option<(bool, String)>, had: &mut [bool; 2]| {
            if let Some((sup, content)) = script.take() {
                if had[usize::from(sup)] {
                    math.push_str("{}");
                    *had = [false, false];
                }
                had[usize::from(sup)] = true;
                write!(math, "{}{{{content}}}", if sup { '^' } else { '_' }).ok();
            }
        };
    let push_math = |math: &mut String, s: &str| {
        let ends_in_word = math.ends_with(|c: char| c.is_ascii_alphabetic())
            && math
                .rfind('\\')
                .is_some_and(|i| math[i + 1..].chars().all(|c| c.is_ascii_alphabetic()));
        if ends_in_word && s.starts_with(|c: char| c.is_ascii_alphabetic()) {
            math.push(' ');
        }
        math.push_str(s);
    };
    let at = |i: usize, back: usize| i.checked_sub(back).and_then(|j| chars.get(j)).copied();
    let word_before = |i: usize| at(i, 1).is_some_and(char::is_alphanumeric);
    for (i, &c) in chars.iter().enumerate() {
        let minus = c == '-' && at(i + 1, 0).is_some_and(|n| n.is_ascii_digit()) && !word_before(i);
        // Rz(φ), Ry(θ), Rx(ψ): the lecture's elementary rotations, their axis as a subscript.
        let elementary = matches!(c, 'x' | 'y' | 'z')
            && at(i, 1) == Some('R')
            && !word_before(i - 1)
            && at(i + 1, 0) == Some('(');
        let p = match c {
            _ if minus => Piece::Math("-"),
            'x' if elementary => Piece::Sub("x"),
            'y' if elementary => Piece::Sub("y"),
            'z' if elementary => Piece::Sub("z"),
            _ => piece(c).unwrap_or(Piece::Text("\\textbf{?}")),
        };
        match p {
            Piece::Sub(s) | Piece::Sup(s) => {
                let sup = matches!(p, Piece::Sup(_));
                match &mut script {
                    Some((kind, content)) if *kind == sup => {
                        if content.ends_with(|c: char| c.is_ascii_alphabetic())
                            && s.starts_with('\\')
                        {
                            content.push(' ');
                        }
                        content.push_str(s);
                    }
                    _ => {
                        close_script(&mut math, &mut script, &mut had);
                        script = Some((sup, s.to_string()));
                    }
                }
            }
            Piece::Math(s) => {
                close_script(&mut math, &mut script, &mut had);
                had = [false, false];
                push_math(&mut math, s);
            }
            Piece::Text(s) => {
                close_script(&mut math, &mut script, &mut had);
                had = [false, false];
                if !math.is_empty() {
                    write!(out, "${}$", std::mem::take(&mut math)).ok();
                }
                out.push_str(s);
            }
        }
    }
    close_script(&mut math, &mut script, &mut had);
    if !math.is_empty() {
        write!(out, "${math}$").ok();
    }
    out
}

// ---------------------------------------------------------------------------------------
// The LaTeX document

/// A matrix as `pmatrix` rows, to three decimals (as the hints quote its entries).
fn pmatrix(m: &DMat3) -> String {
    let rows = rows_of(m)
        .map(|row| row.map(|v| fixed(v, 3)).join(" & "))
        .join(" \\\\ ");
    format!("\\begin{{pmatrix}} {rows} \\end{{pmatrix}}")
}

/// A number as the sheet's math shows it: up to three decimals, no trailing zeros.
fn short(value: f64) -> String {
    super::decimal(value, 3)
}

/// The find-the-angles figure: the target rotation as the frame n, o, a on the sphere, with
/// the grid and the base axes; nothing that would give the angles away (no path, no Q, no
/// captions).
pub fn target_figure(
    target: &DMat3,
    construction: Construction,
    number: u64,
    description: &Description,
    seed: u64,
) -> String {
    let mut params = Params::from_matrix(*target).with_construction(construction);
    let mut show = ElementSet::none();
    for e in [
        Element::Sphere,
        Element::Grid,
        Element::Axes,
        Element::Frame,
        Element::Labels,
    ] {
        show.set(e, true);
    }
    params.show = show;
    let [width, height] = FIGURE_PIXELS;
    let mut scene = scene_for(&params, [width, height], 1.0, Captions::Over);
    // A gimbal lock's caption would say what the problem asks.
    scene.notes.clear();
    let flat = project(&scene, &params.camera, width, height, 1.0);
    let provenance = Provenance {
        software: software(),
        params: serde_json::json!({
            "worksheet": { "seed": seed, "problem": number },
            "rotation": rows_of(target),
            "construction": params.construction,
            "show": params.show.names(),
        })
        .to_string(),
        description: Some(description.clone()),
    };
    tikz_picture(&flat, &provenance, false, TikzWidth::Natural)
}

/// The document's head. It is tagged PDF (the LaTeX kernel's `\DocumentMetadata` with
/// tagpdf, as TeX Live 2022 has them), tagged by hand: the automatic paragraph tagging of
/// that release breaks on TikZ's nodes and nested minipages, and a sheet's blocks are few and
/// known. Each block is one structure element holding one marked-content run (`\tagbegin`,
/// `\tagend`); every block sits in a minipage or on one line, so no run crosses a page.
const PREAMBLE: &str = r"\DocumentMetadata{testphase=tagpdf,lang=en}
\documentclass[11pt,a4paper]{article}
\usepackage[utf8]{inputenc}
\usepackage[margin=2.2cm]{geometry}
\usepackage{amsmath}
\usepackage{amssymb}
\usepackage{tikz}
\usepackage{hyperref}
\tagpdfsetup{paratagging=false}
\newcommand{\tagbegin}[2][]{\tagstructbegin{tag=#2,#1}\tagmcbegin{tag=#2}}
\newcommand{\tagend}{\tagmcend\tagstructend}
\setlength{\parindent}{0pt}
\setlength{\parskip}{0.4\baselineskip}
\newcommand{\problemhead}[2]{\par\medskip\tagbegin{H2}\textbf{Problem #1}\quad\textit{#2}\tagend\par\nopagebreak}
";

impl Worksheet {
    /// The sheet as a whole LaTeX document (ASCII; pdflatex compiles it).
    pub fn to_latex(&self) -> String {
        let mut out = String::new();
        out.push_str(PREAMBLE);
        writeln!(
            out,
            "% Written by {}: {}",
            software(),
            self.command("FILE.tex")
        )
        .ok();
        // The PDF's title, which a reader's window and a screen reader give (WCAG 2.4.2).
        writeln!(
            out,
            "\\hypersetup{{pdftitle={{{}}}, pdfdisplaydoctitle=true}}",
            self.title()
        )
        .ok();
        out.push_str("\\begin{document}\n");
        self.header(&mut out);
        let problems = self.problems();
        for (e, number) in problems.iter().zip(1..) {
            self.problem(&mut out, e, number);
        }
        if self.answers {
            out.push_str("\n\\clearpage\n\\tagbegin{H1}\\section*{Answer key}\\tagend\n");
            writeln!(
                out,
                "\\tagbegin{{P}}Seed {}, {} problems. Each answer, then the hints the practice window gives, in order.\\tagend\\par\n",
                self.seed, self.count
            )
            .ok();
            for (e, number) in problems.iter().zip(1..) {
                answer(&mut out, e, number);
            }
        }
        out.push_str("\\end{document}\n");
        out
    }

    /// The sheet's title, at its top and as the PDF's title.
    fn title(&self) -> &'static str {
        if self.answers {
            "3D rotations: problem set, with answer key"
        } else {
            "3D rotations: problem set"
        }
    }

    fn header(&self, out: &mut String) {
        let kinds = match self.kinds.as_slice() {
            [_] => String::new(),
            all => format!(
                " ({})",
                all.iter().map(|k| k.name()).collect::<Vec<_>>().join(", ")
            ),
        };
        let title = self.title();
        writeln!(
            out,
            "\\begin{{center}}\n\\tagbegin{{H1}}{{\\Large\\bfseries {title}}}\\tagend\\\\[3pt]\n\\tagbegin{{P}}ME/SE 740, lecture 9: Euler angles, Tait--Bryan angles, Euler's theorem\\tagend\n\\end{{center}}"
        )
        .ok();
        writeln!(
            out,
            "\\tagbegin{{P}}\\textbf{{Seed}} {} \\hfill \\textbf{{Kind}} {}{kinds} \\hfill \\textbf{{Problems}} {}\\tagend\\par\n{{\\small\\raggedright \\tagbegin{{P}}Regenerate with \\texttt{{{}}}\\tagend\\par}}",
            self.seed,
            self.kind_flag(),
            self.count,
            self.command("FILE.tex")
        )
        .ok();
        out.push_str("\\medskip \\tagbegin{P}Name: \\rule{7cm}{0.4pt}\\tagend\\par\n");
        out.push_str(concat!(
            "{\\small\\tagbegin{P}\\textbf{Conventions.} Column vectors, $v' = R\\,v$. ",
            "ZYZ: $R = R_z(\\phi)\\,R_y(\\theta)\\,R_z(\\psi)$, $\\theta \\in [0^\\circ, 180^\\circ]$; ",
            "ZYX: $R = R_z(\\phi)\\,R_y(\\theta)\\,R_x(\\psi)$, $\\theta \\in [-90^\\circ, 90^\\circ]$; ",
            "$\\phi, \\psi \\in [0^\\circ, 360^\\circ)$. ",
            "Euler's theorem: $R$ is one turn by $\\theta_k \\in [0^\\circ, 180^\\circ]$ about a unit axis $\\mathbf{k}$. ",
            "$N = (0, 0, 1)^{\\mathsf{T}}$, $Q = R\\,N$.\\tagend}\\par\n",
        ));
    }

    fn problem(&self, out: &mut String, e: &Exercise, number: u64) {
        // One problem never splits across pages.
        out.push_str("\n\\tagstructbegin{tag=Sect}\\noindent\\begin{minipage}{\\linewidth}\n");
        writeln!(out, "\\problemhead{{{number}}}{{{}}}", e.kind().title()).ok();
        match e {
            Exercise::FindAngles {
                construction,
                target,
                ..
            } => {
                out.push_str("\\begin{minipage}[t]{0.52\\linewidth}\\vspace{0pt}\n");
                // On paper there are no sliders: the window's prompt gives way to the task.
                writeln!(
                    out,
                    "{}\n{}",
                    said("P", &e.paper_prompt()),
                    matrix_formula(target)
                )
                .ok();
                out.push_str("\\end{minipage}\\hfill\n");
                out.push_str("\\begin{minipage}[t]{0.44\\linewidth}\\vspace{0pt}\\centering\n");
                let description = target_description(target, number);
                let figure = target_figure(target, *construction, number, &description, self.seed);
                writeln!(
                    out,
                    "{}",
                    tagged("Figure", Some(&description.text), &figure)
                )
                .ok();
                writeln!(
                    out,
                    "\\\\[2pt]{{\\footnotesize {}}}\n\\end{{minipage}}",
                    tagged(
                        "Caption",
                        None,
                        "The target frame (n, o, a), the base axes x, y, z."
                    )
                )
                .ok();
            }
            Exercise::ReadMatrix { matrix, .. } => {
                writeln!(
                    out,
                    "{}\n{}",
                    said("P", &e.prompt()),
                    matrix_formula(matrix)
                )
                .ok();
            }
            Exercise::PredictQ { phi, theta } => {
                let (phi, theta) = (short(phi.to_degrees()), short(theta.to_degrees()));
                let formula = format!(
                    "\\phi = {phi}^\\circ, \\qquad \\theta = {theta}^\\circ, \\qquad N = (0, 0, 1)^{{\\mathsf{{T}}}}, \\qquad Q = R_z(\\phi)\\,R_y(\\theta)\\,N = \\;?"
                );
                let words = format!(
                    "phi = {phi} degrees, theta = {theta} degrees, N = (0, 0, 1); Q = Rz(phi) Ry(theta) N = ?"
                );
                writeln!(
                    out,
                    "{}\n{}",
                    said("P", &e.prompt()),
                    display(&words, &formula)
                )
                .ok();
            }
        }
        out.push_str("\\end{minipage}\\par\\bigskip\\tagstructend\n");
    }
}

/// One tagged block: the structure element `tag` (with its alternate text, which a formula
/// and a figure need) holding `body` as one marked-content run.
fn tagged(tag: &str, alt: Option<&str>, body: &str) -> String {
    match alt {
        Some(alt) => tagged_as(tag, &format!("alt={{{}}}", alt_value(alt)), body),
        None => format!("\\tagbegin{{{tag}}}{body}\\tagend"),
    }
}

/// `tagged` with the structure element's own keys (`alt=…`, `actualtext=…`).
fn tagged_as(tag: &str, keys: &str, body: &str) -> String {
    format!("\\tagbegin[{keys}]{{{tag}}}{body}\\tagend")
}

/// The program's `text` set as running text (`prose`) in the element `tag`, whose actual
/// text is the same words as a screen reader can say them (`spoken`): set in type, a
/// formula's scripts and roots stand apart, and √(R₁₁² + R₂₁²) extracts as "(R211 + R221)"
/// with the root on the line above.
fn said(tag: &str, text: &str) -> String {
    let spoken = alt_value(&spoken(text));
    tagged_as(tag, &format!("actualtext={{{spoken}}}"), &prose(text))
}

/// `text` in plain ASCII words: Greek letters and symbols by their names, scripts written
/// out ("R₁₁²" is "R11 squared", "θₖ" is "theta k"), a true minus as a hyphen.
pub fn spoken(text: &str) -> String {
    let mut out = String::new();
    for c in text.chars() {
        let word = match c {
            'θ' => "theta",
            'φ' | 'ϕ' => "phi",
            'ψ' => "psi",
            'π' => "pi",
            '°' => " degrees",
            '√' => "square root of ",
            '²' => " squared",
            '³' => " cubed",
            'ᵀ' => " transpose",
            '′' => " prime",
            '−' => "-",
            '×' | '·' => " times ",
            '∈' => " in ",
            '≈' => " approximately ",
            '±' => " plus or minus ",
            '→' => " to ",
            '–' | '—' => " - ",
            'ₖ' => " k",
            'ₜ' => " t",
            '₀'..='₉' => {
                out.push(char::from(b'0' + (c as u32 - '₀' as u32) as u8));
                continue;
            }
            c if c.is_ascii() => {
                out.push(c);
                continue;
            }
            _ => " ",
        };
        out.push_str(word);
    }
    // One space between words, as TeX reads them back.
    out.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// `text` as a key's value that TeX reads back as the same characters: ASCII without the
/// characters TeX gives a meaning (the texts written here have none of them to lose).
pub fn alt_value(text: &str) -> String {
    let kept: String = text
        .chars()
        .map(|c| match c {
            '−' => '-',
            c if c.is_ascii_alphanumeric() || " .,;:()=+-?'/[]|<>*".contains(c) => c,
            _ => ' ',
        })
        .collect();
    // One space between words, as TeX reads them back.
    kept.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// `math` displayed, tagged as a formula whose alternate text is `words`; the tags go inside
/// the display, so that no empty line follows it.
fn display(words: &str, math: &str) -> String {
    format!("\\[ {} \\]", tagged("Formula", Some(words), math))
}

/// A matrix as displayed math, tagged as a formula read out row by row.
fn matrix_formula(m: &DMat3) -> String {
    let rows = rows_of(m)
        .map(|row| format!("({})", row.map(|v| fixed(v, 3)).join(", ")))
        .join(", ");
    let words = format!("R, row by row: {rows}");
    display(&words, &format!("R = {}", pmatrix(m)))
}

/// The find-the-angles figure in words: what a sighted student reads off it, which is the
/// target's axes (the matrix's columns, as printed), and nothing the figure does not show.
fn target_description(target: &DMat3, number: u64) -> Description {
    let [n, o, a] = [target.x_axis, target.y_axis, target.z_axis]
        .map(|c| format!("({}, {}, {})", fixed(c.x, 3), fixed(c.y, 3), fixed(c.z, 3)));
    Description {
        title: format!("Problem {number}: the target frame"),
        text: format!(
            "The target frame n, o, a drawn on the unit sphere with its grid and the base axes x, y, z. \
             n points along {n}, o along {o}, a along {a}: the columns of R."
        ),
    }
}

fn answer(out: &mut String, e: &Exercise, number: u64) {
    out.push_str("\n\\tagstructbegin{tag=Sect}\\noindent\\begin{minipage}{\\linewidth}\n");
    writeln!(out, "\\problemhead{{{number}}}{{{}}}", e.kind().title()).ok();
    let mut solution = format!("\\textbf{{Answer.}} {}", prose(&e.solution()));
    let mut heard = format!("Answer. {}", e.solution());
    if let Some(d) = e.degenerate() {
        let case = format!(
            "(A degenerate case on purpose: {}.)",
            degenerate_name(d).replace('-', " ")
        );
        write!(solution, " \\emph{{{case}}}").ok();
        write!(heard, " {case}").ok();
    }
    let spoken = alt_value(&spoken(&heard));
    writeln!(
        out,
        "{}\\par",
        tagged_as("P", &format!("actualtext={{{spoken}}}"), &solution)
    )
    .ok();
    let hints = e.hints();
    if !hints.is_empty() {
        writeln!(out, "{}", tagged("P", None, "\\textbf{Hints.}")).ok();
        out.push_str("\\tagstructbegin{tag=L}\\begin{enumerate}\\setlength{\\itemsep}{1pt}\n");
        for hint in hints {
            writeln!(
                out,
                "\\tagstructbegin{{tag=LI}}\\item {}\\tagstructend",
                said("LBody", &hint.text)
            )
            .ok();
        }
        out.push_str("\\end{enumerate}\\tagstructend\n");
    }
    out.push_str("\\end{minipage}\\par\\medskip\\tagstructend\n");
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeSet;

    #[test]
    fn prose_groups_scripts_and_sets_math() {
        assert_eq!(prose("R₂₃"), "R$_{23}$");
        assert_eq!(prose("θₖ = 45°"), "$\\theta_{k}$ = 45$^{\\circ}$");
        assert_eq!(prose("k₁², kᵀ"), "k$_{1}^{2}$, k$^{\\mathsf{T}}$");
        assert_eq!(prose("n′, −k"), "n$^{\\prime}$, $-$k");
        assert_eq!(
            prose("θ = -90°, x-axis"),
            "$\\theta$ = $-$90$^{\\circ}$, x-axis"
        );
        assert_eq!(prose("50% & #1_x"), "50\\% \\& \\#1\\_x");
        assert_eq!(prose("√(2) × π"), "$\\surd$(2) $\\times$ $\\pi$");
        assert_eq!(prose("x–z"), "x--z");
        assert_eq!(
            prose("R = Rz(φ) Ry(θ)"),
            "R = R$_{z}$($\\phi$) R$_{y}$($\\theta$)"
        );
        assert_eq!(prose("XRz(1) Rz"), "XRz(1) Rz");
        // A second subscript after a superscript gets its own atom.
        assert_eq!(prose("x₁²₃"), "x$_{1}^{2}{}_{3}$");
        assert_eq!(prose("ϕ∈ℝ"), "$\\phi\\in\\mathbb{R}$");
        assert_eq!(prose("ψ a"), "$\\psi$ a");
        assert_eq!(prose("\u{1F600}"), "\\textbf{?}");
    }

    #[test]
    fn every_character_the_exercises_write_is_known() {
        let mut seen = BTreeSet::new();
        for seed in 0..40 {
            for kinds in [
                &[][..],
                &[Kind::FindAngles],
                &[Kind::ReadMatrix],
                &[Kind::PredictQ],
            ] {
                for i in 0..24 {
                    let e = exercise(kinds, seed * 7919, i);
                    let mut texts = vec![e.prompt(), e.solution()];
                    texts.extend(e.hints().into_iter().map(|h| h.text));
                    for text in texts {
                        seen.extend(text.chars());
                    }
                }
            }
        }
        let unknown: Vec<char> = seen
            .iter()
            .copied()
            .filter(|c| piece(*c).is_none())
            .collect();
        assert!(unknown.is_empty(), "characters without LaTeX: {unknown:?}");
        assert!(
            seen.contains(&'θ') && seen.contains(&'ₖ'),
            "the sample is real"
        );
        let all: String = seen.iter().collect();
        let tex = prose(&all);
        assert!(tex.is_ascii() && !tex.contains("\\textbf{?}"), "{tex}");
    }

    #[test]
    fn every_character_the_exercises_write_can_be_said() {
        let mut unsaid = BTreeSet::new();
        for seed in 0..40 {
            for i in 0..24 {
                let e = exercise(&[], seed * 7919, i);
                let mut texts = vec![e.prompt(), e.paper_prompt(), e.solution()];
                texts.extend(e.hints().into_iter().map(|h| h.text));
                for c in texts.iter().flat_map(|t| t.chars()) {
                    let said = alt_value(&spoken(&c.to_string()));
                    if !c.is_whitespace() && said.trim().is_empty() {
                        unsaid.insert(c);
                    }
                }
            }
        }
        assert!(
            unsaid.is_empty(),
            "characters a screen reader is not told: {unsaid:?}"
        );
        assert_eq!(
            spoken("θₖ = atan2(√(R₁₁² + R₂₁²), −0.5)"),
            "theta k = atan2(square root of (R11 squared + R21 squared), -0.5)"
        );
    }

    #[test]
    fn the_problems_are_the_practice_set_in_order() {
        let sheet = Worksheet::new(&[], 42, 12, true);
        for (i, e) in sheet.problems().iter().enumerate() {
            assert_eq!(*e, exercise(&[], 42, i as u64));
        }
        let data = sheet.to_data();
        assert_eq!(data.kinds, ["find-angles", "read-matrix", "predict-q"]);
        assert_eq!(data.problems.len(), 12);
        assert!(
            data.problems
                .iter()
                .all(|p| p.answer.is_some() && p.hints.is_some())
        );
        let plain = Worksheet::new(&[Kind::PredictQ], 42, 3, false).to_data();
        assert!(
            plain
                .problems
                .iter()
                .all(|p| p.answer.is_none() && p.hints.is_none())
        );
        assert!(plain.problems.iter().all(|p| p.matrix.is_none()));
    }

    #[test]
    fn printable_ascii_is_itself() {
        for c in ' '..='~' {
            assert_eq!(ascii(c), c.to_string());
        }
    }

    #[test]
    fn counts_and_extensions_are_checked() {
        assert_eq!(parse_count(None), Ok(DEFAULT_COUNT));
        assert_eq!(parse_count(Some(" 200 ")), Ok(200));
        for bad in ["0", "201", "-3", "ten", ""] {
            let e = parse_count(Some(bad)).unwrap_err().to_string();
            assert!(e.starts_with("--count: "), "{e}");
        }
        assert_eq!(
            WorksheetFormat::from_path(Path::new("a/b.TEX")),
            Ok(WorksheetFormat::Latex)
        );
        assert_eq!(
            WorksheetFormat::from_path(Path::new("b.json")),
            Ok(WorksheetFormat::Json)
        );
        for bad in ["b.pdf", "b", "tex"] {
            let e = WorksheetFormat::from_path(Path::new(bad))
                .unwrap_err()
                .to_string();
            assert!(e.starts_with("--worksheet: "), "{e}");
        }
    }

    #[test]
    fn the_document_is_ascii_and_whole() {
        let tex = Worksheet::new(&[], 7, 9, true).to_latex();
        assert!(tex.is_ascii());
        assert!(tex.starts_with("\\DocumentMetadata") && tex.ends_with("\\end{document}\n"));
        assert_eq!(tex.matches("\\begin{tikzpicture}").count(), 3);
        assert!(tex.contains("--seed 7 --answers"));
        assert!(tex.contains("\\section*{Answer key}"));
        assert!(
            !Worksheet::new(&[], 7, 9, false)
                .to_latex()
                .contains("Answer key")
        );
    }
}
