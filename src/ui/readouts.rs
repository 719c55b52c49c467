//! The live readouts (R with its columns n, o, a coloured as in the view, Q, the other
//! representations) and the lecture's steps with their numbers, saying where a formula
//! breaks (θ = 0, θ = 180°, gimbal lock) and what holds instead.

use super::structure;
use crate::math::euler::EulerAngles;
use crate::math::lecture::RecoveryCase;
use crate::math::{Readout, Sequence, rows_of};
use crate::scene::palette;
use crate::shown::{AngleUnit, fixed, residual, true_minus};
use egui::accesskit::Role;
use egui::{Color32, RichText};

/// A palette hue as text on the panel: in the tone the figures' labels take on the panel's
/// background, so that it keeps WCAG AA's contrast (the raw green and blue do not on white).
fn color(ui: &egui::Ui, hex: u32) -> Color32 {
    let theme = if ui.visuals().dark_mode {
        palette::Theme::dark()
    } else {
        palette::Theme::light(false)
    };
    let [r, g, b, a] = palette::srgb8(theme.text_tone(theme.hue(hex)));
    Color32::from_rgba_unmultiplied(r, g, b, a)
}

fn angle(unit: AngleUnit, radians: f64) -> String {
    let decimals = match unit {
        AngleUnit::Degrees => 2,
        AngleUnit::Radians => 4,
    };
    unit.show_near_singular(radians, decimals)
}

fn vector(v: glam::DVec3) -> String {
    let [x, y, z] = v.to_array().map(|c| fixed(c, 4));
    format!("({x}, {y}, {z})")
}

/// A readout line: monospace, negative numbers with a true minus sign, breakable only
/// between its parts (`whole_parts`).
fn mono(text: impl Into<String>) -> RichText {
    RichText::new(whole_parts(&true_minus(&text.into()))).monospace()
}

/// `text` with every space made non-breaking but those after a ",", ":" or ";" outside a
/// function's parentheses, and those after a closing parenthesis outside any before an "=": a narrow
/// panel breaks "q = (w 0.6533, x 0.0990, …)" after a part and "φ = atan2(R₂₁, R₁₁) =
/// atan2(0.000, 0.866)" before an "=", never inside "w 0.6533", "max |T − Rz(ψ)|",
/// "Rot(Q, ψ)" or "atan2(R₂₁, R₁₁)".
pub fn whole_parts(text: &str) -> String {
    let mut previous = ' ';
    // For each open parenthesis, whether it opens a function's arguments (a name before it).
    let mut open: Vec<bool> = Vec::new();
    // The letters and digits of the word just before ("C" and "tr" are symbols, not words).
    let mut word = 0;
    let chars: Vec<char> = text.chars().collect();
    chars
        .iter()
        .enumerate()
        .map(|(i, &c)| {
            let in_call = open.last() == Some(&true);
            let after_part = matches!(previous, ',' | ':' | ';') && !in_call;
            // After a call only before an "=": a product such as C Rz(θₖ) Cᵀ stays whole.
            let after_call = previous == ')' && open.is_empty() && chars.get(i + 1) == Some(&'=');
            // Between two words of prose ("significant digits"), as text breaks.
            let between_words = word >= 3
                && open.is_empty()
                && chars.get(i + 1).is_some_and(|next| next.is_alphabetic());
            word = if c.is_alphanumeric() { word + 1 } else { 0 };
            let breakable = c != ' ' || after_part || after_call || between_words;
            match c {
                '(' => open.push(previous.is_alphanumeric()),
                ')' => {
                    open.pop();
                }
                _ => {}
            }
            previous = c;
            if breakable { c } else { '\u{a0}' }
        })
        .collect()
}

