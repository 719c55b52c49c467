//! No two modules of the library import each other (issue 25): a name that two modules share
//! belongs in a module below both. A text scan of `src/**/*.rs`: for each module, the crate
//! modules its `use super::…` / `use crate::…` lines and its `super::…::` / `crate::…::` paths
//! name, comments, string literals and `#[cfg(test)] mod tests { … }` blocks left out (a
//! module's tests may use their parent). A parent's `pub mod`/`pub use` of its children is
//! not scanned (it names them without `super::` or `crate::`), so the tree itself is no circle.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// A module, as the segments of its path below the crate (`["export", "figure"]`).
type Module = Vec<String>;

fn rust_files(dir: &Path, found: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("reading {}: {e}", dir.display()))
        .map(|entry| entry.expect("a directory entry").path())
        .collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            rust_files(&path, found);
        } else if path.extension().is_some_and(|ext| ext == "rs") {
            found.push(path);
        }
    }
}

/// The module a file under `src/` is (`lib.rs` is the crate, `mod.rs` its folder's module).
fn module_of(relative: &Path) -> Module {
    let mut segments: Module = relative
        .iter()
        .map(|s| s.to_string_lossy().into_owned())
        .collect();
    let last = segments.pop().expect("a file name");
    match last.as_str() {
        "lib.rs" | "mod.rs" => {}
        name => segments.push(name.trim_end_matches(".rs").to_owned()),
    }
    segments
}

/// The code with comments, string and char literals blanked out (newlines kept).
fn code_only(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let next = chars.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < chars.len() && chars[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0;
            while i < chars.len() {
                if chars[i] == '/' && chars.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if chars[i] == '*' && chars.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    if chars[i] == '\n' {
                        out.push('\n');
                    }
                    i += 1;
                }
            }
            out.push(' ');
        } else if c == 'r'
            && (next == Some('"') || next == Some('#'))
            && !chars[..i]
                .last()
                .is_some_and(|p| p.is_alphanumeric() || *p == '_')
        {
            // A raw string: r"…", r#"…"#, …
            let mut j = i + 1;
            let mut hashes = 0;
            while chars.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if chars.get(j) != Some(&'"') {
                out.push(c);
                i += 1;
                continue;
            }
            j += 1;
            loop {
                match chars.get(j) {
                    None => break,
                    Some('"') if (1..=hashes).all(|k| chars.get(j + k) == Some(&'#')) => {
                        j += 1 + hashes;
                        break;
                    }
                    Some('\n') => out.push('\n'),
                    _ => {}
                }
                j += 1;
            }
            out.push_str("\"\"");
            i = j;
        } else if c == '"' {
            i += 1;
            while i < chars.len() && chars[i] != '"' {
                if chars[i] == '\\' {
                    i += 1;
                }
                if chars.get(i) == Some(&'\n') {
                    out.push('\n');
                }
                i += 1;
            }
            i += 1;
            out.push_str("\"\"");
        } else if c == '\'' {
            // A char literal ('x', '\n', '\u{…}'), or else a lifetime.
            if next == Some('\\') {
                let mut j = i + 2;
                while j < chars.len() && chars[j] != '\'' {
                    j += 1;
                }
                i = j + 1;
                out.push_str("' '");
            } else if chars.get(i + 2) == Some(&'\'') {
                i += 3;
                out.push_str("' '");
            } else {
                out.push(c);
                i += 1;
            }
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

/// The code without its `#[cfg(test)] mod … { … }` blocks.
fn without_test_modules(code: &str) -> String {
    let mut out = String::new();
    let mut rest = code;
    while let Some(at) = rest.find("#[cfg(test)]") {
        out.push_str(&rest[..at]);
        let after = &rest[at + "#[cfg(test)]".len()..];
        let trimmed = after.trim_start();
        let is_inline_module = (trimmed.starts_with("mod ") || trimmed.starts_with("pub mod "))
            && trimmed
                .find(['{', ';'])
                .is_some_and(|k| trimmed.as_bytes()[k] == b'{');
        if !is_inline_module {
            out.push_str("#[cfg(test)]");
            rest = after;
            continue;
        }
        let open = after.find('{').expect("checked above");
        let mut depth = 0;
        let mut end = after.len();
        for (k, ch) in after[open..].char_indices() {
            match ch {
                '{' => depth += 1,
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        end = open + k + 1;
                        break;
                    }
                }
                _ => {}
            }
        }
        rest = &after[end..];
    }
    out.push_str(rest);
    out
}

fn is_ident_char(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// The paths of a `use` tree (`a::{b, c::{d, e}}` → `a::b`, `a::c::d`, `a::c::e`).
fn expand_use_tree(tree: &str) -> Vec<String> {
    let tree: String = tree.chars().filter(|c| !c.is_whitespace()).collect();
    let Some(open) = tree.find('{') else {
        return vec![tree];
    };
    let prefix = &tree[..open];
    let inner = tree[open + 1..]
        .strip_suffix('}')
        .unwrap_or(&tree[open + 1..]);
    let mut parts = Vec::new();
    let (mut depth, mut start) = (0, 0);
    for (k, ch) in inner.char_indices() {
        match ch {
            '{' => depth += 1,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                parts.push(&inner[start..k]);
                start = k + 1;
            }
            _ => {}
        }
    }
    parts.push(&inner[start..]);
    parts
        .into_iter()
        .filter(|p| !p.is_empty())
        .flat_map(expand_use_tree)
        .map(|p| format!("{prefix}{p}"))
        .collect()
}

