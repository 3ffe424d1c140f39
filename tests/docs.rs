//! The documentation holds to the project's rules, checked on every tracked file:
//! - it speaks of the present: no work sessions, rounds or stops of work, issue numbers or dates
//!   (the generated files in docs/results/ carry their own stamp and may hold a date);
//! - every file it cites exists in the repository, and it cites none outside it;
//! - every `tmtechs ...` or `cargo run -- ...` command in README.md and docs/ parses with the
//!   command line's own grammar and names only input files that exist.

use clap::Parser;
use std::path::{Path, PathBuf};
use tmtechs::cli::Cli;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The tracked text files, relative to the crate, without third-party assets, fuzz inputs and
/// the lock file.
fn tracked_text_files() -> Vec<(PathBuf, String)> {
    let output = std::process::Command::new("git")
        .args(["ls-files", "-z"])
        .current_dir(root())
        .output()
        .expect("git runs in the checkout");
    assert!(
        output.status.success(),
        "git ls-files fails in {}",
        root().display()
    );
    String::from_utf8(output.stdout)
        .unwrap()
        .split('\0')
        .filter(|p| !p.is_empty())
        .filter(|p| !p.starts_with("assets/") || *p == "assets/README.md")
        .filter(|p| !p.starts_with("tests/fuzz/") && *p != "Cargo.lock")
        .filter(|p| *p != "tests/docs.rs")
        .filter_map(|p| {
            let text = std::fs::read_to_string(root().join(p)).ok()?;
            Some((PathBuf::from(p), text))
        })
        .collect()
}

/// Lowercase words of `line`, split at everything but letters, digits and `#`.
fn words(line: &str) -> Vec<String> {
    line.split(|c: char| !(c.is_alphanumeric() || c == '#'))
        .filter(|w| !w.is_empty())
        .map(str::to_lowercase)
        .collect()
}

fn is_number(word: &str) -> bool {
    let word = word.trim_start_matches('#');
    !word.is_empty() && word.chars().all(|c| c.is_ascii_digit())
}

/// What in `line` tells of the work's history rather than the product, if anything.
fn history_in(line: &str, markdown: bool) -> Option<String> {
    let words = words(line);
    for (i, word) in words.iter().enumerate() {
        let next = words.get(i + 1).map(String::as_str).unwrap_or("");
        let after = words.get(i + 2).map(String::as_str).unwrap_or("");
        let found = match word.as_str() {
            "session" | "sessions" => Some(word.clone()),
            "issue" | "issues" if is_number(next) => Some(format!("{word} {next}")),
            "round" | "rounds" if next == "of" && after == "work" => Some("round of work".into()),
            "round" | "stop" | "step" if is_number(next) && next.starts_with('#') => {
                Some(format!("{word} {next}"))
            }
            "stop" if is_number(next) => Some(format!("stop {next}")),
            "design" if next == "section" || next == "md" => Some(format!("design {next}")),
            "previously" | "formerly" => Some(word.clone()),
            "no" if next == "longer" => Some("no longer".into()),
            w if markdown && w.starts_with('#') && is_number(w) => Some(w.to_string()),
            _ => None,
        };
        if found.is_some() {
            return found;
        }
    }
    None
}

/// An ISO date (`2026-12-22`) in `line`.
fn date_in(line: &str) -> Option<String> {
    let b = line.as_bytes();
    (0..b.len().saturating_sub(9)).find_map(|i| {
        let s = &b[i..i + 10];
        let digits = |r: std::ops::Range<usize>| r.into_iter().all(|k| s[k].is_ascii_digit());
        let shape = digits(0..4) && s[4] == b'-' && digits(5..7) && s[7] == b'-' && digits(8..10);
        let alone = i + 10 == b.len() || !b[i + 10].is_ascii_digit();
        (shape && alone && (i == 0 || !b[i - 1].is_ascii_digit()))
            .then(|| line[i..i + 10].to_string())
    })
}

