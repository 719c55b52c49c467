//! The documentation says what the program does: every `$ eulerlab …` example of the README
//! and of the manual (`docs/guide.md`) prints what they show under it; the manual names
//! every flag of every command and every key of the help overlay; and every relative link
//! and image of README.md and docs/ leads to a file and a heading that exist.

mod common;
use common::{Example, console_examples, doc, eulerlab_in, prose_lines, section, stderr, stdout};

/// The documentation files, relative to the crate.
const DOCS: [&str; 4] = [
    "README.md",
    "docs/guide.md",
    "docs/design.md",
    "docs/performance.md",
];

/// The file an example writes, where it names one (`-o`, `--out`, `--worksheet`).
fn written_file(args: &[String]) -> Option<&str> {
    args.iter()
        .position(|a| ["-o", "--out", "--worksheet"].contains(&a.as_str()))
        .and_then(|i| args.get(i + 1))
        .map(String::as_str)
}

/// Runs one example in a fresh folder and compares what it prints with what is shown: an
/// error (`eulerlab: error: …`) is status 2 with that on stderr and nothing on stdout;
/// anything else succeeds and prints, on stdout and stderr together, exactly what is shown,
/// having written the file it names.
fn assert_prints_what_is_shown(example: &Example) {
    let Example { place, args, shown } = example;
    let dir = tempfile::tempdir().unwrap();
    let out = eulerlab_in(dir.path(), args);
    if shown.starts_with("eulerlab: error:") {
        assert_eq!(out.status.code(), Some(2), "{place}: {args:?}");
        assert_eq!(stderr(&out), *shown, "{place}: {args:?}");
        assert!(out.stdout.is_empty(), "{place}: {args:?} printed on stdout");
    } else {
        assert!(out.status.success(), "{place}: {args:?}: {}", stderr(&out));
        let printed = stdout(&out) + &stderr(&out);
        assert_eq!(printed, *shown, "{place}: {args:?}");
        if let Some(file) = written_file(args) {
            assert!(
                dir.path().join(file).is_file(),
                "{place}: {args:?} wrote no {file}"
            );
        }
    }
}

#[test]
fn the_readmes_examples_print_what_it_shows() {
    let examples = console_examples("README.md");
    let commands: Vec<&str> = examples.iter().map(|e| e.args[0].as_str()).collect();
    // One of each command that prints or writes without a window.
    for command in ["convert", "render", "interpolate", "practice"] {
        assert!(
            commands.contains(&command),
            "README has no `$ eulerlab {command}` example: {commands:?}"
        );
    }
    examples.iter().for_each(assert_prints_what_is_shown);
}

#[test]
fn the_manuals_examples_print_what_it_shows() {
    let examples = console_examples("docs/guide.md");
    assert!(
        examples.len() >= 6,
        "docs/guide.md examples found: {}",
        examples.len()
    );
    examples.iter().for_each(assert_prints_what_is_shown);
}

/// The `--flags` a command's `--help` lists, `--help` itself left out.
fn flags_of(command: &str) -> Vec<String> {
    let dir = tempfile::tempdir().unwrap();
    let out = eulerlab_in(dir.path(), &[command.to_string(), "--help".to_string()]);
    assert!(out.status.success(), "{command} --help: {}", stderr(&out));
    let help = stdout(&out);
    let mut flags: Vec<String> = help
        .lines()
        .map(str::trim_start)
        .filter(|l| l.starts_with('-'))
        .filter_map(|l| l.split([' ', '<', '[', '=']).find(|w| w.starts_with("--")))
        .map(|w| w.trim_end_matches(',').to_string())
        .filter(|f| f != "--help")
        .collect();
    flags.sort();
    flags.dedup();
    flags
}

/// Whether `text` names `flag` as a whole word (`--fov` is not named by `--fovea`).
fn names_flag(text: &str, flag: &str) -> bool {
    text.match_indices(flag).any(|(i, _)| {
        !text[i + flag.len()..]
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_alphanumeric() || c == '-')
    })
}

