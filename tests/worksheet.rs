//! `eulerlab practice --worksheet`: the LaTeX sheet compiles in pdflatex with every kind,
//! with and without its answer key, and pdftotext finds the seed and every problem's text in
//! order; the PDF is tagged (headings, a section per problem, each formula and figure with
//! its alternate text, the figure's the description its TikZ file carries); the JSON's answers rebuild the given matrices and points; a seed gives the same
//! bytes, the window's exercises in the window's order; bad input is one line, status 2,
//! and no file. The tests with outside programs skip (saying why) where those are missing,
//! and fail then under `EULERLAB_REQUIRE_TOOLS=1`, as in CI.

mod common;
use common::{assert_bad_input, eulerlab, outside_tool, pdf_string, run_tool, stderr, stdout};
use eulerlab::export::worksheet;
use eulerlab::math::axis_angle::rodrigues;
use eulerlab::math::rotation::{ry, rz};
use eulerlab::math::{Sequence, from_rows, max_abs_difference};
use eulerlab::practice::{Kind, exercise};
use glam::{DMat3, DVec3};
use serde_json::Value;
use std::path::Path;

const KINDS: [&str; 4] = ["all", "find-angles", "read-matrix", "predict-q"];

fn arg(path: &Path) -> &str {
    path.to_str().unwrap()
}

/// Writes a sheet with these extra flags to `path`; asserts it worked.
fn sheet(path: &Path, flags: &[&str]) {
    let mut args = vec!["practice", "--worksheet", arg(path)];
    args.extend_from_slice(flags);
    let out = eulerlab(&args);
    assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    assert!(out.stdout.is_empty(), "{args:?} printed on stdout");
}

fn kinds_of(flag: &str) -> Vec<Kind> {
    match flag {
        "all" => Vec::new(),
        one => vec![one.parse().unwrap()],
    }
}

/// The words of `text` made of ASCII letters only, two letters or more: what survives
/// LaTeX and pdftotext unchanged (no symbols, no ligatures, no quotes).
fn plain_words(text: &str) -> Vec<String> {
    text.split(|c: char| !c.is_ascii_alphabetic())
        .filter(|w| w.len() >= 2)
        .map(str::to_string)
        .collect()
}

#[test]
fn latex_sheets_compile_for_every_kind_and_show_the_seed_and_every_problem() {
    let Some(pdflatex) = outside_tool("pdflatex", "texlive-latex-base texlive-pictures") else {
        return;
    };
    let pdftotext = outside_tool("pdftotext", "poppler-utils");
    let dir = tempfile::tempdir().unwrap();
    let seed = 2024u64;
    for kind in KINDS {
        // Twelve problems reach three degenerate ones of each kind's turn.
        let count = if kind == "all" { 12 } else { 8 };
        for answers in [false, true] {
            let name = format!("{kind}-{}", if answers { "key" } else { "sheet" });
            let tex = dir.path().join(format!("{name}.tex"));
            let (seed_text, count_text) = (seed.to_string(), count.to_string());
            let mut flags = vec!["--kind", kind, "--seed", &seed_text, "--count", &count_text];
            if answers {
                flags.push("--answers");
            }
            sheet(&tex, &flags);
            run_tool(
                pdflatex,
                &[
                    "-interaction=nonstopmode",
                    "-halt-on-error",
                    &format!("{name}.tex"),
                ],
                dir.path(),
            );
            let log = std::fs::read_to_string(dir.path().join(format!("{name}.log"))).unwrap();
            for bad in [
                "Undefined control sequence",
                "Missing character",
                "Overfull \\hbox",
                "LaTeX Warning",
            ] {
                assert!(!log.contains(bad), "{name}: the log says '{bad}'");
            }
            assert!(log.contains(&format!("Output written on {name}.pdf")));
            let Some(pdftotext) = pdftotext else {
                continue;
            };
            run_tool(pdftotext, &[&format!("{name}.pdf"), "text.txt"], dir.path());
            let text = std::fs::read_to_string(dir.path().join("text.txt"))
                .unwrap()
                .replace("-\n", "");
            let text = text.split_whitespace().collect::<Vec<_>>().join(" ");
            assert!(text.contains(&format!("Seed {seed}")), "{name}: {text}");
            assert!(text.contains(&format!("--seed {seed}")), "{name}");
            assert_eq!(
                text.contains("Answer key"),
                answers,
                "{name}: the key only with --answers"
            );
            // Every problem's prompt, in order.
            let words = plain_words(&text);
            let mut at = 0;
            for i in 0..count {
                let e = exercise(&kinds_of(kind), seed, i);
                assert!(
                    text.contains(&format!("Problem {}", i + 1)),
                    "{name}: problem {}",
                    i + 1
                );
                for word in plain_words(&e.paper_prompt()) {
                    let found = words[at..].iter().position(|w| *w == word);
                    let Some(offset) = found else {
                        panic!(
                            "{name}: problem {} lacks '{word}' of {:?}",
                            i + 1,
                            e.paper_prompt()
                        );
                    };
                    at += offset + 1;
                }
            }
            if answers {
                // The answer key follows the problems, each solution in order.
                for i in 0..count {
                    let e = exercise(&kinds_of(kind), seed, i);
                    for word in plain_words(&e.solution()) {
                        let found = words[at..].iter().position(|w| *w == word);
                        assert!(found.is_some(), "{name}: answer {} lacks '{word}'", i + 1);
                        at += found.unwrap_or(0) + 1;
                    }
                }
            }
        }
    }
}

