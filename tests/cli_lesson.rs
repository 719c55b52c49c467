//! `eulerlab lesson --file` run as a teacher runs it: a bad lesson file is one line naming
//! the file, its line, the step and the key, with status 2 and no window; and the manual
//! (`docs/guide.md`) and the example lesson document the format the program reads.

mod common;
use common::{assert_bad_input, eulerlab_in, stderr};
use eulerlab::lesson::{Lesson, STEP_KEYS, numbers};

/// One good step titled `title`.
fn step(title: &str) -> String {
    format!(
        "[[step]]\ntitle = \"{title}\"\ntext = \"One. Two.\"\nformula = \"R = Rz(φ)\"\nnumbers = \"zyz\"\nshow = [\"sphere\", \"frame\"]\nview = [25, 20]\n"
    )
}

/// A lesson of three good steps after a comment line, `edit` applied to step `number`'s
/// text (none where it is 0).
fn three_steps(number: usize, edit: impl Fn(String) -> String) -> String {
    let steps = (1..=3).map(|k| {
        let text = step(&format!("Step {k}"));
        if k == number { edit(text) } else { text }
    });
    std::iter::once("# a teacher's lesson\n".to_string())
        .chain(steps)
        .collect()
}

/// The line (from 1) where `needle` first appears in `text`.
fn line_of(text: &str, needle: &str) -> usize {
    let at = text.find(needle).unwrap_or_else(|| panic!("no {needle:?}"));
    text[..at].matches('\n').count() + 1
}

/// `eulerlab lesson --file DIR/name [more]` on `text` fails as bad input, saying `needle`.
fn assert_bad_lesson_with(name: &str, text: &[u8], more: &[&str], needle: &str) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(name);
    std::fs::write(&path, text).unwrap();
    let args = ["lesson", "--file", path.to_str().unwrap()];
    let args: Vec<&str> = args.iter().chain(more).copied().collect();
    assert_bad_input(&args, needle);
}

fn assert_bad_lesson(name: &str, text: &str, needle: &str) {
    assert_bad_lesson_with(name, text.as_bytes(), &[], needle);
}

#[test]
fn a_toml_syntax_error_names_the_file_and_line() {
    let text = three_steps(2, |s| s.replace("[[step]]", "[[step]"));
    let line = line_of(&text, "[[step]\n");
    assert_bad_lesson("syntax.toml", &text, &format!("syntax.toml:{line}: "));
}

#[test]
fn an_unknown_element_names_its_step_key_and_line() {
    let text = three_steps(3, |s| s.replace("\"frame\"", "\"spheres\""));
    let line = line_of(&text, "spheres");
    assert_bad_lesson(
        "show.toml",
        &text,
        &format!("show.toml:{line}: step 3: show: unknown element 'spheres' (known: sphere, grid"),
    );
}

#[test]
fn a_bad_rotation_names_its_step_key_and_line() {
    let text = three_steps(2, |s| s + "rotation = \"ZYZ:30,45\"\n");
    let line = line_of(&text, "rotation");
    assert_bad_lesson(
        "rotation.toml",
        &text,
        &format!("rotation.toml:{line}: step 2: rotation: expected 3 numbers"),
    );
    let text = three_steps(1, |s| s + "rotation = \"30,45,60\"\n");
    let line = line_of(&text, "rotation");
    assert_bad_lesson(
        "rotation.toml",
        &text,
        &format!("rotation.toml:{line}: step 1: rotation: '30,45,60' is not a rotation"),
    );
}

#[test]
fn unknown_numbers_animations_and_keys_name_their_step_and_line() {
    let text = three_steps(1, |s| s.replace("\"zyz\"", "\"zyz-angles\""));
    let line = line_of(&text, "zyz-angles");
    assert_bad_lesson(
        "numbers.toml",
        &text,
        &format!("numbers.toml:{line}: step 1: numbers: unknown 'zyz-angles' (known: north-pole"),
    );
    let text = three_steps(3, |s| s + "animate = \"spin\"\n");
    let line = line_of(&text, "animate");
    assert_bad_lesson(
        "animate.toml",
        &text,
        &format!("animate.toml:{line}: step 3: animate: unknown animation 'spin'"),
    );
    let text = three_steps(2, |s| s + "colour = \"red\"\n");
    let line = line_of(&text, "colour");
    assert_bad_lesson(
        "key.toml",
        &text,
        &format!("key.toml:{line}: step 2: colour: unknown key (known: title, text, formula"),
    );
}