#[test]
fn the_manual_names_every_flag_of_every_command() {
    let guide = doc("docs/guide.md");
    let mut missing = Vec::new();
    for command in [
        "convert",
        "render",
        "view",
        "lesson",
        "practice",
        "interpolate",
    ] {
        let flags = flags_of(command);
        assert!(flags.len() >= 3, "{command} --help lists {flags:?}");
        for flag in flags {
            if !names_flag(&guide, &flag) {
                missing.push(format!("{command} {flag}"));
            }
        }
    }
    assert!(missing.is_empty(), "docs/guide.md never names {missing:?}");
    assert!(!names_flag("--fovea and --ortho-ish", "--fov"));
}

/// The keys of a key table's first cells, or of the help overlay's: `PageDown, PageUp
/// (Right, Left) / Home, End` is PageDown, PageUp, Right, Left, Home and End.
fn key_names(keys: &str) -> Vec<String> {
    keys.split([',', '/', '(', ')'])
        .map(str::trim)
        .filter(|k| !k.is_empty())
        .map(String::from)
        .collect()
}

#[test]
fn the_manuals_key_table_has_every_key_of_the_help_overlay() {
    let guide = doc("docs/guide.md");
    let keys = section(&guide, "### Keys and mouse", "docs/guide.md");
    let documented: Vec<String> = keys
        .lines()
        .filter(|l| l.starts_with("| ") && !l.starts_with("| keys and mouse"))
        .filter_map(|l| l.split('|').nth(1))
        .flat_map(key_names)
        .collect();
    assert!(documented.len() >= 14, "the key table: {documented:?}");
    for (keys, what) in eulerlab::ui::SHORTCUTS {
        for key in key_names(keys) {
            assert!(
                documented.contains(&key),
                "docs/guide.md's key table lacks {key} ({what}): {documented:?}"
            );
        }
    }
}

/// A heading's anchor as GitHub makes it: lower case, spaces to hyphens, every other mark
/// but `-` and `_` dropped.
fn anchor(heading: &str) -> String {
    heading
        .trim_start_matches('#')
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

fn anchors(text: &str) -> Vec<String> {
    prose_lines(text)
        .into_iter()
        .filter(|(_, l)| l.starts_with('#'))
        .map(|(_, l)| anchor(l))
        .collect()
}

/// The targets of a Markdown text's links and images, outside code, with their lines.
fn link_targets(text: &str) -> Vec<(usize, String)> {
    let mut targets = Vec::new();
    for (n, line) in prose_lines(text) {
        // Inline code is not a link.
        let prose: String = line.split('`').step_by(2).collect::<Vec<_>>().join(" ");
        for (i, _) in prose.match_indices("](") {
            let rest = &prose[i + 2..];
            if let Some(end) = rest.find(')') {
                targets.push((n, rest[..end].to_string()));
            }
        }
    }
    targets
}

#[test]
fn every_link_and_image_leads_somewhere() {
    assert_eq!(
        anchor("## `eulerlab` / `eulerlab view`: the window"),
        "eulerlab--eulerlab-view-the-window"
    );
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut checked = 0;
    for path in DOCS {
        let text = doc(path);
        let dir = std::path::Path::new(path).parent().unwrap();
        for (line, target) in link_targets(&text) {
            if target.starts_with("http://") || target.starts_with("https://") {
                continue;
            }
            checked += 1;
            let (file, fragment) = target.split_once('#').unwrap_or((&target, ""));
            let linked = if file.is_empty() {
                std::path::PathBuf::from(path)
            } else {
                dir.join(file)
            };
            assert!(
                root.join(&linked).exists(),
                "{path}:{line}: {target} leads to no file ({})",
                linked.display()
            );
            if !fragment.is_empty() {
                let linked_text = doc(linked.to_str().unwrap());
                assert!(
                    anchors(&linked_text).iter().any(|a| a == fragment),
                    "{path}:{line}: {target}: no such heading in {}",
                    linked.display()
                );
            }
        }
    }
    assert!(checked >= 20, "links checked: {checked}");
}
