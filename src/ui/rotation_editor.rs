//! The rotation input of the panel, one mode at a time: ZYZ or ZYX angles, any of the 24
//! conventions, an axis and angle, or a typed matrix (validated as `convert` validates it,
//! the message shown beside the field). Switching modes keeps the rotation.

use crate::input::rotation::{AngleUnit, RotationText};
use crate::math::{AxisAngle, Sequence, rows_of};
use crate::scene::{Construction, Params};
use glam::DVec3;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputMode {
    Zyz,
    Zyx,
    Sequence,
    AxisAngle,
    Matrix,
}

impl InputMode {
    pub const ALL: [InputMode; 5] = [
        InputMode::Zyz,
        InputMode::Zyx,
        InputMode::Sequence,
        InputMode::AxisAngle,
        InputMode::Matrix,
    ];

    pub fn title(self) -> &'static str {
        match self {
            InputMode::Zyz => "ZYZ Euler angles",
            InputMode::Zyx => "ZYX Tait–Bryan angles",
            InputMode::Sequence => "Any of the 24 conventions",
            InputMode::AxisAngle => "Axis and angle",
            InputMode::Matrix => "Matrix",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct RotationEditor {
    pub mode: InputMode,
    pub unit: AngleUnit,
    /// The convention of the `Sequence` mode.
    pub sequence: Sequence,
    /// The three angles (radians) of the mode's convention.
    pub angles: [f64; 3],
    pub axis: [f64; 3],
    /// Radians.
    pub axis_angle: f64,
    pub matrix_text: String,
    /// What is wrong with (or was repaired in) the typed input, shown beside it.
    pub message: Option<String>,
    /// The angle the arrow keys nudge (0, 1, 2).
    pub selected: usize,
}

fn slider_rail_id(index: usize) -> egui::Id {
    egui::Id::unique(("angle slider rail", index))
}

/// Where angle `index`'s slider rail (0 to 2: φ, θ, ψ) was last drawn, in points: the web
/// page tells its browser tests, which drag it as a student would.
pub fn slider_rail(ctx: &egui::Context, index: usize) -> Option<egui::Rect> {
    ctx.data(|d| d.get_temp(slider_rail_id(index)))
}

/// A matrix as the panel writes it: rows split by ';', four decimals.
pub fn matrix_text(rows: [[f64; 3]; 3]) -> String {
    rows.iter()
        .map(|r| format!("{:.4} {:.4} {:.4}", r[0] + 0.0, r[1] + 0.0, r[2] + 0.0))
        .collect::<Vec<_>>()
        .join(";\n")
}

impl RotationEditor {
    pub fn new(params: &Params, unit: AngleUnit) -> RotationEditor {
        let mut editor = RotationEditor {
            mode: match params.construction {
                Construction::Zyx => InputMode::Zyx,
                Construction::Zyz => InputMode::Zyz,
            },
            unit,
            sequence: "ZXZ".parse().expect("a known sequence"),
            angles: [0.0; 3],
            axis: [0.0, 0.0, 1.0],
            axis_angle: 0.0,
            matrix_text: String::new(),
            message: None,
            selected: 1,
        };
        editor.sync_from(params);
        editor
    }

    /// The convention the angle sliders set, if the mode has one.
    pub fn sequence_of_mode(&self) -> Option<Sequence> {
        match self.mode {
            InputMode::Zyz => Some(Sequence::ZYZ),
            InputMode::Zyx => Some(Sequence::ZYX),
            InputMode::Sequence => Some(self.sequence),
            InputMode::AxisAngle | InputMode::Matrix => None,
        }
    }

    /// Fills every field from the rotation (typed ZYZ/ZYX angles kept as typed).
    pub fn sync_from(&mut self, params: &Params) {
        let r = params.rotation;
        self.angles = match self.sequence_of_mode() {
            Some(s) if s == params.construction.sequence() => params.angles,
            Some(s) => s.decompose(&r).angles,
            None => self.angles,
        };
        let aa = AxisAngle::from_matrix(&r);
        self.axis = aa.axis.to_array();
        self.axis_angle = aa.angle;
        self.matrix_text = matrix_text(rows_of(&r));
        self.message = None;
    }

    /// Opens on the input the rotation was given in (an axis and angle, a matrix, another
    /// Euler sequence), so that the panel shows what the command line or the link named.
    pub fn open_on(&mut self, given: &crate::input::rotation::RotationText, params: &mut Params) {
        use crate::input::rotation::RotationText;
        let mode = match given {
            RotationText::AxisAngle(_) => InputMode::AxisAngle,
            RotationText::Matrix(_) => InputMode::Matrix,
            RotationText::Euler(spec) => {
                let name = spec.split_once(':').map_or(spec.as_str(), |(name, _)| name);
                match name.trim().parse::<Sequence>() {
                    Ok(s) if s == Sequence::ZYZ => InputMode::Zyz,
                    Ok(s) if s == Sequence::ZYX => InputMode::Zyx,
                    Ok(s) => {
                        self.sequence = s;
                        InputMode::Sequence
                    }
                    Err(_) => return,
                }
            }
            // The ZYZ and ZYX flags already set the construction; a quaternion has no input
            // of its own, and shows as the ZYZ angles.
            RotationText::Zyz(_) | RotationText::Zyx(_) | RotationText::Quaternion(_) => return,
        };
        self.set_mode(mode, params);
    }

    /// Changes the mode, keeping the rotation.
    pub fn set_mode(&mut self, mode: InputMode, params: &mut Params) {
        self.mode = mode;
        let construction = match mode {
            InputMode::Zyx => Construction::Zyx,
            InputMode::Zyz => Construction::Zyz,
            _ => params.construction,
        };
        if construction != params.construction {
            *params = params.with_construction(construction);
        }
        self.sync_from(params);
    }

    /// The rotation from the angle fields.
    fn apply_angles(&mut self, params: &mut Params) {
        let Some(sequence) = self.sequence_of_mode() else {
            return;
        };
        *params = match self.mode {
            InputMode::Zyz => {
                Params::from_angles(Construction::Zyz, self.angles).keeping_view_of(params)
            }
            InputMode::Zyx => {
                Params::from_angles(Construction::Zyx, self.angles).keeping_view_of(params)
            }
            _ => params.with_matrix(sequence.compose(self.angles)),
        };
        self.message = None;
    }

    /// Turns the selected angle by `delta` radians (the arrow keys).
    pub fn nudge(&mut self, delta: f64, params: &mut Params) {
        if self.sequence_of_mode().is_some() {
            let (lo, hi) = self.ranges()[self.selected];
            let a = self.angles[self.selected] + delta;
            self.angles[self.selected] = if self.selected == 1 {
                a.clamp(lo, hi)
            } else {
                a.rem_euclid(std::f64::consts::TAU)
            };
            self.apply_angles(params);
        } else if self.mode == InputMode::AxisAngle {
            self.axis_angle = (self.axis_angle + delta).clamp(0.0, std::f64::consts::PI);
            self.apply_axis_angle(params);
        }
    }

    fn ranges(&self) -> [(f64, f64); 3] {
        let middle = self
            .sequence_of_mode()
            .map_or((0.0, std::f64::consts::PI), |s| s.middle_range());
        let full = (0.0, std::f64::consts::TAU);
        [full, middle, full]
    }

    fn apply_axis_angle(&mut self, params: &mut Params) {
        match AxisAngle::new(DVec3::from_array(self.axis), self.axis_angle) {
            Some(aa) => {
                *params = params.with_matrix(aa.matrix());
                self.message = None;
            }
            None => {
                self.message = Some(
                    "the axis is zero or not a number: give a direction such as 0, 0, 1".into(),
                )
            }
        }
    }

    fn apply_matrix(&mut self, params: &mut Params) {
        // Parsed and validated as every typed rotation is (the command line's, a scene
        // file's), named R as the panel shows it.
        match RotationText::Matrix(self.matrix_text.clone()).resolve(self.unit, Some("R")) {
            Ok(resolved) => {
                *params = params.with_matrix(resolved.matrix);
                self.message = resolved.warnings.into_iter().next();
            }
            Err(e) => self.message = Some(e.to_string()),
        }
    }

    /// The editor's widgets; changes go straight into `params`.
    pub fn ui(&mut self, ui: &mut egui::Ui, params: &mut Params) {
        let mut mode = self.mode;
        let combo = egui::ComboBox::from_label("input")
            .selected_text(mode.title())
            .show_ui(ui, |ui| {
                for m in InputMode::ALL {
                    ui.selectable_value(&mut mode, m, m.title());
                }
            });
        super::structure::say_choice(ui, &combo.response, mode.title());
        if mode != self.mode {
            self.set_mode(mode, params);
        }
        ui.horizontal(|ui| {
            ui.radio_value(&mut self.unit, AngleUnit::Degrees, "degrees");
            ui.radio_value(&mut self.unit, AngleUnit::Radians, "radians");
        });
        match self.mode {
            InputMode::Zyz | InputMode::Zyx | InputMode::Sequence => self.angle_sliders(ui, params),
            InputMode::AxisAngle => self.axis_angle_fields(ui, params),
            InputMode::Matrix => self.matrix_field(ui, params),
        }
        if let Some(message) = &self.message {
            ui.colored_label(ui.visuals().warn_fg_color, message);
        }
    }

    fn angle_slider(&mut self, ui: &mut egui::Ui, index: usize, label: &str) -> bool {
        let unit = self.unit;
        let (lo, hi) = self.ranges()[index];
        // To a nanodegree: a typed −6 comes back from radians as −6.000000000000001, and a
        // value that differs from the one its field was typing makes egui throw the typed
        // text away ("−6" then "0" gave −6.00°0, not −60). Only a change is written back.
        let mut value = (unit.from_radians(self.angles[index]) * 1e9).round() / 1e9;
        let shown = move |v: f64| {
            crate::shown::true_minus(&match unit {
                AngleUnit::Degrees => format!("{v:.2}°"),
                AngleUnit::Radians => format!("{v:.4}"),
            })
        };
        let range = unit.from_radians(lo)..=unit.from_radians(hi);
        let (response, moved) = super::touch::slider(ui, &mut value, |v| {
            egui::Slider::new(v, range)
                .text(label)
                // Shown rounded, kept exact: rounding the value itself would move the
                // rotation. A true minus sign shown, and read back as typed either way.
                .custom_formatter(move |v, _| shown(v))
                .custom_parser(|text| {
                    text.trim()
                        .trim_end_matches('°')
                        .trim()
                        .replace('−', "-")
                        .parse()
                        .ok()
                })
        });
        // Return in the number field ends the typing there, and egui lets the focus go with
        // it: the next Tab would start again from the panel's top. The field keeps it.
        if response.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
            response.request_focus();
        }
        // Said with its unit: "30.00°", "0.5236 rad".
        let decimals = match unit {
            AngleUnit::Degrees => 2,
            AngleUnit::Radians => 4,
        };
        let said = crate::shown::true_minus(&unit.show(unit.to_radians(value), decimals));
        super::view_words::say_value(ui, &response, said);
        let rail = egui::Rect::from_min_size(
            response.rect.min,
            egui::vec2(ui.spacing().slider_width, response.rect.height()),
        );
        ui.ctx()
            .data_mut(|d| d.insert_temp(slider_rail_id(index), rail));
        if response.has_focus() || response.dragged() {
            self.selected = index;
        }
        if moved && value.is_finite() {
            self.angles[index] = unit.to_radians(value);
            return true;
        }
        false
    }

    fn angle_sliders(&mut self, ui: &mut egui::Ui, params: &mut Params) {
        let names = match self.mode {
            InputMode::Sequence => {
                let mut sequence = self.sequence;
                let combo = egui::ComboBox::from_label("sequence")
                    .selected_text(sequence.name())
                    .show_ui(ui, |ui| {
                        for s in Sequence::all() {
                            ui.selectable_value(&mut sequence, s, s.name());
                        }
                    });
                super::structure::say_choice(ui, &combo.response, &sequence.name());
                if sequence != self.sequence {
                    self.sequence = sequence;
                    self.sync_from(params);
                }
                let s = self.sequence;
                ui.label(match s.frame {
                    crate::math::Frame::Intrinsic => format!(
                        "R = R{}(a) R{}(b) R{}(c), about the moving axes",
                        s.axes[0].letter(),
                        s.axes[1].letter(),
                        s.axes[2].letter()
                    ),
                    crate::math::Frame::Extrinsic => format!(
                        "R = R{}(c) R{}(b) R{}(a), about the fixed axes",
                        s.axes[2].letter(),
                        s.axes[1].letter(),
                        s.axes[0].letter()
                    ),
                });
                ["a", "b", "c"]
            }
            InputMode::Zyx => {
                let names =
                    ui.label("R = Rz(φ) Ry(θ) Rx(ψ): yaw φ, pitch θ, roll ψ, θ in [−90°, 90°]");
                super::structure::explained(ui, names, super::readouts::YAW_PITCH_ROLL);
                ui.label(
                    "The lecture gives θ in [0°, 180°]; that misses every rotation with R₃₁ > 0, such as Ry(−30°) (ERRATA 3).",
                );
                ["φ", "θ", "ψ"]
            }
            _ => {
                ui.label("R = Rz(φ) Ry(θ) Rz(ψ)");
                ["φ", "θ", "ψ"]
            }
        };
        let mut changed = false;
        for (index, name) in names.iter().enumerate() {
            changed |= self.angle_slider(ui, index, name);
        }
        ui.weak(if super::touch::is_touch_screen(ui.ctx()) {
            "A finger along a slider moves its angle; a swipe up or down scrolls the panel"
                .to_string()
        } else {
            format!(
                "Left / Right nudge {} by 1°; Up / Down choose the angle",
                names[self.selected]
            )
        });
        if changed {
            self.apply_angles(params);
        }
    }

    fn axis_angle_fields(&mut self, ui: &mut egui::Ui, params: &mut Params) {
        let mut changed = false;
        ui.horizontal(|ui| {
            ui.label("k =");
            for (c, name) in self.axis.iter_mut().zip(["kx", "ky", "kz"]) {
                changed |= ui
                    .add(
                        egui::DragValue::new(c)
                            .speed(0.01)
                            .prefix(format!("{name} ")),
                    )
                    .changed();
            }
        });
        let unit = self.unit;
        let mut value = unit.from_radians(self.axis_angle);
        let max = unit.from_radians(std::f64::consts::PI);
        if super::touch::slider(ui, &mut value, |v| {
            egui::Slider::new(v, 0.0..=max).text("θₖ about k")
        })
        .1
        {
            self.axis_angle = unit.to_radians(value);
            changed = true;
        }
        if changed {
            self.apply_axis_angle(params);
        }
    }

    fn matrix_field(&mut self, ui: &mut egui::Ui, params: &mut Params) {
        let label = ui.label("R, rows split by ';' (four decimals are enough):");
        let response = ui.add(
            egui::TextEdit::multiline(&mut self.matrix_text)
                .font(egui::TextStyle::Monospace)
                .desired_rows(3)
                .desired_width(f32::INFINITY),
        );
        let response = response.labelled_by(label.id);
        if response.changed() {
            self.apply_matrix(params);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::max_abs_difference;

    #[test]
    fn switching_modes_keeps_the_rotation() {
        let mut params = Params::default();
        let before = params.rotation;
        let mut editor = RotationEditor::new(&params, AngleUnit::Degrees);
        for mode in [
            InputMode::Zyx,
            InputMode::Sequence,
            InputMode::AxisAngle,
            InputMode::Matrix,
            InputMode::Zyz,
        ] {
            editor.set_mode(mode, &mut params);
            assert!(
                max_abs_difference(&params.rotation, &before) < 1e-12,
                "{mode:?}"
            );
        }
        for (got, want) in params.angles.iter().zip([30f64, 45.0, 60.0]) {
            assert!((got.to_degrees() - want).abs() < 1e-9);
        }
    }

    #[test]
    fn a_bad_matrix_keeps_the_rotation_and_says_why() {
        let mut params = Params::default();
        let before = params.rotation;
        let mut editor = RotationEditor::new(&params, AngleUnit::Degrees);
        editor.set_mode(InputMode::Matrix, &mut params);
        editor.matrix_text = "1 0 0; 0 1 0; 0 0 -1".into();
        editor.apply_matrix(&mut params);
        assert!(editor.message.as_deref().unwrap().contains("reflection"));
        assert_eq!(params.rotation, before);
        editor.matrix_text = "1 0 0; 0 1".into();
        editor.apply_matrix(&mut params);
        assert!(editor.message.as_deref().unwrap().contains("3 rows"));
        editor.matrix_text = matrix_text(rows_of(&before));
        editor.apply_matrix(&mut params);
        assert!(
            editor
                .message
                .as_deref()
                .unwrap()
                .contains("nearest rotation")
        );
    }

    #[test]
    fn nudging_turns_the_selected_angle() {
        let mut params = Params::default();
        let mut editor = RotationEditor::new(&params, AngleUnit::Degrees);
        editor.selected = 1;
        editor.nudge(1f64.to_radians(), &mut params);
        assert!((params.angles[1].to_degrees() - 46.0).abs() < 1e-9);
        editor.selected = 0;
        editor.nudge(-31f64.to_radians(), &mut params);
        assert!((params.angles[0].to_degrees() - 359.0).abs() < 1e-9);
    }
}
