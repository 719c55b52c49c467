//! What the panel offers in a web page, where there are no files: the view's link (what a
//! teacher posts for a slide) and the figure in view as a download, named as `render` names
//! it in the panel's command (`figure.png`, `figure.svg`, `figure.pdf`, `figure.tex`).

use super::PanelState;
use crate::figure_format::OutputFormat;

/// The formats the page downloads, with their buttons' names.
pub const DOWNLOADS: [(OutputFormat, &str); 4] = [
    (OutputFormat::Png, "PNG"),
    (OutputFormat::Svg, "SVG"),
    (OutputFormat::Pdf, "PDF"),
    (OutputFormat::Tikz, "TikZ"),
];

/// The panel in a web page: where the page is, and the download asked for.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Page {
    /// The page's address without its query (`https://host/eulerlab/`).
    pub address: String,
    /// Set by a download button (or S, as PNG); the page takes it.
    pub download: Option<OutputFormat>,
}

/// The file a download is saved as.
pub fn download_name(format: OutputFormat) -> String {
    format!("figure.{}", format.extension())
}

/// The link that opens the page on what it shows now: the lesson's step, practice, or the
/// view's flags (`crate::link` reads them back), presenter mode kept.
pub fn link(state: &PanelState, address: &str) -> String {
    let mut parts = match (&state.lesson, &state.practice) {
        (Some(lesson), _) => vec![format!("lesson={}", lesson.index + 1)],
        // The set, so that a reload gives the same exercises.
        (None, Some(practice)) => {
            let kinds = match practice.session.kinds.as_slice() {
                [one] => one.name(),
                _ => "1",
            };
            vec![format!("practice={kinds}&seed={}", practice.session.seed)]
        }
        (None, None) => vec![super::reproduce::link_query(&state.params)],
    };
    if state.presenter.on {
        parts.push("presenter=1".into());
    }
    format!("{address}?{}", parts.join("&"))
}

/// How long the view holds still before the address bar follows it: a slider dragged or a
/// key held changes the link every frame, and the address is rewritten once, after.
pub const SETTLE_SECONDS: f64 = 0.4;

/// The address bar kept on the link of what the page shows, so that a reload, a bookmark
/// or a phone's Share gives the view in use: the link it says (and the lesson step it
/// opens), and one waiting to settle.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct AddressBar {
    pub shown: String,
    shown_step: Option<usize>,
    waiting: Option<(String, f64)>,
}

/// An address for the address bar, and whether it is a new entry of the browser's history
/// (`history.pushState`, where Back returns to the one before) or replaces the one shown.
#[derive(Clone, Debug, PartialEq)]
pub struct Address {
    pub url: String,
    pub new_entry: bool,
}

impl AddressBar {
    /// The address bar as the page opened, saying `shown`, on lesson step `step` (0-based)
    /// if it opened one.
    pub fn new(shown: String, step: Option<usize>) -> AddressBar {
        AddressBar {
            shown,
            shown_step: step,
            waiting: None,
        }
    }

    /// The page shows `link` (on lesson step `step`) at `now` (seconds): the address to write
    /// now, and when to look again if the link is still settling. A view's link is written
    /// once it has held still for `SETTLE_SECONDS`, in place of the one shown; another lesson
    /// step's at once, as a new history entry, so that Back goes to the step before.
    pub fn follow(
        &mut self,
        link: String,
        step: Option<usize>,
        now: f64,
    ) -> (Option<Address>, Option<f64>) {
        if link == self.shown {
            self.waiting = None;
            return (None, None);
        }
        let new_step = step.is_some() && step != self.shown_step;
        let held = match &self.waiting {
            Some((waiting, since)) if *waiting == link => now - since,
            _ => 0.0,
        };
        if new_step || held >= SETTLE_SECONDS {
            self.waiting = None;
            self.shown = link.clone();
            self.shown_step = step;
            return (
                Some(Address {
                    url: link,
                    new_entry: new_step,
                }),
                None,
            );
        }
        if held == 0.0 {
            self.waiting = Some((link, now));
        }
        (None, Some(SETTLE_SECONDS - held))
    }
}

/// The notes section's link, with its Copy button.
pub fn link_row(state: &mut PanelState, page: &Page, ui: &mut egui::Ui) {
    let link = link(state, &page.address);
    ui.label("The link to this view:");
    ui.label(egui::RichText::new(&link).monospace());
    if ui.button("Copy the link").clicked() {
        ui.ctx().copy_text(link);
        state.status = Some("link copied".into());
    }
}