/// The `/Alt` texts of the PDF's structure elements of type `tag`, in the file's order (the
/// PDF written with `\pdfobjcompresslevel=0`, so that the structure tree is plain text).
fn alt_texts(pdf: &[u8], tag: &str) -> Vec<String> {
    struct_texts(pdf, tag, "/Alt")
}

/// The texts under `key` (`/Alt`, `/ActualText`) of the structure elements of type `tag`.
fn struct_texts(pdf: &[u8], tag: &str, key: &str) -> Vec<String> {
    let text = String::from_utf8_lossy(pdf);
    let mut found: Vec<(u32, String)> = text
        .split("endobj")
        .filter(|object| object.contains("/StructElem") && object.contains(&format!("/S /{tag} ")))
        .map(|object| {
            let number: u32 = object.split_whitespace().next().unwrap().parse().unwrap();
            let (_, alt) = object.split_once(key).expect("the element has its text");
            (number, pdf_string(alt.trim_start()))
        })
        .collect();
    found.sort();
    found.into_iter().map(|(_, alt)| alt).collect()
}

#[test]
fn the_sheet_is_tagged_pdf_with_every_formula_and_figure_described() {
    let Some(pdflatex) = outside_tool("pdflatex", "texlive-latex-base texlive-pictures") else {
        return;
    };
    let Some(pdfinfo) = outside_tool("pdfinfo", "poppler-utils") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let count = 6u64;
    let tex = dir.path().join("sheet.tex");
    sheet(
        &tex,
        &["--seed", "3", "--count", &count.to_string(), "--answers"],
    );
    let source = std::fs::read_to_string(&tex).unwrap();
    // Twice: the structure's parent tree is read back from the first run's aux file.
    for _ in 0..2 {
        run_tool(
            pdflatex,
            &[
                "-interaction=nonstopmode",
                "-halt-on-error",
                "\\pdfobjcompresslevel=0\\input{sheet.tex}",
            ],
            dir.path(),
        );
    }
    let log = std::fs::read_to_string(dir.path().join("sheet.log")).unwrap();
    assert!(
        !log.contains("tagpdf Warning") && !log.contains("tagpdf Error"),
        "{log}"
    );
    let info = stdout(&run_tool(pdfinfo, &["sheet.pdf"], dir.path()));
    assert!(info.contains("Tagged:          yes"), "{info}");
    assert!(
        info.contains("Title:           3D rotations: problem set, with answer key"),
        "the PDF's title: {info}"
    );

    let problems: Vec<_> = (0..count).map(|i| exercise(&[], 3, i)).collect();
    let figures = problems
        .iter()
        .filter(|e| e.kind() == Kind::FindAngles)
        .count();
    let tree = stdout(&run_tool(pdfinfo, &["-struct", "sheet.pdf"], dir.path()));
    let top: Vec<&str> = tree
        .lines()
        .filter_map(|l| l.strip_prefix("  ")?.split_whitespace().next())
        .filter(|l| !l.is_empty())
        .collect();
    // The title, the header's paragraphs, a section per problem; the key's heading, its
    // paragraph and a section per answer.
    let sections = top.iter().filter(|t| **t == "Sect").count();
    assert_eq!(sections as u64, 2 * count, "{tree}");
    assert_eq!(top[0], "H1", "{tree}");
    assert_eq!(top.iter().filter(|t| **t == "H1").count(), 2, "{tree}");
    for (tag, expected) in [
        ("H2", 2 * count as usize),
        ("Figure", figures),
        ("Formula", count as usize),
        ("LI", problems.iter().map(|e| e.hints().len()).sum()),
    ] {
        let seen = tree
            .lines()
            .filter(|l| l.trim_start().starts_with(tag))
            .count();
        assert_eq!(seen, expected, "{tag}: {tree}");
    }

    // Each figure's alternate text is the description its TikZ comment carries; each
    // formula's says the numbers it prints.
    let pdf = std::fs::read(dir.path().join("sheet.pdf")).unwrap();
    let described: Vec<String> = source
        .lines()
        .filter_map(|l| l.strip_prefix("% Description: "))
        .map(str::to_string)
        .collect();
    assert_eq!(described.len(), figures);
    assert_eq!(alt_texts(&pdf, "Figure"), described);
    let formulas = alt_texts(&pdf, "Formula");
    for (e, alt) in problems.iter().zip(&formulas) {
        match e {
            eulerlab::practice::Exercise::FindAngles { target: m, .. }
            | eulerlab::practice::Exercise::ReadMatrix { matrix: m, .. } => {
                let entry = |v: f64| format!("{v:.3}").replace("-0.000", "0.000");
                let rows: Vec<String> = (0..3)
                    .map(|r| {
                        let row = m.row(r);
                        format!("({}, {}, {})", entry(row.x), entry(row.y), entry(row.z))
                    })
                    .collect();
                assert_eq!(*alt, format!("R, row by row: {}", rows.join(", ")));
            }
            eulerlab::practice::Exercise::PredictQ { phi, .. } => {
                assert!(alt.starts_with("phi = "), "{alt}");
                assert!(
                    alt.contains(&format!("{} degrees", phi.to_degrees().round())),
                    "{alt}"
                );
            }
        }
    }
    // Each hint's words as a screen reader says them, formulas written out.
    let spoken: Vec<String> = problems
        .iter()
        .flat_map(|e| e.hints())
        .map(|h| worksheet::alt_value(&worksheet::spoken(&h.text)))
        .collect();
    assert_eq!(struct_texts(&pdf, "LBody", "/ActualText"), spoken);
    assert!(
        spoken
            .iter()
            .any(|s| s.contains("squared") || s.contains("theta"))
    );
    for (alt, e) in described
        .iter()
        .zip(problems.iter().filter(|e| e.kind() == Kind::FindAngles))
    {
        let eulerlab::practice::Exercise::FindAngles { target, .. } = e else {
            unreachable!()
        };
        let a = target.z_axis;
        assert!(
            alt.contains(&format!("a along ({:.3}, {:.3}, {:.3})", a.x, a.y, a.z)),
            "the figure's words give its axes as the matrix prints them: {alt}"
        );
        assert!(
            !alt.contains("φ") && !alt.contains("phi"),
            "no angle given away: {alt}"
        );
    }
}

