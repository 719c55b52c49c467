//! A phone held upright: below `UPRIGHT_WIDTH` points on a screen taller than wide, the 3D
//! view comes first, over at least half the screen, and the panel lies under it with a button
//! that hides and shows it; a wide screen keeps the panel beside the view, its splitter
//! moved by the arrow keys once Tab reaches it. Read from the
//! studio's AccessKit tree, frame by frame (an adapter needed: Mesa's software ones do).

mod common;

use common::{node_named, studio_frame};
use egui::accesskit::{Action, ActionRequest, Role, TreeId, TreeUpdate};
use eulerlab::app::studio::{HIDE_PANEL, SHOW_PANEL};

/// The view's bounds, and whether the θ slider is in the tree.
fn view_and_slider(tree: &TreeUpdate) -> (egui::accesskit::Rect, bool) {
    let (_, view) = node_named(tree, Role::Image, "3D view").expect("the view's node");
    let slider = node_named(tree, Role::Slider, "θ").is_some();
    (view.bounds().expect("the view's bounds"), slider)
}

/// The button named `name` in `tree` pressed (an AccessKit click, as a screen reader or a
/// touch gives it); the tree a frame after.
fn click(
    studio: &mut eulerlab::app::Studio,
    size: [f32; 2],
    tree: &TreeUpdate,
    name: &str,
) -> TreeUpdate {
    let (button, _) = node_named(tree, Role::Button, name).expect("the button");
    let click = egui::Event::AccessKitActionRequest(ActionRequest {
        action: Action::Click,
        target_tree: TreeId::ROOT,
        target_node: button,
        data: None,
    });
    studio_frame(studio, size, vec![click]);
    studio_frame(studio, size, Vec::new())
}

fn studio() -> eulerlab::app::Studio {
    let gpu = eulerlab::render::GpuContext::headless().expect("an adapter");
    let studio = eulerlab::app::Studio::new(
        gpu,
        wgpu::TextureFormat::Rgba8Unorm,
        eulerlab::ui::PanelState::default(),
    );
    studio.ctx.enable_accesskit();
    studio
}

#[test]
fn an_upright_phone_shows_the_view_first_and_the_panel_below_it() {
    for [w, h] in [[390.0, 844.0], [360.0, 640.0], [600.0, 800.0]] {
        let mut studio = studio();
        studio_frame(&mut studio, [w, h], Vec::new());
        let tree = studio_frame(&mut studio, [w, h], Vec::new());
        let (view, slider) = view_and_slider(&tree);
        let (width, height) = (view.x1 - view.x0, view.y1 - view.y0);
        assert!(
            width >= f64::from(w) - 1.0,
            "{w}×{h}: the view {width} wide"
        );
        assert!(
            height >= 0.5 * f64::from(h),
            "{w}×{h}: the view {height} high"
        );
        assert!(view.y0 < 1.0, "{w}×{h}: the view on top, from {}", view.y0);
        assert!(slider, "{w}×{h}: the panel is there, under the view");
        let (_, slider) = node_named(&tree, Role::Slider, "θ").unwrap();
        let below = slider.bounds().unwrap();
        assert!(below.y0 >= view.y1, "{w}×{h}: the panel under the view");

        // Its button hides the panel: the view takes the screen but the button's bar.
        let tree = click(&mut studio, [w, h], &tree, HIDE_PANEL);
        let (view, slider) = view_and_slider(&tree);
        assert!(!slider, "{w}×{h}: hidden");
        assert!(view.y1 - view.y0 >= 0.9 * f64::from(h), "{w}×{h}: {view:?}");
        let tree = click(&mut studio, [w, h], &tree, SHOW_PANEL);
        assert!(view_and_slider(&tree).1, "{w}×{h}: shown again");
    }
}

#[test]
fn a_wide_screen_keeps_the_panel_beside_the_view() {
    for [w, h] in [[1280.0, 800.0], [844.0, 390.0]] {
        let mut studio = studio();
        studio_frame(&mut studio, [w, h], Vec::new());
        let tree = studio_frame(&mut studio, [w, h], Vec::new());
        let (view, slider) = view_and_slider(&tree);
        assert!(slider && view.x0 > 150.0, "{w}×{h}: {view:?}");
        assert!(node_named(&tree, Role::Button, HIDE_PANEL).is_none());
    }
}

/// A key pressed, as the window passes it on.
fn key(key: egui::Key) -> Vec<egui::Event> {
    vec![egui::Event::Key {
        key,
        physical_key: None,
        pressed: true,
        repeat: false,
        modifiers: egui::Modifiers::NONE,
    }]
}

#[test]
fn the_arrows_move_the_panels_splitter_once_tab_reaches_it() {
    let size = [1280.0, 800.0];
    let mut studio = studio();
    let mut tree = studio_frame(&mut studio, size, Vec::new());
    let is_splitter = |tree: &TreeUpdate| {
        tree.nodes
            .iter()
            .any(|(id, n)| tree.focus == *id && n.role() == Role::Splitter)
    };
    for _ in 0..200 {
        if is_splitter(&tree) {
            break;
        }
        studio_frame(&mut studio, size, key(egui::Key::Tab));
        tree = studio_frame(&mut studio, size, Vec::new());
    }
    assert!(is_splitter(&tree), "Tab reaches the splitter");
    let width = |tree: &TreeUpdate| {
        let (_, view) = node_named(tree, Role::Image, "3D view").unwrap();
        view.bounds().unwrap().x0
    };
    let before = width(&tree);
    for _ in 0..3 {
        studio_frame(&mut studio, size, key(egui::Key::ArrowRight));
    }
    let tree = studio_frame(&mut studio, size, Vec::new());
    assert!(width(&tree) > before + 20.0, "{before} → {}", width(&tree));
    assert!(is_splitter(&tree), "the focus stays on it");
    studio_frame(&mut studio, size, key(egui::Key::ArrowLeft));
    let narrower = studio_frame(&mut studio, size, Vec::new());
    assert!(width(&narrower) < width(&tree), "Left narrows it");
}