#[test]
fn a_missing_key_or_a_wrong_type_names_its_step_and_line() {
    let text = three_steps(2, |s| s.replace("formula = \"R = Rz(φ)\"\n", ""));
    let header = line_of(&text, "title = \"Step 2\"") - 1;
    assert_bad_lesson(
        "missing.toml",
        &text,
        &format!("missing.toml:{header}: step 2: formula: missing"),
    );
    let text = three_steps(1, |s| s.replace("view = [25, 20]", "view = \"25,20\""));
    let line = line_of(&text, "view");
    assert_bad_lesson(
        "type.toml",
        &text,
        &format!("type.toml:{line}: step 1: view: invalid type"),
    );
}

#[test]
fn an_empty_lesson_is_one_line() {
    assert_bad_lesson(
        "empty.toml",
        "# steps to come\n",
        "empty.toml: lesson: it has no [[step]]",
    );
}

#[test]
fn a_file_that_cannot_be_read_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("missing.toml");
    let missing = missing.to_str().unwrap();
    assert_bad_input(
        &["lesson", "--file", missing],
        &format!("--file: cannot read lesson file '{missing}'"),
    );
    let folder = dir.path().to_str().unwrap();
    assert_bad_input(
        &["lesson", "--file", folder],
        &format!("--file: cannot read lesson file '{folder}'"),
    );
    assert_bad_lesson_with("latin1.toml", b"title = \"caf\xe9\"\n", &[], "latin1.toml");
}

#[test]
fn step_counts_within_the_file() {
    let text = three_steps(0, |s| s);
    assert!(Lesson::parse(&text).is_ok());
    for (step, needle) in [
        ("4", "--step: '4' is not a step: give 1 to 3"),
        ("0", "--step: '0' is not a step: give 1 to 3"),
    ] {
        assert_bad_lesson_with("three.toml", text.as_bytes(), &["--step", step], needle);
    }
}

/// The manual's section on a teacher's own lesson, the lesson file's format.
fn guide_section() -> String {
    let guide = common::doc("docs/guide.md");
    common::section(&guide, "## A teacher's own lesson", "docs/guide.md").to_string()
}

#[test]
fn the_manual_documents_every_key_and_its_example_reads() {
    let section = guide_section();
    for key in STEP_KEYS {
        assert!(
            section.contains(&format!("| `{key}` |")),
            "docs/guide.md lacks `{key}`"
        );
    }
    // The list of `numbers` keys is exactly numbers::KEYS, in order.
    let listed: Vec<&str> = section
        .lines()
        .find(|l| l.starts_with("`north-pole`"))
        .expect("a line listing the numbers")
        .split('`')
        .skip(1)
        .step_by(2)
        .collect();
    assert_eq!(listed, numbers::KEYS, "docs/guide.md's numbers keys");
    let example = section
        .split("```toml\n")
        .nth(1)
        .and_then(|s| s.split("```").next())
        .expect("a TOML example");
    assert_eq!(Lesson::parse(example).unwrap().len(), 1);
    // Its error is the program's, to the letter.
    let shown = section
        .lines()
        .find(|l| l.starts_with("eulerlab: error: my-lesson.toml:"))
        .expect("an error shown");
    let dir = tempfile::tempdir().unwrap();
    let bad = example.replacen("[\"sphere\",", "[\"spheres\",", 1);
    std::fs::write(dir.path().join("my-lesson.toml"), bad).unwrap();
    let args = ["lesson", "--file", "my-lesson.toml"].map(String::from);
    let out = eulerlab_in(dir.path(), &args);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(stderr(&out), format!("{shown}\n"));
}
