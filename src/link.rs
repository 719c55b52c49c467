//! The web page's link: a query string (`?zyz=30,45,60&view=25,20&lesson=3&presenter=1`) read
//! as the command line's flags, under the names `render` and `view` take, so that a link
//! opens what `eulerlab view …` (or `lesson`, `practice`) would open. The page's own link
//! for the view in use is `ui::reproduce::link_query`.

use crate::cli::{Cli, Command, apply_window_flags, lesson_state, practice_set, view_args_state};
use crate::ui::PanelState;
use clap::{CommandFactory, Parser};

/// Bytes a query value keeps as they are; every other byte is written `%XX`.
fn kept(byte: u8) -> bool {
    byte.is_ascii_alphanumeric() || b"-_.~,:".contains(&byte)
}

/// `text` percent-encoded for a query value (UTF-8 bytes; `,` and `:` kept, for links that
/// read as the flags do).
pub fn percent_encode(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for &byte in text.as_bytes() {
        if kept(byte) {
            out.push(char::from(byte));
        } else {
            out.push_str(&format!("%{byte:02X}"));
        }
    }
    out
}

/// A query value or key decoded: `%XX` to its byte, `+` to a space (as forms write it).
fn percent_decode(text: &str) -> Result<String, String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'%' => {
                let hex = bytes
                    .get(i + 1..i + 3)
                    .and_then(|h| std::str::from_utf8(h).ok())
                    .and_then(|h| u8::from_str_radix(h, 16).ok())
                    .ok_or_else(|| {
                        format!(
                            "'{}' has a % not followed by two hex digits",
                            crate::shown::shown_text(text)
                        )
                    })?;
                out.push(hex);
                i += 3;
            }
            b'+' => {
                out.push(b' ');
                i += 1;
            }
            byte => {
                out.push(byte);
                i += 1;
            }
        }
    }
    String::from_utf8(out).map_err(|_| {
        format!(
            "'{}' is not UTF-8 once decoded",
            crate::shown::shown_text(text)
        )
    })
}

/// The query's `key=value` pairs, decoded, in order (a leading `?` and empty parts ignored).
pub fn query_pairs(query: &str) -> Result<Vec<(String, String)>, String> {
    query
        .trim_start_matches('?')
        .split('&')
        .filter(|part| !part.is_empty())
        .map(|part| {
            let (key, value) = part.split_once('=').unwrap_or((part, ""));
            Ok((percent_decode(key)?, percent_decode(value)?))
        })
        .collect()
}

/// Which of the program's commands a link opens: `lesson` (its value the step) or
/// `practice` (its value the kind, or empty for all), else `view`.
fn command_of(pairs: &[(String, String)]) -> (&'static str, Vec<String>) {
    for (key, value) in pairs {
        match key.as_str() {
            "lesson" => return ("lesson", ["--step".to_string(), value.clone()].into()),
            "practice" if value.is_empty() || value == "1" => return ("practice", Vec::new()),
            "practice" => return ("practice", ["--kind".to_string(), value.clone()].into()),
            _ => {}
        }
    }
    ("view", Vec::new())
}

/// The command line a query stands for (`eulerlab view --zyz 30,45,60 …`): each `key=value`
/// becomes `--key=value`, and a key the command takes as a flag alone (`presenter`) becomes
/// `--key` where its value is empty, `1` or `true`, and is left out where it is `0` or
/// `false`.
pub fn command_line(query: &str) -> Result<Vec<String>, String> {
    let pairs = query_pairs(query)?;
    let has = |key: &str| pairs.iter().any(|(k, _)| k == key);
    if has("lesson") && has("practice") {
        return Err("lesson and practice: a link opens one of them; leave the other out".into());
    }
    let (name, mut mode_args) = command_of(&pairs);
    let cli = Cli::command();
    let command = cli
        .find_subcommand(name)
        .expect("view, lesson and practice are commands");
    let mut args = vec!["eulerlab".to_string(), name.to_string()];
    args.append(&mut mode_args);
    for (key, value) in pairs {
        if key == "lesson" || key == "practice" {
            continue;
        }
        let Some(arg) = command
            .get_arguments()
            .find(|a| a.get_long() == Some(key.as_str()))
        else {
            // Said of the link, not of a command line the reader never typed.
            return Err(format!(
                "the link names {}, which the page does not know",
                crate::shown::shown_text(&key)
            ));
        };
        // A flag alone (`--presenter`), or one whose value may be left out (`--ortho`, true).
        let alone = !arg.get_action().takes_values();
        let optional = arg.get_num_args().is_some_and(|n| n.min_values() == 0);
        match (alone, optional, value.as_str()) {
            (true, _, "" | "1" | "true") | (_, true, "" | "1" | "true") => {
                args.push(format!("--{key}"));
            }
            (true, _, "0" | "false") => {}
            (_, true, "0" | "false") => args.push(format!("--{key}=false")),
            (true, _, _) => {
                return Err(format!(
                    "{key}={} in the link: {key} is 1 or 0",
                    crate::shown::shown_text(&value)
                ));
            }
            _ => args.push(format!("--{key}={value}")),
        }
    }
    Ok(args)
}