fn matrix(value: &Value) -> DMat3 {
    let rows: [[f64; 3]; 3] = serde_json::from_value(value.clone()).expect("a 3×3 matrix");
    from_rows(rows)
}

fn vector(value: &Value) -> DVec3 {
    let v: [f64; 3] = serde_json::from_value(value.clone()).expect("three numbers");
    DVec3::from_array(v)
}

fn number(value: &Value, key: &str) -> f64 {
    value[key]
        .as_f64()
        .unwrap_or_else(|| panic!("'{key}' in {value}"))
}

#[test]
fn json_answers_rebuild_what_each_problem_gives() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("sheet.json");
    let seed = 77u64;
    sheet(
        &path,
        &[
            "--seed",
            "77",
            "--count",
            "60",
            "--answers",
            "--kind",
            "all",
        ],
    );
    let json: Value = serde_json::from_slice(&std::fs::read(&path).unwrap()).unwrap();
    assert_eq!(json["seed"], 77);
    assert_eq!(json["count"], 60);
    assert_eq!(json["answers"], true);
    assert_eq!(
        json["kinds"],
        serde_json::json!(["find-angles", "read-matrix", "predict-q"])
    );
    let problems = json["problems"].as_array().unwrap();
    assert_eq!(problems.len(), 60);
    let mut degenerate = 0;
    for (i, p) in problems.iter().enumerate() {
        let e = exercise(&[], seed, i as u64);
        assert_eq!(p["number"], i + 1);
        assert_eq!(p["kind"], e.kind().name());
        assert_eq!(p["text"], e.paper_prompt().as_str());
        assert_eq!(p["degenerate"].is_null(), e.degenerate().is_none(), "{p}");
        degenerate += usize::from(!p["degenerate"].is_null());
        let hints: Vec<String> = e.hints().into_iter().map(|h| h.text).collect();
        assert_eq!(p["hints"], serde_json::json!(hints));
        let answer = &p["answer"];
        assert!(answer["text"].as_str() == Some(e.solution().as_str()));
        match p["kind"].as_str().unwrap() {
            "find-angles" => {
                let given = matrix(&p["matrix"]);
                assert!(max_abs_difference(&given, &e.rotation()) < 1e-15);
                let sequence = match p["convention"].as_str() {
                    Some("ZYZ") => Sequence::ZYZ,
                    Some("ZYX") => Sequence::ZYX,
                    other => panic!("convention {other:?}"),
                };
                let angles = ["phi", "theta", "psi"].map(|k| number(answer, k).to_radians());
                let rebuilt = sequence.compose(angles);
                assert!(
                    max_abs_difference(&rebuilt, &given) < 1e-12,
                    "problem {}: {rebuilt} vs {given}",
                    i + 1
                );
                assert!(max_abs_difference(&matrix(&answer["matrix"]), &given) < 1e-15);
            }
            "read-matrix" => {
                let given = matrix(&p["matrix"]);
                let rebuilt = rodrigues(
                    vector(&answer["axis"]),
                    number(answer, "angle").to_radians(),
                );
                assert!(
                    max_abs_difference(&rebuilt, &given) < 1e-12,
                    "problem {}: {rebuilt} vs {given}",
                    i + 1
                );
                assert!((vector(&answer["axis"]).length() - 1.0).abs() < 1e-12);
            }
            "predict-q" => {
                assert!(p.get("matrix").is_none(), "its matrix would give Q away");
                let (phi, theta) = (
                    number(&p["given"], "phi").to_radians(),
                    number(&p["given"], "theta").to_radians(),
                );
                let rebuilt = rz(phi) * ry(theta) * DVec3::Z;
                let point = vector(&answer["point"]);
                assert!(
                    (rebuilt - point).abs().max_element() < 1e-12,
                    "problem {}: {rebuilt} vs {point}",
                    i + 1
                );
            }
            other => panic!("kind {other}"),
        }
    }
    assert_eq!(degenerate, 15, "every fourth problem is degenerate");
    // Without --answers: no answers, no hints, the rest the same.
    let plain = dir.path().join("plain.json");
    sheet(&plain, &["--seed", "77", "--count", "60"]);
    let plain: Value = serde_json::from_slice(&std::fs::read(&plain).unwrap()).unwrap();
    assert_eq!(plain["answers"], false);
    for (p, q) in plain["problems"].as_array().unwrap().iter().zip(problems) {
        assert!(p.get("answer").is_none() && p.get("hints").is_none());
        for key in [
            "number",
            "kind",
            "text",
            "convention",
            "matrix",
            "given",
            "degenerate",
        ] {
            assert_eq!(p.get(key), q.get(key), "{key}");
        }
    }
}