#[test]
fn tracked_files_speak_of_the_present() {
    let mut found = Vec::new();
    for (path, text) in tracked_text_files() {
        let markdown = path.extension().is_some_and(|e| e == "md");
        let dated = markdown && !path.starts_with("docs/results");
        for (n, line) in text.lines().enumerate() {
            let what =
                history_in(line, markdown).or_else(|| dated.then(|| date_in(line)).flatten());
            if let Some(what) = what {
                found.push(format!(
                    "{}:{}: `{what}` in: {}",
                    path.display(),
                    n + 1,
                    line.trim()
                ));
            }
        }
    }
    assert!(
        found.is_empty(),
        "history in tracked files:\n{}",
        found.join("\n")
    );
}

#[test]
fn history_check_catches_what_it_means_to() {
    // Each phrase is joined from two halves, so that this file states none of them itself.
    for [a, b] in [
        ["as ses", "sion 13 measured"],
        ["see iss", "ue 9"],
        ["in the last round of ", "work"],
        ["DESI", "GN section 5"],
        ["it no lon", "ger counts"],
        ["st", "op 24 landed"],
    ] {
        let line = format!("{a}{b}");
        assert!(history_in(&line, false).is_some(), "{line}");
    }
    assert_eq!(history_in("fixed in #12", true), Some("#12".into()));
    for line in [
        "timed in interleaved rounds",
        "the design of the hierarchy",
        "stops after maxmip_iterations",
        "#version 450",
    ] {
        assert_eq!(history_in(line, false), None, "{line}");
    }
    assert_eq!(date_in("on 2026-12-21 it took"), Some("2026-12-21".into()));
    assert_eq!(date_in("0,0.55,1.3 and 12345-67-890"), None);
}

/// The folders and root files a citation of a repository file starts with.
const TOP_LEVEL: [&str; 12] = [
    "src/", "glsl/", "docs/", "tests/", "scenes/", "scripts/", "assets/", "benches/", "fuzz/",
    "build/", ".ci/", "target/",
];

/// Whether a path's missing part is a placeholder (`tests/fuzz/TARGET/`, `docs/images/T.png`)
/// rather than a file name.
fn is_placeholder(path: &str) -> bool {
    path.split('/').any(|segment| {
        let stem = segment.split('.').next().unwrap_or("");
        !stem.is_empty() && stem.chars().all(|c| c.is_ascii_uppercase() || c == '_')
    }) || path.contains(['*', '{', '<', '$'])
}

/// The part of `line` that is prose: all of it in markdown and XML, the comment in code (after
/// `//` in Rust and GLSL, after `#` in shell, Python, TOML and the Makefile).
fn prose<'a>(file: &Path, line: &'a str) -> &'a str {
    let extension = file.extension().and_then(|e| e.to_str()).unwrap_or("");
    let marker = match extension {
        "md" | "xml" | "txt" | "" if !file.ends_with("Makefile") && !file.starts_with(".ci") => {
            return line
        }
        "rs" | "glsl" | "vert" | "frag" | "tesc" | "tese" => "//",
        _ => "#",
    };
    line.find(marker).map_or("", |at| &line[at..])
}

/// The repository paths `line` cites: markdown link targets (relative to the file's folder) and
/// words that start with a top-level folder (relative to the crate), in the line's prose.
fn citations(file: &Path, line: &str) -> Vec<PathBuf> {
    let mut cited = Vec::new();
    let folder = file.parent().unwrap_or(Path::new(""));
    let line = prose(file, line);
    let markdown = file.extension().is_some_and(|e| e == "md");
    for link in line.split("](").skip(1).filter(|_| markdown) {
        let target = link.split([')', ' ', '#']).next().unwrap_or("");
        if !target.is_empty() && !target.contains("://") && !target.starts_with("mailto:") {
            cited.push(folder.join(target));
        }
    }
    let delimiters = |c: char| c.is_whitespace() || "`'\"()[],;:=<>|".contains(c);
    for word in line.split(delimiters) {
        let word = word.trim_end_matches(['.', '!', '?']);
        let cites = TOP_LEVEL.iter().any(|top| word.starts_with(top));
        if cites && !word.starts_with("target/") {
            cited.push(PathBuf::from(word));
        }
    }
    cited.sort();
    cited.dedup();
    cited
}

