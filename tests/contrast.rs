//! Contrast to WCAG 2.1 AA: every text the panel paints (the free mode, every lesson step,
//! every kind of practice with its hint and feedback shown) in the light theme and in
//! presenter mode's dark one, measured from egui's shapes: the text's colour against the
//! fill it is painted on (the last filled box under it, else the panel's), at least 4.5:1,
//! or 3:1 for text of 24 px and more. The least ratio of each theme is printed. (The figures'
//! labels are measured in tests/labels_clear_of_strokes.rs, against the pixels under them.)

use egui::accesskit::Role;
use egui::epaint::{RectShape, Shape, TextShape};
use egui::{Color32, Rect};
use egui_kittest::Harness;
use egui_kittest::kittest::{By, NodeT, Queryable};
use eulerlab::lesson::Lesson;
use eulerlab::practice::Kind;
use eulerlab::scene::Params;
use eulerlab::scene::palette::contrast_ratio;
use eulerlab::ui::practice::PracticeState;
use eulerlab::ui::{PanelState, panel};

/// A colour over another, in sRGB as egui blends on its plain surface.
fn over(top: Color32, under: [u8; 3]) -> [u8; 3] {
    let [r, g, b, a] = top.to_srgba_unmultiplied();
    let alpha = f32::from(a) / 255.0;
    eulerlab::scene::palette::over_srgb([r, g, b], alpha, under)
}

/// The filled boxes and texts of `shapes`, in painting order, nested shapes opened.
fn flatten<'a>(shapes: impl Iterator<Item = &'a Shape>, out: &mut Vec<&'a Shape>) {
    for shape in shapes {
        match shape {
            Shape::Vec(inner) => flatten(inner.iter(), out),
            other => out.push(other),
        }
    }
}

/// Every text run painted, with its contrast against what lies under it: (ratio, needed,
/// the text).
fn contrasts(harness: &Harness<'_, PanelState>, base: Color32) -> Vec<(f64, f64, String)> {
    let output = harness.output();
    let mut shapes = Vec::new();
    flatten(output.shapes.iter().map(|c| &c.shape), &mut shapes);
    let base = over(base, [255, 255, 255]);
    let mut fills: Vec<(Rect, [u8; 3])> = Vec::new();
    let mut out = Vec::new();
    for shape in shapes {
        match shape {
            Shape::Rect(RectShape { rect, fill, .. }) if fill.a() > 0 => {
                let under = background_at(&fills, rect.center(), base);
                fills.push((*rect, over(*fill, under)));
            }
            Shape::Text(text) => out.extend(text_contrasts(text, &fills, base)),
            _ => {}
        }
    }
    out
}

/// The colour under `point`: the last box painted there, else `base`.
fn background_at(fills: &[(Rect, [u8; 3])], point: egui::Pos2, base: [u8; 3]) -> [u8; 3] {
    fills
        .iter()
        .rev()
        .find(|(rect, _)| rect.contains(point))
        .map_or(base, |(_, color)| *color)
}

fn text_contrasts(
    text: &TextShape,
    fills: &[(Rect, [u8; 3])],
    base: [u8; 3],
) -> Vec<(f64, f64, String)> {
    let galley = &text.galley;
    let center = text.pos + galley.rect.center().to_vec2();
    let under = background_at(fills, center, base);
    let mut out = Vec::new();
    for section in &galley.job.sections {
        let range = section.byte_range.start.0..section.byte_range.end.0;
        let words = galley.job.text[range].trim();
        if words.is_empty() {
            continue;
        }
        let format = &section.format;
        let color = text
            .override_text_color
            .unwrap_or(if format.color == Color32::PLACEHOLDER {
                text.fallback_color
            } else {
                format.color
            });
        let color = color.gamma_multiply(text.opacity_factor);
        let ratio = contrast_ratio(over(color, under), under);
        let needed = if format.font_id.size >= 24.0 {
            3.0
        } else {
            4.5
        };
        out.push((ratio, needed, words.to_string()));
    }
    out
}

fn harness(state: PanelState, theme: egui::Theme) -> Harness<'static, PanelState> {
    let mut harness = Harness::builder()
        .with_theme(theme)
        .with_context_setup(move |ctx| {
            eulerlab::app::studio::set_up_style(ctx);
            ctx.set_theme(theme);
        })
        .with_size(egui::vec2(520.0, 3000.0))
        .build_ui_state(|ui, state: &mut PanelState| panel(state, ui), state);
    harness.run();
    harness
}