/// What a matrix's columns are: that decides their colours and their headers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Columns {
    /// A rotation's columns, the frame's axes: in x, y, z's colours, headed by their names.
    Frame([&'static str; 3]),
    /// Any other matrix's: plain, without headers.
    Plain,
}

impl Columns {
    /// R's columns, the rotated frame n, o, a.
    pub const NOA: Columns = Columns::Frame(["n", "o", "a"]);
}

/// A 3×3 matrix to four decimals, aligned in columns: a table named `name` to a screen
/// reader, its columns headed by the frame's axes where they are those.
pub fn matrix_grid(ui: &mut egui::Ui, name: &str, m: &glam::DMat3, columns: Columns) {
    let colours = [palette::X, palette::Y, palette::Z].map(|hex| color(ui, hex));
    let cell = |text: String, c: Color32| match columns {
        Columns::Frame(_) => mono(format!("{text:>8}")).color(c),
        Columns::Plain => mono(format!("{text:>8}")),
    };
    structure::table(ui, name, |ui| {
        if let Columns::Frame(names) = columns {
            let headers = names
                .iter()
                .zip(colours)
                .map(|(name, c)| cell(name.to_string(), c));
            structure::row(ui, Role::ColumnHeader, headers);
        }
        for values in rows_of(m) {
            let cells = values
                .iter()
                .zip(colours)
                .map(|(v, c)| cell(fixed(*v, 4), c));
            structure::row(ui, Role::Cell, cells);
        }
    });
}

/// The gimbal-lock notice of a decomposition, with the family of equivalent triples.
fn lock_notice(ui: &mut egui::Ui, e: &EulerAngles, unit: AngleUnit, names: [&str; 3]) {
    let Some(lock) = e.gimbal_lock else {
        return;
    };
    ui.colored_label(
        ui.visuals().warn_fg_color,
        true_minus(&format!(
            "Gimbal lock at {} = {}: only {} = {} is fixed; {} = 0 is chosen. The same matrix:",
            names[1],
            angle(unit, e.angles[1]),
            lock.combination.between(names[0], names[2]),
            angle(unit, lock.value),
            names[2],
        )),
    );
    for t in [30f64, 60.0, 120.0].map(f64::to_radians) {
        let [a, b, c] = lock.family(e.angles[1], t);
        ui.label(mono(format!(
            "  ({}, {}, {})",
            angle(unit, a),
            angle(unit, b),
            angle(unit, c)
        )));
    }
}

/// Which of the ZYX angles is yaw, pitch and roll here, and that books differ.
pub const YAW_PITCH_ROLL: &str = "In R = Rz(φ) Ry(θ) Rx(ψ): yaw φ about z, pitch θ about the new y, roll ψ about the newest x. Books differ: some name the yaw ψ and the roll φ, and aerospace books put z down.";

/// Near (not at) a lock: how far, and how much faster than R the outer angles move there.
fn near_lock_notice(ui: &mut egui::Ui, readout: &Readout, sequence: Sequence, unit: AngleUnit) {
    let Some(near) = readout.near_lock(sequence) else {
        return;
    };
    ui.colored_label(
        ui.visuals().warn_fg_color,
        true_minus(&format!(
            "Near gimbal lock: θ is {} from {}. A small turn of R can move φ and ψ {:.0} times as far; only {} moves slowly.",
            angle(unit, near.distance),
            angle(unit, near.lock),
            near.gain,
            near.steady.between("φ", "ψ"),
        )),
    );
}

/// R, Q and the other representations.
pub fn readouts(ui: &mut egui::Ui, readout: &Readout, unit: AngleUnit) {
    let r = readout.rotation;
    // Its columns, the frame n, o, a, are the table's headers.
    ui.label(mono("R ="));
    matrix_grid(ui, "R", &r, Columns::NOA);
    ui.label(mono(format!(
        "Q = R N = {}",
        vector(readout.north_pole_image)
    )));
    for (sequence, e) in [(Sequence::ZYZ, &readout.zyz), (Sequence::ZYX, &readout.zyx)] {
        let [a, b, c] = e.angles.map(|x| angle(unit, x));
        if sequence == Sequence::ZYZ {
            ui.label(mono(format!("ZYZ: φ = {a}, θ = {b}, ψ = {c}")));
        } else {
            let names = ui.label(mono(format!(
                "ZYX: yaw φ = {a}, pitch θ = {b}, roll ψ = {c}"
            )));
            structure::explained(ui, names, YAW_PITCH_ROLL);
        }
        lock_notice(ui, e, unit, ["φ", "θ", "ψ"]);
        near_lock_notice(ui, readout, sequence, unit);
    }
    let aa = &readout.axis_angle;
    if aa.axis_defined {
        ui.label(mono(format!(
            "k = {}, θₖ = {}",
            vector(aa.axis),
            angle(unit, aa.angle)
        )));
    } else {
        ui.label(mono("θₖ = 0: R = I, no axis"));
    }
    let [x, y, z, w] = readout.quaternion.to_array().map(|c| fixed(c, 4));
    ui.label(mono(format!("q = (w {w}, x {x}, y {y}, z {z})")));
}

/// The isotropy step (ZYZ) with numbers: what is left of R after its first two turns keeps N.
pub fn isotropy_step(ui: &mut egui::Ui, readout: &Readout, unit: AngleUnit) {
    ui.label(RichText::new("The isotropy step (ZYZ)").strong());
    let iso = readout.isotropy;
    ui.label(mono(format!(
        "T = Ry(θ)ᵀ Rz(φ)ᵀ R with φ = {}, θ = {}:",
        angle(unit, iso.phi),
        angle(unit, iso.theta)
    )));
    matrix_grid(ui, "T", &iso.t, Columns::Plain);
    ui.label(mono(format!(
        "T N = N, so T = Rz(ψ): ψ = {}, max |T − Rz(ψ)| = {}",
        angle(unit, iso.psi),
        residual(iso.residual)
    )));
    if readout.zyz.gimbal_lock.is_some() {
        ui.colored_label(
            ui.visuals().warn_fg_color,
            "Here Q = ±N: Rz(φ) and Rz(ψ) turn about the same axis, so φ is not determined by Q; the T step takes φ as chosen above.",
        );
    }
}

/// Euler's theorem with numbers: θₖ and k recovered from X as the lecture does, X's entries
/// written X₁₁ … X₃₃ (the lecture's barred n̄, ō, ā; unbarred, n, o, a are C's columns), and
/// X = C Rz(θₖ) Cᵀ.
pub fn euler_theorem_steps(ui: &mut egui::Ui, readout: &Readout, unit: AngleUnit) {
    let rec = readout.recovery;
    ui.label(RichText::new("Euler's theorem: θₖ and k from X").strong());
    ui.label("X is the lecture's name for R in Euler's theorem: the same matrix.");
    ui.label(mono(format!("tr X = X₁₁ + X₂₂ + X₃₃ = {:.6}", rec.trace)));
    ui.label(mono(format!(
        "cos θₖ = (tr X − 1)/2 = {:.6}",
        rec.cos_theta
    )));
    // Two decimals would hide the point near 0° and 180°: the two are shown to ten
    // significant digits, with how far acos is off.
    let precise = |radians: f64| format!("{:.10}{}", unit.from_radians(radians), unit.symbol());
    ui.label(mono(format!(
        "θₖ = {} by atan2, {} by acos: {}",
        precise(rec.theta),
        precise(rec.theta_acos),
        acos_off(unit.from_radians((rec.theta_acos - rec.theta).abs()), unit)
    )));
    ui.label(mono(format!(
        "k sin θₖ = ((X₃₂ − X₂₃)/2, (X₁₃ − X₃₁)/2, (X₂₁ − X₁₂)/2) = {}",
        vector(rec.k_sin_theta)
    )));
    match rec.case {
        RecoveryCase::Zero => {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                "θₖ = 0: X = I and k sin θₖ = 0 — every axis works, k is undefined.",
            );
        }
        RecoveryCase::General if rec.theta > std::f64::consts::FRAC_PI_2 => {
            ui.label(mono(format!(
                "Above 90° the differences lose accuracy like ε / sin θₖ (sin θₖ = {:.6}): k comes from the symmetric part, (X + Xᵀ)/2 − cos θₖ I = (1 − cos θₖ) k kᵀ, its sign from k sin θₖ",
                rec.sin_theta
            )));
            ui.label(mono(format!("k = {}", vector(rec.k.unwrap_or_default()))));
        }
        RecoveryCase::General => {
            ui.label(mono(format!(
                "k = (k sin θₖ) / sin θₖ, sin θₖ = {:.6}",
                rec.sin_theta
            )));
            ui.label(mono(format!("k = {}", vector(rec.k.unwrap_or_default()))));
        }
        RecoveryCase::HalfTurn => {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                "θₖ = 180°: sin θₖ = 0, the off-diagonal formulas read 0 = 0. The symmetric part gives k kᵀ = (X + I)/2, k up to sign (shown: first non-zero component positive).",
            );
            if let Some(kkt) = rec.outer_product {
                matrix_grid(ui, "k kᵀ", &kkt, Columns::Plain);
            }
            ui.label(mono(format!("k = {}", vector(rec.k.unwrap_or_default()))));
        }
    }
    ui.label(mono("C has k as its third column; X = C Rz(θₖ) Cᵀ:"));
    matrix_grid(ui, "C", &rec.c, Columns::Plain);
    ui.label(mono(format!(
        "max |C Rz(θₖ) Cᵀ − X| = {}",
        residual(rec.c_residual)
    )));
}