/// Every path in the code that starts with `crate::` or `super::`: those of `use` items
/// expanded, and those written inline.
fn crate_paths(code: &str) -> Vec<String> {
    let mut paths = Vec::new();
    let mut inline = String::new();
    let mut rest = code;
    // The `use` items first, taken out of the code.
    loop {
        let found = rest.match_indices("use ").find(|(k, _)| {
            !rest[..*k].chars().next_back().is_some_and(is_ident_char)
                && rest[k + 4..]
                    .trim_start()
                    .starts_with(|c: char| is_ident_char(c) || c == '{' || c == ':')
        });
        let Some((at, _)) = found else {
            inline.push_str(rest);
            break;
        };
        inline.push_str(&rest[..at]);
        let end = rest[at..].find(';').map_or(rest.len(), |k| at + k);
        let tree = rest[at + 4..end].trim();
        let tree = tree.split(" as ").next().unwrap_or(tree);
        paths.extend(expand_use_tree(tree));
        rest = &rest[(end + 1).min(rest.len())..];
    }
    // Then the paths written in the code.
    let chars: Vec<char> = inline.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let starts_word = i == 0 || !is_ident_char(chars[i - 1]) && chars[i - 1] != ':';
        let word: String = chars[i..]
            .iter()
            .take_while(|c| is_ident_char(**c))
            .collect();
        if starts_word && (word == "crate" || word == "super") {
            let mut j = i;
            let mut path = String::new();
            loop {
                let segment: String = chars[j..]
                    .iter()
                    .take_while(|c| is_ident_char(**c))
                    .collect();
                if segment.is_empty() {
                    break;
                }
                path.push_str(&segment);
                j += segment.chars().count();
                if chars.get(j) == Some(&':') && chars.get(j + 1) == Some(&':') {
                    path.push_str("::");
                    j += 2;
                } else {
                    break;
                }
            }
            paths.push(path);
            i = j.max(i + 1);
        } else {
            i += word.chars().count().max(1);
        }
    }
    paths
}

/// The module of the crate a path leads to: the deepest one it names.
fn target_of(path: &str, from: &Module, modules: &BTreeSet<Module>) -> Option<Module> {
    let mut segments = path.split("::").filter(|s| !s.is_empty()).peekable();
    let mut at: Module = match segments.next()? {
        "crate" => Vec::new(),
        "super" => from[..from.len().checked_sub(1)?].to_vec(),
        _ => return None,
    };
    while segments.peek() == Some(&"super") {
        segments.next();
        at.pop();
    }
    for segment in segments {
        let mut deeper = at.clone();
        deeper.push(segment.to_owned());
        if !modules.contains(&deeper) {
            break;
        }
        at = deeper;
    }
    Some(at)
}

fn name(module: &Module) -> String {
    if module.is_empty() {
        "crate".into()
    } else {
        module.join("::")
    }
}

/// For each module of the library, the other modules of the crate it imports.
fn imports() -> BTreeMap<Module, BTreeSet<Module>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let files: Vec<(Module, PathBuf)> = files
        .into_iter()
        .filter(|f| f.file_name().is_some_and(|n| n != "main.rs"))
        .map(|f| (module_of(f.strip_prefix(&src).expect("below src")), f))
        .collect();
    let modules: BTreeSet<Module> = files.iter().map(|(m, _)| m.clone()).collect();
    let mut graph = BTreeMap::new();
    for (module, file) in &files {
        let text = std::fs::read_to_string(file).expect("a readable source file");
        let code = without_test_modules(&code_only(&text));
        let targets: BTreeSet<Module> = crate_paths(&code)
            .iter()
            .filter_map(|p| target_of(p, module, &modules))
            .filter(|t| t != module)
            .collect();
        graph.insert(module.clone(), targets);
    }
    graph
}

/// The pairs of modules that import each other.
fn circles(graph: &BTreeMap<Module, BTreeSet<Module>>) -> Vec<String> {
    let mut pairs = Vec::new();
    for (a, targets) in graph {
        for b in targets {
            if a < b && graph.get(b).is_some_and(|back| back.contains(a)) {
                pairs.push(format!("{} <-> {}", name(a), name(b)));
            }
        }
    }
    pairs
}

#[test]
fn no_two_modules_import_each_other() {
    let graph = imports();
    assert!(
        graph.len() > 20,
        "the scan found only {} modules under src/",
        graph.len()
    );
    let pairs = circles(&graph);
    assert!(
        pairs.is_empty(),
        "these modules import each other (move what they share into a module below both):\n  {}",
        pairs.join("\n  ")
    );
}

#[test]
fn the_scan_sees_imports_in_their_forms() {
    let from: Module = vec!["render".into(), "draw_data".into()];
    let modules: BTreeSet<Module> = [
        vec![],
        vec!["render".into()],
        vec!["render".into(), "draw_data".into()],
        vec!["render".into(), "draw_order".into()],
        vec!["scene".into()],
    ]
    .into_iter()
    .collect();
    let code = code_only(
        "use super::{draw_order::{self, Drawn}, Globals};\n\
         use crate::scene::{Cone, Scene};\n\
         // use crate::nowhere::Thing;\n\
         let s = \"crate::nowhere::X\"; let c = '\"';\n\
         fn f() -> super::draw_order::Drawn { crate::scene::build() }\n\
         #[cfg(test)]\nmod tests {\n    use super::*;\n    use crate::render::draw_order::X;\n}\n",
    );
    let targets: BTreeSet<String> = crate_paths(&without_test_modules(&code))
        .iter()
        .filter_map(|p| target_of(p, &from, &modules))
        .map(|m| name(&m))
        .collect();
    // Neither the comment, the string nor the tests' `crate::render::draw_order` counts.
    let expected: BTreeSet<String> = ["render::draw_order", "render", "scene"]
        .into_iter()
        .map(String::from)
        .collect();
    assert_eq!(targets, expected);
}