#[test]
fn a_seed_gives_the_same_bytes_and_the_windows_exercises() {
    let dir = tempfile::tempdir().unwrap();
    for ext in ["tex", "json"] {
        for kind in KINDS {
            let [a, b] = ["a", "b"].map(|n| dir.path().join(format!("{kind}-{n}.{ext}")));
            for path in [&a, &b] {
                sheet(path, &["--seed", "31337", "--kind", kind, "--answers"]);
            }
            assert_eq!(
                std::fs::read(&a).unwrap(),
                std::fs::read(&b).unwrap(),
                "{kind}.{ext}"
            );
        }
    }
    // The default count is 10; the problems are the window's, in its order.
    let json: Value =
        serde_json::from_slice(&std::fs::read(dir.path().join("read-matrix-a.json")).unwrap())
            .unwrap();
    let problems = json["problems"].as_array().unwrap();
    assert_eq!(problems.len(), 10);
    for (i, p) in problems.iter().enumerate() {
        let e = exercise(&[Kind::ReadMatrix], 31337, i as u64);
        assert_eq!(p["text"], e.paper_prompt().as_str());
        // serde_json writes the shortest digits that read back exactly; its reader (without
        // the float_roundtrip feature) may then be one unit in the last place off.
        assert!(max_abs_difference(&matrix(&p["matrix"]), &e.rotation()) < 1e-15);
    }
    // Without --seed the sheet names the seed it chose, and that seed writes it again.
    let chosen = dir.path().join("chosen.json");
    sheet(&chosen, &[]);
    let first = std::fs::read(&chosen).unwrap();
    let json: Value = serde_json::from_slice(&first).unwrap();
    let seed = json["seed"]
        .as_u64()
        .expect("the seed is stated")
        .to_string();
    let again = dir.path().join("again.json");
    sheet(&again, &["--seed", &seed]);
    assert_eq!(std::fs::read(&again).unwrap(), first);
}