/// `path` relative to the crate with `..` and `.` resolved lexically; `None` if it leaves it.
fn normalise(path: &Path) -> Option<PathBuf> {
    let mut parts: Vec<&std::ffi::OsStr> = Vec::new();
    for component in path.components() {
        match component {
            std::path::Component::ParentDir => {
                parts.pop()?;
            }
            std::path::Component::Normal(p) => parts.push(p),
            _ => {}
        }
    }
    Some(parts.iter().collect())
}

/// Whether a script of the repository writes `path` (a generated file under docs/results/ that a
/// fresh clone may not have yet).
fn written_by_a_script(path: &Path, files: &[(PathBuf, String)]) -> bool {
    let path = path.display().to_string();
    path.starts_with("docs/results/")
        && files
            .iter()
            .any(|(p, text)| p.starts_with("scripts") && text.contains(&path))
}

/// Files outside the repository that nothing in it may cite: the seed design and the planning
/// notes beside the checkout, each joined from two halves so that this file cites neither.
const OUTSIDE: [[&str; 2]; 2] = [["DESIGN", ".md"], ["shared/", "notes"]];

#[test]
fn cited_files_exist_in_the_repository() {
    let mut missing = Vec::new();
    let files = tracked_text_files();
    for (path, text) in &files {
        for (n, line) in text.lines().enumerate() {
            if OUTSIDE
                .iter()
                .any(|[a, b]| line.contains(&format!("{a}{b}")))
            {
                missing.push(format!(
                    "{}:{}: cites a file outside the repository",
                    path.display(),
                    n + 1
                ));
            }
            for cited in citations(path, line) {
                let text = cited.display().to_string();
                let normalised = normalise(&cited);
                let exists = normalised
                    .as_ref()
                    .is_some_and(|p| root().join(p).exists() || written_by_a_script(p, &files));
                // Sponza and the glTF samples are third-party data kept out of the repository.
                let outside = text.contains("/sponza") || text.contains("/gltf-samples");
                if !exists && !is_placeholder(&text) && !outside {
                    missing.push(format!(
                        "{}:{}: `{text}` does not exist",
                        path.display(),
                        n + 1
                    ));
                }
            }
        }
    }
    assert!(
        missing.is_empty(),
        "cited files missing:\n{}",
        missing.join("\n")
    );
}

/// The documentation files whose commands must run as written.
fn documentation() -> Vec<(PathBuf, String)> {
    tracked_text_files()
        .into_iter()
        .filter(|(p, _)| p == Path::new("README.md") || p.starts_with("docs"))
        .filter(|(p, _)| p.extension().is_some_and(|e| e == "md"))
        .collect()
}

/// The `tmtechs` commands of a markdown text, each with its line: the lines of code blocks
/// (joined over a trailing `\`, without a trailing `# comment`) and inline code spans, that start
/// with `tmtechs`, `cargo run --` or `xvfb-run` before either.
fn commands(text: &str) -> Vec<(usize, String)> {
    let mut found = Vec::new();
    let mut in_block = false;
    let mut pending: Option<(usize, String)> = None;
    for (n, line) in text.lines().enumerate() {
        if line.trim_start().starts_with("```") {
            in_block = !in_block;
            continue;
        }
        if in_block {
            let (start, so_far) = pending.take().unwrap_or((n + 1, String::new()));
            let joined = format!("{so_far} {}", line.trim());
            if let Some(rest) = joined.trim_end().strip_suffix('\\') {
                pending = Some((start, rest.to_string()));
            } else {
                let command = strip_comment(&joined);
                if as_tmtechs_args(&command).is_some() {
                    found.push((start, command));
                }
            }
            continue;
        }
        for (i, span) in line.split('`').enumerate() {
            if i % 2 == 1 && as_tmtechs_args(span).is_some() {
                found.push((n + 1, span.to_string()));
            }
        }
    }
    found
}

/// The line up to a `#` that starts a shell comment (after a space, outside quotes).
fn strip_comment(line: &str) -> String {
    let mut quote = None;
    let mut previous = ' ';
    for (i, c) in line.char_indices() {
        match (quote, c) {
            (None, '\'' | '"') => quote = Some(c),
            (Some(q), c) if c == q => quote = None,
            (None, '#') if previous.is_whitespace() => return line[..i].trim().to_string(),
            _ => {}
        }
        previous = c;
    }
    line.trim().to_string()
}