/// The panel's state a link opens, as the same flags on the command line would open the
/// window; `seed` is practice's where the link gives none (the page's clock). An error is
/// one line naming the key and the value.
pub fn state_of_query(query: &str, seed: u64) -> Result<PanelState, String> {
    let mut args = command_line(query)?;
    let pairs = query_pairs(query)?;
    // Errors name the flag (`--view: expected 2 numbers`); the link's reader wants its value.
    // The mode's own flags have the link's names there: `lesson` is `--step`, `practice`
    // `--kind`.
    let in_link = |error: String| {
        let error = error
            .replace("--step", "lesson")
            .replace("--kind", "practice");
        match pairs.iter().find(|(key, value)| {
            error.contains(&format!("--{key}")) && !error.contains(value.as_str())
        }) {
            Some((key, value)) => format!("{key}={}: {error}", crate::shown::shown_text(value)),
            None => error,
        }
    };
    if args[1] == "practice" && !args.iter().any(|a| a.starts_with("--seed")) {
        args.push(format!("--seed={seed}"));
    }
    let cli = Cli::try_parse_from(&args).map_err(|e| in_link(crate::cli::one_line(&e)))?;
    let input = |e: crate::input::InputError| in_link(format!("{e:#}"));
    let (mut state, window) = match cli.command {
        Some(Command::View(view)) => (view_args_state(&view).map_err(input)?, view.window),
        Some(Command::Lesson(lesson)) => (lesson_state(&lesson).map_err(input)?, lesson.window),
        Some(Command::Practice(practice)) => {
            if practice.worksheet.is_some() {
                return Err(
                    "worksheet: the page writes no files (run eulerlab practice --worksheet)"
                        .into(),
                );
            }
            let (kinds, seed) = practice_set(&practice).map_err(input)?;
            let session = crate::ui::practice::PracticeState::new(&kinds, seed);
            (PanelState::practising(session), practice.window)
        }
        _ => unreachable!("command_line names view, lesson or practice"),
    };
    for (given, key) in [
        (window.screenshot.is_some(), "screenshot"),
        (window.exit_after_frames.is_some(), "exit-after-frames"),
        (window.window_size.is_some(), "window-size"),
    ] {
        if given {
            return Err(format!(
                "{key}: the page has no use for it (it is the window's)"
            ));
        }
    }
    apply_window_flags(&mut state, &window);
    Ok(state)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_are_encoded_and_decoded_back() {
        for text in [
            "30,45,60",
            "matrix:1 0 0; 0 1 0; 0 0 1",
            "ZYZ:0, 90, 0",
            "θ=½&x",
        ] {
            let encoded = percent_encode(text);
            assert!(!encoded.contains([' ', '&', '=', ';']), "{encoded}");
            assert_eq!(percent_decode(&encoded).unwrap(), text);
        }
        assert_eq!(percent_decode("a+b").unwrap(), "a b");
        assert!(percent_decode("50%").unwrap_err().contains("'50%'"));
    }

    #[test]
    fn a_query_becomes_the_command_line_of_its_mode() {
        assert_eq!(
            command_line("?zyz=30,45,60&view=25,20&presenter=1&ortho=0&radians=1").unwrap(),
            [
                "eulerlab",
                "view",
                "--zyz=30,45,60",
                "--view=25,20",
                "--presenter",
                "--ortho=false",
                "--radians",
            ]
        );
        assert_eq!(
            command_line("lesson=5&presenter=1").unwrap(),
            ["eulerlab", "lesson", "--step", "5", "--presenter"]
        );
        assert_eq!(
            command_line("practice=read-matrix&seed=7").unwrap(),
            ["eulerlab", "practice", "--kind", "read-matrix", "--seed=7"]
        );
        assert!(
            command_line("presenter=yes")
                .unwrap_err()
                .contains("presenter=yes")
        );
    }

    #[test]
    fn a_link_opens_what_the_flags_open() {
        let state = state_of_query("zyz=30,0,60", 1).unwrap();
        assert!(
            crate::math::max_abs_difference(
                &state.params.rotation,
                &crate::math::rotation::rz(std::f64::consts::PI / 2.0)
            ) < 1e-12
        );
        let lesson = state_of_query("lesson=5&presenter=1", 1).unwrap();
        assert_eq!(lesson.step_index(), Some(4));
        assert!(lesson.presenter.on);
        let practice = state_of_query("practice=", 3).unwrap();
        assert!(practice.practice.is_some());
        // θ past the slider's 180°: the same rotation as the lecture's triple, said in one
        // line, so that the slider and the figure agree.
        // A link in another convention opens the input it names.
        use crate::ui::rotation_editor::InputMode;
        for (query, mode) in [
            ("axis-angle=1,0,1,180", InputMode::AxisAngle),
            ("euler=ZXZ:30,45,60", InputMode::Sequence),
            ("matrix=1 0 0; 0 1 0; 0 0 1", InputMode::Matrix),
            ("zyx=30,20,10", InputMode::Zyx),
        ] {
            let state = state_of_query(query, 1).unwrap();
            assert_eq!(state.editor.mode, mode, "{query}");
        }
        let zxz = state_of_query("euler=ZXZ:30,45,60", 1).unwrap();
        assert_eq!(zxz.editor.sequence.name(), "ZXZ");
        let past = state_of_query("zyz=30,200,60", 1).unwrap();
        let degrees = past.params.angles.map(|a| a.to_degrees().round());
        assert_eq!(degrees, [210.0, 160.0, 240.0]);
        let typed = crate::math::Sequence::ZYZ.compose([30f64, 200.0, 60.0].map(f64::to_radians));
        assert!(crate::math::max_abs_difference(&past.params.rotation, &typed) < 1e-12);
        assert_eq!(past.warnings.len(), 1, "{:?}", past.warnings);
        assert!(
            past.warnings[0].contains("θ in [0°, 180°]")
                && past.warnings[0].contains("210°, 160°, 240°"),
            "{:?}",
            past.warnings
        );
    }

    #[test]
    fn a_bad_value_is_one_line_naming_it() {
        for (query, named) in [
            ("zyz=30,abc,60", "abc"),
            ("lesson=99", "99"),
            ("view=25", "25"),
            ("colour=red", "colour"),
            ("practice=juggling", "juggling"),
            ("lesson=0", "lesson"),
            ("window-size=10x10", "window-size"),
            // Only render has a use for these: refused, not dropped.
            ("lesson=3&practice", "leave the other out"),
            ("scale=2", "scale"),
            ("msaa=4", "msaa"),
            ("width=8cm", "width"),
            (
                "unknownflag=1",
                "the link names unknownflag, which the page does not know",
            ),
        ] {
            let error = state_of_query(query, 1).unwrap_err();
            assert!(!error.contains('\n'), "{query}: {error}");
            assert!(error.contains(named), "{query}: {error}");
        }
    }

    #[test]
    fn a_long_unknown_key_is_cut_as_a_long_value_is() {
        let key = "x".repeat(500);
        let error = state_of_query(&format!("{key}=1"), 1).unwrap_err();
        assert!(error.contains("(500 characters)"), "{error}");
        assert!(error.chars().count() < 120, "{error}");
    }

    #[test]
    fn the_page_link_of_a_view_opens_that_view() {
        let mut params = crate::scene::Params::from_matrix(
            crate::math::rotation::rx(0.3) * crate::math::rotation::rz(1.1),
        );
        params.camera.azimuth_deg = -40.25;
        params.camera.distance = 9.0;
        params.show.set(crate::scene::Element::Grid, false);
        params.background = crate::scene::Background::Dark;
        let query = crate::ui::reproduce::link_query(&params);
        let opened = state_of_query(&query, 1).unwrap().params;
        assert!(
            crate::math::max_abs_difference(&opened.rotation, &params.rotation) < 1e-9,
            "{query}"
        );
        assert_eq!(opened.camera, params.camera, "{query}");
        assert_eq!(opened.show, params.show, "{query}");
        assert_eq!(opened.background, params.background, "{query}");
    }
}