#[test]
fn bad_input_is_one_line_status_2_and_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let tex = dir.path().join("sheet.tex");
    let tex = arg(&tex);
    let cases: &[(&[&str], &str)] = &[
        (&["--worksheet", tex, "--count", "0"], "--count"),
        (&["--worksheet", tex, "--count", "201"], "--count"),
        (&["--worksheet", tex, "--count", "-4"], "--count"),
        (&["--worksheet", tex, "--count", "ten"], "--count"),
        (&["--worksheet", tex, "--kind", "spin"], "--kind"),
        (&["--worksheet", tex, "--seed", "x"], "--seed"),
        (
            &["--worksheet", "/nonexistent-dir/sheet.tex"],
            "--worksheet",
        ),
        (&["--count", "5"], "--worksheet"),
        (&["--answers"], "--worksheet"),
        (
            &["--worksheet", tex, "--screenshot", "a.png"],
            "--worksheet",
        ),
    ];
    for (flags, needle) in cases {
        let mut args = vec!["practice"];
        args.extend_from_slice(flags);
        assert_bad_input(&args, needle);
    }
    for name in ["sheet.pdf", "sheet", "sheet.tex.txt"] {
        let path = dir.path().join(name);
        assert_bad_input(&["practice", "--worksheet", arg(&path)], "--worksheet");
    }
    // A folder is no file name.
    assert_bad_input(&["practice", "--worksheet", arg(dir.path())], "--worksheet");
    let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert!(left.is_empty(), "nothing written: {left:?}");
}
