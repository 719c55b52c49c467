//! The lesson's panel in presenter mode on the screens a lecture hall has (1280×800 and
//! 1920×1080 pixels, the presenter's 1.8× scale, its 290-point panel as the window lays it
//! out): every step's controls lie inside the visible panel, or the panel shows a scroll bar
//! that says it goes on below. Which steps scroll is printed.

mod common;

use common::CONTROLS;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{By, NodeT, Queryable};
use eulerlab::lesson::Lesson;
use eulerlab::scene::Params;
use eulerlab::ui::presenter::PRESENTER_SCALE;
use eulerlab::ui::{PanelState, panel};

fn harness(step: usize, pixels: [f32; 2]) -> Harness<'static, PanelState> {
    let mut state = PanelState::in_lesson(Lesson::built_in(), step, Params::default());
    state.presenter.toggle(&mut state.params);
    let points = egui::vec2(pixels[0], pixels[1]) / PRESENTER_SCALE;
    let mut harness = Harness::builder()
        .with_theme(egui::Theme::Dark)
        .with_context_setup(eulerlab::app::studio::set_up_style)
        .with_pixels_per_point(PRESENTER_SCALE)
        .with_size(points)
        .build_ui_state(
            |ui, state: &mut PanelState| {
                egui::Panel::left("panel (presenter)")
                    .resizable(false)
                    .default_size(290.0)
                    .show(ui, |ui| panel(state, ui));
            },
            state,
        );
    harness.run();
    harness.run();
    harness
}

#[test]
fn every_lesson_step_fits_the_presenter_panel_or_shows_that_it_scrolls() {
    let steps = Lesson::built_in().len();
    for pixels in [[1280.0, 800.0], [1920.0, 1080.0]] {
        let mut scrolling = Vec::new();
        for step in 0..steps {
            let harness = harness(step, pixels);
            let visible_bottom = pixels[1] / PRESENTER_SCALE;
            let below: Vec<String> = CONTROLS
                .iter()
                .flat_map(|role| harness.query_all(By::new().role(*role)))
                .filter(|node| node.rect().max.y > visible_bottom + 0.5)
                .map(|node| format!("{:?}", node.accesskit_node().label()))
                .collect();
            let scroll_bar = harness
                .query_all(By::new().role(Role::ScrollBar))
                .next()
                .is_some();
            if !below.is_empty() {
                scrolling.push(step + 1);
                assert!(
                    scroll_bar,
                    "{pixels:?} step {}: {below:?} below the panel and no scroll bar",
                    step + 1
                );
            }
            let controls = CONTROLS
                .iter()
                .flat_map(|role| harness.query_all(By::new().role(*role)))
                .count();
            assert!(controls >= 3, "step {}: {controls} controls", step + 1);
        }
        eprintln!(
            "{}×{}: steps that scroll in presenter mode: {scrolling:?}",
            pixels[0], pixels[1]
        );
    }
}
