//! `practice --notebook`: the notebook is executed by Jupyter's own runner (nbclient, with an
//! IPython kernel) three times: as written, where every check must fail naming each problem;
//! with the lecture's formulas taken naively, where only the degenerate problems may fail and
//! each failure says why; and with a reference solution written from the lecture in numpy,
//! where every check passes. Bad flags get one line and write nothing.

mod common;
use common::{assert_bad_input, eulerlab, stderr};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// Python 3 with numpy, nbformat, nbclient and ipykernel, or a skip (a failure where
/// `EULERLAB_REQUIRE_TOOLS=1`).
fn jupyter() -> bool {
    let found = std::process::Command::new("python3")
        .args(["-c", "import numpy, nbformat, nbclient, ipykernel"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !found {
        common::skip_or_fail(
            "numpy, nbformat, nbclient or ipykernel is missing (pip install numpy nbclient ipykernel)",
        );
    }
    found
}

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

/// Each code cell's outcome, by id: passed, its printed text, its error.
fn run(notebook: &Path, solutions: Option<&str>) -> Value {
    let mut args = vec![
        data("run_notebook.py").display().to_string(),
        notebook.display().to_string(),
    ];
    args.extend(solutions.map(|s| data(s).display().to_string()));
    let out = std::process::Command::new("python3")
        .args(&args)
        .output()
        .expect("python3 runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("the runner prints JSON")
}

fn write_notebook(dir: &Path) -> (PathBuf, Value) {
    let path = dir.join("week.ipynb");
    let out = eulerlab(&[
        "practice",
        "--notebook",
        path.to_str().unwrap(),
        "--seed",
        "2024",
        "--count",
        "30",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(stderr(&out).contains("wrote 30 problems (seed 2024)"));
    let notebook: Value = serde_json::from_slice(&std::fs::read(&path).unwrap()).unwrap();
    (path, notebook)
}

/// The problems' numbers and cases, read back from the notebook's data cell.
fn cases(notebook: &Value) -> Vec<(u64, Option<String>)> {
    let cell = notebook["cells"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["id"] == "problems")
        .unwrap();
    let text: String = cell["source"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l.as_str().unwrap())
        .collect();
    text.lines()
        .filter(|l| l.trim_start().starts_with("dict("))
        .map(|l| {
            let number = l
                .split("number=")
                .nth(1)
                .unwrap()
                .split(',')
                .next()
                .unwrap();
            let case = l.split("case=").nth(1).unwrap().split(',').next().unwrap();
            let case = (case != "None").then(|| case.trim_matches('"').to_string());
            (number.parse().unwrap(), case)
        })
        .collect()
}

#[test]
fn the_notebook_runs_in_jupyter_fails_as_written_and_passes_when_solved() {
    if !jupyter() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let (path, notebook) = write_notebook(dir.path());
    let cases = cases(&notebook);
    // Thirty problems of the set; then each degenerate case (eight), and three next to
    // singular places, which only the notebook has.
    assert_eq!(cases.len(), 41);
    for wanted in ["lock", "half-turn", "no-turn", "pole", "near"] {
        assert!(
            cases.iter().any(|(_, c)| c.as_deref() == Some(wanted)),
            "{wanted}: {cases:?}"
        );
    }
    let checks = ["check-zyz", "check-zyx", "check-axis-angle", "check-q"];

    // As written: the given cells run, every check fails, and every problem is named.
    let stubs = run(&path, None);
    assert_eq!(stubs["given"]["passed"], true, "{}", stubs["given"]);
    assert_eq!(stubs["problems"]["passed"], true, "{}", stubs["problems"]);
    let mut named = Vec::new();
    for check in checks {
        let outcome = &stubs[check];
        assert_eq!(outcome["passed"], false, "{check}: {outcome}");
        let error = outcome["error"].as_str().unwrap();
        assert!(error.contains("is not written yet"), "{check}: {error}");
        named.extend(
            error
                .lines()
                .filter_map(|l| l.strip_prefix("problem "))
                .map(|l| l.split([' ', ':']).next().unwrap().parse::<u64>().unwrap()),
        );
    }
    named.sort();
    assert_eq!(
        named,
        (1..=41).collect::<Vec<_>>(),
        "every problem is named once"
    );

    // The lecture's formulas with no special case: only degenerate problems fail, each
    // failure saying why (the advice for its case), and some do.
    let naive = run(&path, Some("notebook_naive.py"));
    let mut failed_cases = Vec::new();
    for check in checks {
        let Some(error) = naive[check]["error"].as_str() else {
            continue;
        };
        for line in error.lines().filter(|l| l.starts_with("problem ")) {
            let number: u64 = line[8..].split([' ', ':']).next().unwrap().parse().unwrap();
            let case = cases.iter().find(|(n, _)| *n == number).unwrap().1.clone();
            let case = case.unwrap_or_else(|| panic!("a usual problem failed: {line}"));
            let why = match case.as_str() {
                "near" => "keeps only some digits",
                "lock" => "atan2(0, 0) decides nothing",
                "half-turn" => "the off-diagonal differences vanish",
                "no-turn" => "every axis is right",
                _ => "whatever φ is",
            };
            assert!(line.contains(why), "{line}");
            failed_cases.push(case);
        }
    }
    // Next to a singular place, acos and asin lose the small angle every time.
    assert_eq!(
        failed_cases.iter().filter(|c| *c == "near").count(),
        3,
        "{failed_cases:?}"
    );
    for case in ["lock", "half-turn", "no-turn"] {
        assert!(
            failed_cases.iter().any(|c| c == case),
            "the naive formulas fail at a {case}: {failed_cases:?}"
        );
    }

    // Solved: every check passes and says so.
    let solved = run(&path, Some("notebook_reference.py"));
    for check in checks {
        let outcome = &solved[check];
        assert_eq!(outcome["passed"], true, "{check}: {outcome}");
        assert!(
            outcome["text"].as_str().unwrap().contains("problems pass"),
            "{check}: {outcome}"
        );
    }
}

#[test]
fn bad_notebook_flags_get_one_line_and_write_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let tex = dir.path().join("week.tex");
    let missing = dir.path().join("no-such-dir/week.ipynb");
    for (args, needle) in [
        (
            vec!["practice", "--notebook", tex.to_str().unwrap()],
            "not an .ipynb file",
        ),
        (
            vec!["practice", "--notebook", missing.to_str().unwrap()],
            "--notebook",
        ),
        (
            vec!["practice", "--notebook", "w.ipynb", "--count", "0"],
            "--count",
        ),
        (
            vec!["practice", "--notebook", "w.ipynb", "--answers"],
            "--answers",
        ),
        (
            vec!["practice", "--notebook", "w.ipynb", "--kind", "juggling"],
            "juggling",
        ),
    ] {
        assert_bad_input(&args, needle);
    }
    assert!(
        !tex.exists() && !Path::new("w.ipynb").exists(),
        "nothing written"
    );
}
