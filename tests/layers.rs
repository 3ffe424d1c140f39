//! The structure stays as docs/architecture.md (section 2) draws it: no import cycle between the
//! files of `src/` (their tests included), and no import that points up the layers.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The layers, bottom first: a folder (or top-level file) may import only from lower layers and
/// from itself.
const LAYERS: [&[&str]; 7] = [
    &[
        "vk",
        "permutation",
        "heap",
        "progress",
        "provenance",
        "test_dir",
    ],
    &["model", "shaders", "gpu"],
    &["geometry", "surface"],
    &["formats"],
    &["render"],
    &["bench", "viewer", "fuzz_entry"],
    &["cli", "main", "lib"],
];

fn layer_of(part: &str) -> Option<usize> {
    LAYERS.iter().position(|layer| layer.contains(&part))
}

/// The Rust files under `dir`, relative to the crate, with their text.
fn rust_files(dir: &Path, files: &mut Vec<(PathBuf, String)>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, files);
        } else if path.extension().is_some_and(|e| e == "rs") {
            let text = std::fs::read_to_string(&path).unwrap();
            let relative = path.strip_prefix(env!("CARGO_MANIFEST_DIR")).unwrap();
            files.push((relative.to_path_buf(), text));
        }
    }
}

/// A file's module path: `src/formats/obj/mtl.rs` is `formats::obj::mtl`, a `mod.rs` its folder's.
fn module_of(file: &Path) -> Vec<String> {
    let mut parts: Vec<String> = file
        .strip_prefix("src")
        .unwrap()
        .with_extension("")
        .iter()
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    if parts
        .last()
        .is_some_and(|p| p == "mod" || p == "lib" || p == "main")
    {
        parts.pop();
    }
    parts
}

/// The file of the longest prefix of `path` that is a module among `files`.
fn resolve(path: &[String], files: &BTreeSet<PathBuf>) -> Option<PathBuf> {
    (1..=path.len()).rev().find_map(|n| {
        let base = Path::new("src").join(path[..n].join("/"));
        [base.with_extension("rs"), base.join("mod.rs")]
            .into_iter()
            .find(|f| files.contains(f))
    })
}

/// The paths a line names through `crate::` or `super::`, as module paths from the crate's root,
/// with one level of `{a, b::c}` groups expanded. `module` is where `super` starts from.
fn named_paths(line: &str, module: &[String]) -> Vec<Vec<String>> {
    let mut found = Vec::new();
    for (at, _) in line.match_indices("::") {
        let before = &line[..at];
        let start = before.trim_end_matches(|c: char| c.is_alphanumeric() || c == '_');
        let head = &before[start.len()..];
        if (head != "crate" && head != "super") || start.ends_with("::") {
            continue;
        }
        let mut base: Vec<String> = if head == "crate" {
            Vec::new()
        } else {
            module.to_vec()
        };
        if head == "super" {
            base.pop();
        }
        let rest = &line[at + 2..];
        let mut segments = Vec::new();
        let mut text = rest;
        loop {
            let end = text
                .find(|c: char| !(c.is_alphanumeric() || c == '_'))
                .unwrap_or(text.len());
            let word = &text[..end];
            if word.is_empty() {
                break;
            }
            if word == "super" && segments.is_empty() {
                base.pop();
            } else {
                segments.push(word.to_string());
            }
            text = &text[end..];
            match text.strip_prefix("::") {
                Some(next) => text = next,
                None => break,
            }
        }
        let mut path = base.clone();
        path.extend(segments);
        if let Some(group) = text.strip_prefix('{') {
            let group = group.split('}').next().unwrap_or("");
            for item in group.split(',') {
                let first = item.trim().split("::").next().unwrap_or("").trim();
                if !first.is_empty() && first != "self" {
                    let mut each = path.clone();
                    each.push(first.to_string());
                    found.push(each);
                }
            }
        }
        found.push(path);
    }
    found
}

/// Which file imports which: every `crate::`/`super::` path resolved to the file that holds it.
/// Inside a `mod tests` block `super` is the file's own module.
fn import_graph(files: &[(PathBuf, String)]) -> BTreeMap<PathBuf, BTreeSet<PathBuf>> {
    let known: BTreeSet<PathBuf> = files.iter().map(|(p, _)| p.clone()).collect();
    let mut graph = BTreeMap::new();
    for (file, text) in files {
        let module = module_of(file);
        let mut inner = module.clone();
        inner.push("tests".into());
        let mut imports = BTreeSet::new();
        let mut in_tests = false;
        for line in text.lines() {
            let code = line.split("//").next().unwrap_or("");
            in_tests |= code.trim_start().starts_with("mod tests {");
            let from = if in_tests { &inner } else { &module };
            for path in named_paths(code, from) {
                if let Some(target) = resolve(&path, &known).filter(|t| t != file) {
                    imports.insert(target);
                }
            }
        }
        graph.insert(file.clone(), imports);
    }
    graph
}