/// The panel's states to measure: free, every lesson step, every kind of practice (with a
/// wrong answer checked and the hint open, so that feedback and hints are painted).
fn states() -> Vec<(String, PanelState)> {
    let mut out = vec![("free panel".to_string(), PanelState::default())];
    let lesson = Lesson::built_in();
    for index in 0..lesson.len() {
        let state = PanelState::in_lesson(lesson.clone(), index, Params::default());
        out.push((format!("lesson step {}", index + 1), state));
    }
    for &kind in Kind::ALL {
        out.push((
            kind.name().to_string(),
            PanelState::practising(PracticeState::new(&[kind], 7)),
        ));
    }
    out
}

#[test]
fn every_text_of_the_panel_meets_wcag_aa_in_both_themes() {
    let mut failures = Vec::new();
    for theme in [egui::Theme::Light, egui::Theme::Dark] {
        let mut least = (f64::INFINITY, String::new());
        let mut measured = 0;
        for (place, state) in states() {
            let mut harness = harness(state, theme);
            // Open every hint and check an answer, where there are such buttons.
            for label in ["Hint", "Check"] {
                let names: Vec<String> = harness
                    .query_all(By::new().role(Role::Button))
                    .filter_map(|n| n.accesskit_node().label())
                    .filter(|name| name.contains(label))
                    .collect();
                for name in names {
                    if let Some(node) = harness.query_by_label(&name) {
                        node.click();
                    }
                    harness.run();
                }
            }
            let base = harness.ctx.global_style().visuals.panel_fill;
            for (ratio, needed, words) in contrasts(&harness, base) {
                measured += 1;
                if ratio < least.0 {
                    least = (ratio, format!("{place}: '{words}'"));
                }
                if ratio < needed {
                    failures.push(format!("{theme:?} {place}: '{words}' {ratio:.2}:1"));
                }
            }
        }
        eprintln!(
            "{theme:?}: {measured} texts, the least contrast {:.2}:1 ({})",
            least.0, least.1
        );
        assert!(measured > 200, "{theme:?}: {measured} texts");
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn controls_keep_3_to_1_against_the_panel_in_both_themes() {
    // WCAG 1.4.11: an unchecked box, an unchecked radio button and a slider's rail are
    // painted in the widgets' bg_fill; what marks them (the tick, the handle's ring) in
    // their fg_stroke; a text field is told by its outline.
    let ctx = egui::Context::default();
    eulerlab::app::studio::set_up_style(&ctx);
    for theme in [egui::Theme::Light, egui::Theme::Dark] {
        let style = ctx.style_of(theme);
        let visuals = &style.visuals;
        let rgb = |c: Color32| [c.r(), c.g(), c.b()];
        let panel = rgb(visuals.panel_fill);
        for (state, w) in [
            ("inactive", &visuals.widgets.inactive),
            ("hovered", &visuals.widgets.hovered),
            ("active", &visuals.widgets.active),
        ] {
            let ratio = contrast_ratio(rgb(w.bg_fill), panel);
            assert!(ratio >= 3.0, "{theme:?} {state}: a control at {ratio:.2}:1");
            let mark = contrast_ratio(rgb(w.fg_stroke.color), rgb(w.bg_fill));
            assert!(mark >= 3.0, "{theme:?} {state}: its mark at {mark:.2}:1");
        }
        // The splitter between the panel and the view (and the separators).
        let line = contrast_ratio(rgb(visuals.widgets.noninteractive.bg_stroke.color), panel);
        assert!(line >= 3.0, "{theme:?}: the splitter at {line:.2}:1");
        // A text field's boundary: its outline against the panel and against its own fill,
        // unfocused and (the selection's stroke) focused.
        let field = rgb(visuals.text_edit_bg_color());
        for (state, stroke) in [
            ("unfocused", visuals.widgets.inactive.bg_stroke),
            ("focused", visuals.selection.stroke),
        ] {
            assert!(stroke.width >= 1.0, "{theme:?}: a {state} field's outline");
            for (against, under) in [("panel", panel), ("field", field)] {
                let ratio = contrast_ratio(rgb(stroke.color), under);
                assert!(
                    ratio >= 3.0,
                    "{theme:?}: a {state} field's outline at {ratio:.2}:1 against the {against}"
                );
            }
        }
    }
}