/// The row of download buttons, at the size typed beside them.
pub fn download_row(state: &mut PanelState, ui: &mut egui::Ui) {
    ui.horizontal_wrapped(|ui| {
        ui.label("Download:");
        for (format, name) in DOWNLOADS {
            if ui.button(name).clicked()
                && let Some(page) = &mut state.page
            {
                page.download = Some(format);
            }
        }
        let label = ui.label("size");
        ui.add(egui::TextEdit::singleline(&mut state.screenshot_size).desired_width(110.0))
            .labelled_by(label.id);
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_link_opens_the_step_or_the_view_it_was_taken_from() {
        let lesson = PanelState::in_lesson(
            crate::lesson::Lesson::built_in(),
            4,
            crate::scene::Params::default(),
        );
        let mut presenting = lesson.clone();
        presenting.presenter.toggle(&mut presenting.params);
        let address = "http://127.0.0.1:8000/";
        assert_eq!(
            link(&presenting, address),
            "http://127.0.0.1:8000/?lesson=5&presenter=1"
        );
        let free = PanelState::default();
        let url = link(&free, address);
        assert!(
            url.starts_with("http://127.0.0.1:8000/?zyz=30,45,60&view="),
            "{url}"
        );
        for state in [lesson, presenting, free] {
            let query = link(&state, address);
            let opened = crate::link::state_of_query(query.split_once('?').unwrap().1, 1)
                .expect("the page's own link opens");
            assert_eq!(opened.step_index(), state.step_index(), "{query}");
            assert_eq!(opened.presenter.on, state.presenter.on, "{query}");
            assert!(
                crate::math::max_abs_difference(&opened.params.rotation, &state.params.rotation)
                    < 1e-9,
                "{query}"
            );
        }
    }

    #[test]
    fn the_address_bar_follows_a_link_once_it_has_held_still() {
        let mut bar = AddressBar::new("p?zyz=30,45,60".into(), None);
        assert_eq!(bar.follow("p?zyz=30,45,60".into(), None, 0.0), (None, None));
        // A slider dragged: a new link each frame, never written while it moves.
        for (i, theta) in (46..=50).enumerate() {
            let (write, again) = bar.follow(format!("p?zyz=30,{theta},60"), None, 0.1 * i as f64);
            assert_eq!(write, None);
            assert_eq!(again, Some(SETTLE_SECONDS));
        }
        let (write, again) = bar.follow("p?zyz=30,50,60".into(), None, 0.5);
        assert_eq!(write, None);
        assert!(again.is_some_and(|t| (t - 0.3).abs() < 1e-9), "{again:?}");
        let replaced = Address {
            url: "p?zyz=30,50,60".into(),
            new_entry: false,
        };
        assert_eq!(
            bar.follow("p?zyz=30,50,60".into(), None, 0.8),
            (Some(replaced), None)
        );
        assert_eq!(bar.shown, "p?zyz=30,50,60");
        assert_eq!(bar.follow("p?zyz=30,50,60".into(), None, 5.0), (None, None));
    }

    #[test]
    fn a_lesson_step_is_a_new_history_entry_written_at_once() {
        let mut bar = AddressBar::new("p?lesson=3".into(), Some(2));
        let next = Address {
            url: "p?lesson=4".into(),
            new_entry: true,
        };
        assert_eq!(
            bar.follow("p?lesson=4".into(), Some(3), 0.0),
            (Some(next), None)
        );
        // Presenter mode on the same step: the same entry, once it has held still.
        let (write, _) = bar.follow("p?lesson=4&presenter=1".into(), Some(3), 1.0);
        assert_eq!(write, None);
        let (write, _) = bar.follow("p?lesson=4&presenter=1".into(), Some(3), 1.5);
        assert_eq!(write.map(|a| a.new_entry), Some(false));
        // Leaving the lesson for a view replaces the entry: Back is for steps.
        let (write, _) = bar.follow("p?zyz=30,45,60".into(), None, 2.0);
        assert_eq!(write, None);
    }

    #[test]
    fn a_practice_link_keeps_its_set() {
        use crate::ui::practice::PracticeState;
        let one = PracticeState::new(&[crate::practice::Kind::ReadMatrix], 7);
        let state = PanelState::practising(one);
        assert_eq!(link(&state, "p"), "p?practice=read-matrix&seed=7");
        let opened = crate::link::state_of_query("practice=read-matrix&seed=7", 1).unwrap();
        assert_eq!(
            opened.practice.unwrap().session,
            state.practice.unwrap().session
        );
        let all = PanelState::practising(PracticeState::new(&[], 3));
        assert_eq!(link(&all, "p"), "p?practice=1&seed=3");
    }
}