/// A command's arguments after the program, if it runs tmtechs.
fn as_tmtechs_args(command: &str) -> Option<Vec<String>> {
    let words = shlex::split(command.trim())?;
    let mut words = words.as_slice();
    if words.first().is_some_and(|w| w == "xvfb-run") {
        words = &words[1..];
    }
    match words {
        [program, rest @ ..] if program == "tmtechs" => Some(rest.to_vec()),
        [cargo, run, dashes, rest @ ..] if cargo == "cargo" && run == "run" && dashes == "--" => {
            Some(rest.to_vec())
        }
        _ => None,
    }
}

/// The options whose value is a file the command writes.
const OUTPUTS: [&str; 5] = [
    "--out",
    "--uv-out",
    "--error-out",
    "--screenshot",
    "--memory-log",
];

/// The input files `args` name: values with a `/` or a file extension, except outputs, `--set`
/// values and views; `--textures` parts and `--at` scene loads included.
fn inputs(args: &[String]) -> Vec<String> {
    let mut files = Vec::new();
    let mut previous = "";
    for arg in args {
        let (option, value) = match arg.split_once('=') {
            Some((o, v)) if o.starts_with("--") => (o, v),
            _ if arg.starts_with("--") => {
                previous = arg;
                continue;
            }
            _ => (previous, arg.as_str()),
        };
        previous = "";
        let parts: Vec<&str> = match option {
            o if OUTPUTS.contains(&o)
                || ["--set", "--views", "--budget", "--max-over"].contains(&o) =>
            {
                vec![]
            }
            "--at" => value
                .split_once(":scene=")
                .map(|(_, f)| vec![f])
                .unwrap_or_default(),
            // A set's `:bc` variant names the same file.
            "--textures" => value
                .split(',')
                .map(|p| p.strip_suffix(":bc").unwrap_or(p))
                .collect(),
            _ => vec![value],
        };
        let file_like = |p: &&str| p.contains('/') || Path::new(p).extension().is_some();
        files.extend(parts.into_iter().filter(file_like).map(String::from));
    }
    files
}

#[test]
fn documented_commands_parse_and_name_files_that_exist() {
    let mut wrong = Vec::new();
    let mut count = 0;
    for (path, text) in documentation() {
        for (line, command) in commands(&text) {
            count += 1;
            let args = as_tmtechs_args(&command).unwrap();
            let at = format!("{}:{line}: `{command}`", path.display());
            let parsed =
                Cli::try_parse_from(std::iter::once("tmtechs".to_string()).chain(args.clone()));
            match parsed {
                Err(e)
                    if !matches!(
                        e.kind(),
                        clap::error::ErrorKind::DisplayHelp
                            | clap::error::ErrorKind::DisplayVersion
                    ) =>
                {
                    let first = e.to_string().lines().next().unwrap_or("").to_string();
                    wrong.push(format!("{at}: {first}"));
                }
                _ => {}
            }
            for file in inputs(&args) {
                if !root().join(&file).exists() {
                    wrong.push(format!("{at}: `{file}` does not exist"));
                }
            }
        }
    }
    assert!(
        count >= 20,
        "only {count} commands found in README.md and docs/"
    );
    assert!(
        wrong.is_empty(),
        "documented commands that do not run as written:\n{}",
        wrong.join("\n")
    );
}

#[test]
fn command_extraction_reads_blocks_spans_and_continuations() {
    let text = "Run `tmtechs list presets` or:\n```sh\ncargo run -- bench --textures spikes \\\n    --quick   # a comment\nmake test\n```\n";
    let found = commands(text);
    assert_eq!(found.len(), 2, "{found:?}");
    assert_eq!(found[1].0, 3);
    let args = as_tmtechs_args(&found[1].1).unwrap();
    assert_eq!(args, ["bench", "--textures", "spikes", "--quick"]);
    let args: Vec<String> = [
        "render",
        "--scene",
        "scenes/frog.xml",
        "--out",
        "x/y.png",
        "--set",
        "a=b/c",
        "--textures",
        "bricks,scenes/g.xml",
    ]
    .map(String::from)
    .to_vec();
    assert_eq!(inputs(&args), ["scenes/frog.xml", "scenes/g.xml"]);
}