/// The groups of files that import each other round a cycle (strongly connected, more than one).
fn cycles(graph: &BTreeMap<PathBuf, BTreeSet<PathBuf>>) -> Vec<Vec<PathBuf>> {
    let reaches = |from: &PathBuf| {
        let mut seen = BTreeSet::new();
        let mut stack = vec![from.clone()];
        while let Some(f) = stack.pop() {
            for next in graph.get(&f).into_iter().flatten() {
                if seen.insert(next.clone()) {
                    stack.push(next.clone());
                }
            }
        }
        seen
    };
    let reach: BTreeMap<&PathBuf, BTreeSet<PathBuf>> =
        graph.keys().map(|f| (f, reaches(f))).collect();
    let mut groups: Vec<Vec<PathBuf>> = Vec::new();
    for (file, from_it) in &reach {
        if !from_it.contains(*file) || groups.iter().any(|g| g.contains(file)) {
            continue;
        }
        let group: Vec<PathBuf> = from_it
            .iter()
            .filter(|other| reach[other].contains(*file))
            .cloned()
            .collect();
        groups.push(group);
    }
    groups
}

/// The top-level part a file belongs to: its folder under `src/`, or its own name.
fn part_of(file: &Path) -> String {
    let inside = file.strip_prefix("src").unwrap();
    let first = inside.iter().next().unwrap().to_string_lossy();
    first.trim_end_matches(".rs").to_string()
}

fn source() -> Vec<(PathBuf, String)> {
    let mut files = Vec::new();
    rust_files(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut files,
    );
    assert!(files.len() > 50, "the sources of src/");
    files
}

#[test]
fn no_file_of_src_imports_itself_round_a_cycle() {
    let found = cycles(&import_graph(&source()));
    let text: Vec<String> = found
        .iter()
        .map(|g| {
            g.iter()
                .map(|f| f.display().to_string())
                .collect::<Vec<_>>()
                .join(" <-> ")
        })
        .collect();
    assert!(found.is_empty(), "import cycles:\n{}", text.join("\n"));
}

#[test]
fn every_import_points_down_the_layers() {
    let mut wrong = Vec::new();
    for (file, imports) in import_graph(&source()) {
        let from = part_of(&file);
        let from_layer = layer_of(&from).unwrap_or_else(|| panic!("{from} is in no layer"));
        for target in imports {
            let to = part_of(&target);
            let to_layer = layer_of(&to).unwrap_or_else(|| panic!("{to} is in no layer"));
            if to != from && to_layer >= from_layer {
                wrong.push(format!("{} imports {}", file.display(), target.display()));
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "imports that point up or across the layers:\n{}",
        wrong.join("\n")
    );
}

#[test]
fn the_checks_see_cycles_groups_and_tests_modules() {
    let files: Vec<(PathBuf, String)> = [
        ("src/a/mod.rs", "use crate::a::{b::Thing, c};\n"),
        ("src/a/b.rs", "fn f() { super::c::g() }\n"),
        (
            "src/a/c.rs",
            "use super::b;\nmod tests {\n    use super::*;\n}\n",
        ),
        ("src/d.rs", "// use crate::a::b;\nfn h() {}\n"),
    ]
    .map(|(p, t)| (PathBuf::from(p), t.to_string()))
    .to_vec();
    let graph = import_graph(&files);
    let names = |f: &str| -> Vec<String> {
        graph[&PathBuf::from(f)]
            .iter()
            .map(|p| p.display().to_string())
            .collect()
    };
    assert_eq!(names("src/a/mod.rs"), ["src/a/b.rs", "src/a/c.rs"]);
    assert_eq!(names("src/a/b.rs"), ["src/a/c.rs"]);
    assert_eq!(
        names("src/a/c.rs"),
        ["src/a/b.rs"],
        "super in tests is the file itself"
    );
    assert!(names("src/d.rs").is_empty(), "comments import nothing");
    let found = cycles(&graph);
    assert_eq!(
        found,
        [vec![
            PathBuf::from("src/a/b.rs"),
            PathBuf::from("src/a/c.rs")
        ]]
    );
}
