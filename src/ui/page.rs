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
        (None, Some(_)) => vec!["practice=1".to_string()],
        (None, None) => vec![super::reproduce::link_query(&state.params)],
    };
    if state.presenter.on {
        parts.push("presenter=1".into());
    }
    format!("{address}?{}", parts.join("&"))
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
}