/// How far acos is off atan2, in `unit`: "the same" where not at all.
fn acos_off(off: f64, unit: AngleUnit) -> String {
    if off == 0.0 {
        "the same".into()
    } else {
        format!("acos is off by {}{}", residual(off), unit.symbol())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn readout_lines_break_only_between_their_parts() {
        let nb = '\u{a0}';
        assert_eq!(
            whole_parts("q = (w 0.65, x 0.10)"),
            format!("q{nb}={nb}(w{nb}0.65, x{nb}0.10)")
        );
        assert_eq!(
            whole_parts("ψ = 60.00°, max |T − R| = 1e−16"),
            format!("ψ{nb}={nb}60.00°, max{nb}|T{nb}−{nb}R|{nb}={nb}1e−16")
        );
        // A function's arguments stay together; a tuple's parts may part.
        assert_eq!(
            whole_parts("Rot(Q, ψ) A, atan2(R₂₁, R₁₁) = (1, 2)"),
            format!("Rot(Q,{nb}ψ){nb}A, atan2(R₂₁,{nb}R₁₁) ={nb}(1, 2)")
        );
        // A product of calls is one part.
        assert_eq!(
            whole_parts("C Rz(θₖ) Cᵀ − X"),
            format!("C{nb}Rz(θₖ){nb}Cᵀ{nb}−{nb}X")
        );
        // Prose breaks between its words, never inside one.
        assert_eq!(
            whole_parts("acos and atan2 agree to 10 significant digits"),
            format!("acos and atan2 agree to{nb}10{nb}significant digits")
        );
    }
}
