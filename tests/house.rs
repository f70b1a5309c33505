//! The house rules, checked on the source: no file of src/ over 800 lines, no function over
//! 120 (counted from its `fn` line to its closing brace, strings and comments skipped).

use std::path::{Path, PathBuf};

const MAX_FILE_LINES: usize = 800;
const MAX_FN_LINES: usize = 120;

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The line's code without string and char literals or a trailing `//` comment.
fn code_of(line: &str) -> String {
    let mut out = String::new();
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' => {
                while let Some(d) = chars.next() {
                    if d == '\\' {
                        chars.next();
                    } else if d == '"' {
                        break;
                    }
                }
            }
            '\'' if chars.clone().nth(1) == Some('\'') => {
                chars.next();
                chars.next();
            }
            '/' if chars.peek() == Some(&'/') => break,
            _ => out.push(c),
        }
    }
    out
}

/// Functions longer than `max` lines in `text`: (name, first line, length).
fn long_functions(text: &str, max: usize) -> Vec<(String, usize, usize)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let t = line.trim_start();
        let Some(at) = t.find("fn ") else { continue };
        let before = &t[..at];
        let is_fn = before
            .split_whitespace()
            .all(|w| w.starts_with("pub") || matches!(w, "const" | "async" | "unsafe"));
        if !is_fn || t.trim_end().ends_with(';') {
            continue;
        }
        let name: String = t[at + 3..]
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        let (mut depth, mut started) = (0i64, false);
        for (j, l) in lines.iter().enumerate().skip(i) {
            for c in code_of(l).chars() {
                match c {
                    '{' => {
                        depth += 1;
                        started = true;
                    }
                    '}' => depth -= 1,
                    _ => {}
                }
            }
            if started && depth <= 0 {
                if j - i + 1 > max {
                    out.push((name.clone(), i + 1, j - i + 1));
                }
                break;
            }
        }
    }
    out
}

/// Test files too: none over 800 lines (a long one is split by concern, its helpers in
/// tests/common/ or the first half's `pub(crate)` items).
#[test]
fn no_test_file_over_800_lines() {
    let mut files = Vec::new();
    rust_files(&crate::common::root().join("tests"), &mut files);
    assert!(files.len() > 20);
    let long: Vec<String> = files
        .iter()
        .filter(|f| !f.components().any(|c| c.as_os_str() == "fuzz"))
        .filter_map(|f| {
            let n = std::fs::read_to_string(f).unwrap().lines().count();
            (n > MAX_FILE_LINES).then(|| format!("{}: {n} lines", f.display()))
        })
        .collect();
    assert!(long.is_empty(), "long test files:\n{}", long.join("\n"));
}

#[test]
fn no_file_over_800_lines_and_no_function_over_120() {
    let mut files = Vec::new();
    rust_files(&crate::common::root().join("src"), &mut files);
    files.sort();
    let mut broken = Vec::new();
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        let rel = f
            .strip_prefix(crate::common::root())
            .unwrap()
            .display()
            .to_string();
        let n = text.lines().count();
        if n > MAX_FILE_LINES {
            broken.push(format!("{rel}: {n} lines"));
        }
        for (name, line, len) in long_functions(&text, MAX_FN_LINES) {
            broken.push(format!("{rel}:{line}: fn {name} is {len} lines"));
        }
    }
    assert!(
        broken.is_empty(),
        "house rules broken:\n{}",
        broken.join("\n")
    );
}

#[test]
fn the_counter_sees_a_long_function() {
    let body = "    let x = 1;\n".repeat(130);
    let text = format!("pub(crate) fn big() {{\n{body}}}\nfn small() {{ \"}}\"; }}\n");
    let found = long_functions(&text, MAX_FN_LINES);
    assert_eq!(found, vec![("big".to_string(), 1, 132)]);
}

/// The packages `name` depends on in Cargo.lock, transitively.
fn locked_dependencies(lock: &str, name: &str) -> std::collections::BTreeSet<String> {
    let mut deps: std::collections::HashMap<String, Vec<String>> = Default::default();
    for package in lock.split("[[package]]").skip(1) {
        let field = |key: &str| {
            package
                .lines()
                .find_map(|l| l.strip_prefix(&format!("{key} = \"")))
                .map(|v| v.trim_end_matches('"').to_string())
        };
        let Some(n) = field("name") else { continue };
        let list = package
            .split("dependencies = [")
            .nth(1)
            .map_or(Vec::new(), |d| {
                d.split(']')
                    .next()
                    .unwrap_or("")
                    .lines()
                    .filter_map(|l| {
                        l.trim()
                            .trim_end_matches(',')
                            .trim_matches('"')
                            .split(' ')
                            .next()
                            .map(str::to_string)
                    })
                    .filter(|s| !s.is_empty())
                    .collect()
            });
        deps.entry(n).or_default().extend(list);
    }
    let mut seen = std::collections::BTreeSet::new();
    let mut todo = vec![name.to_string()];
    while let Some(n) = todo.pop() {
        for d in deps.get(&n).into_iter().flatten() {
            if seen.insert(d.clone()) {
                todo.push(d.clone());
            }
        }
    }
    seen
}

/// The library does not depend on PyO3: only the binding crate (python/) does.
#[test]
fn the_library_is_free_of_pyo3() {
    let lock = std::fs::read_to_string(crate::common::root().join("Cargo.lock")).unwrap();
    let library = locked_dependencies(&lock, "splinefig");
    assert!(
        library.contains("tiny-skia") && library.contains("png"),
        "the walk finds the library's dependencies"
    );
    for binding in ["pyo3", "numpy", "pyo3-ffi"] {
        assert!(!library.contains(binding), "splinefig depends on {binding}");
    }
    assert!(locked_dependencies(&lock, "splinefig-python").contains("pyo3"));
}

/// `cargo tree` of the library's normal dependencies, one crate per line, with `extra`
/// flags.
fn cargo_tree(extra: &[&str]) -> String {
    let out = std::process::Command::new(env!("CARGO"))
        .args([
            "tree",
            "--offline",
            "-e",
            "normal",
            "-p",
            "splinefig",
            "--prefix",
            "none",
        ])
        .args(extra)
        .current_dir(crate::common::root())
        .output()
        .expect("cargo tree runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// A program that depends on the library alone (`default-features = false`) compiles none
/// of the command's crates nor resvg: the CLI is the `cli` feature, SVG drawing for
/// comparisons the `vector-diff` feature. (`.ci/run` also builds the library so.)
#[test]
fn the_library_alone_depends_on_no_cli_crate_and_no_resvg() {
    let tree = cargo_tree(&["--no-default-features"]);
    let names: Vec<&str> = tree
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    assert!(names.contains(&"tiny-skia"), "{tree}");
    for cli_only in [
        "clap",
        "clap_complete",
        "clap_mangen",
        "indicatif",
        "console",
        "ctrlc",
        "anyhow",
        "resvg",
        "usvg",
    ] {
        assert!(!names.contains(&cli_only), "{cli_only} in:\n{tree}");
    }
    // With the defaults, the command's crates are there (the test can fail).
    let tree = cargo_tree(&[]);
    assert!(tree.lines().any(|l| l.starts_with("clap ")), "{tree}");
}

/// The README is for users: at most 350 lines, and every page the rest moved to (docs/,
/// python/README.md, benches/README.md, ARCHITECTURE.md, CONTRIBUTING.md, CHANGELOG.md)
/// exists and is linked from it.
#[test]
fn the_readme_is_short_and_links_every_moved_page() {
    let root = crate::common::root();
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let lines = readme.lines().count();
    assert!(lines <= 350, "README.md has {lines} lines");
    let mut pages: Vec<String> = std::fs::read_dir(root.join("docs"))
        .unwrap()
        .map(|e| format!("docs/{}", e.unwrap().file_name().to_string_lossy()))
        .filter(|p| p.ends_with(".md"))
        .collect();
    pages.sort();
    assert!(pages.len() >= 8, "{pages:?}");
    for fixed in [
        "python/README.md",
        "benches/README.md",
        "ARCHITECTURE.md",
        "CONTRIBUTING.md",
        "CHANGELOG.md",
        "LICENSE-MIT",
        "LICENSE-APACHE",
    ] {
        pages.push(fixed.to_string());
    }
    for page in pages {
        assert!(root.join(&page).is_file(), "{page} is missing");
        assert!(
            readme.contains(&format!("]({page})")),
            "README.md does not link {page}"
        );
    }
}

/// The crate root lists the stages (and a few private ground-floor modules), nothing else:
/// a new root module is a decision, made here. The small utilities live in `util/`.
#[test]
fn the_root_lists_the_stages_only() {
    let lib = std::fs::read_to_string(crate::common::root().join("src/lib.rs")).unwrap();
    let mut roots: Vec<&str> = lib
        .lines()
        .filter_map(|l| {
            let l = l.trim_start();
            let l = l.strip_prefix("pub ").unwrap_or(l);
            l.strip_prefix("mod ")?.strip_suffix(';')
        })
        .collect();
    roots.sort_unstable();
    let allowed = [
        // the stages, in the flow's order
        "input",
        "spline",
        "fit",
        "flatten",
        "view",
        "axes",
        "style",
        "options",
        "text",
        "scene",
        "display",
        "render",
        "image",
        "figure",
        "panels",
        "diff",
        "golden",
        "suite",
        "batch",
        "report",
        "explain",
        "cli",
        // private ground floor and the hidden utilities
        "error",
        "point",
        "paint",
        "cubic",
        "outline",
        "encoding",
        "util",
        "test_util",
    ];
    for r in &roots {
        assert!(
            allowed.contains(r),
            "src/lib.rs declares `mod {r}`: not a stage (put a utility in util/)"
        );
    }
    for gone in [
        "escape",
        "output",
        "walk",
        "timing",
        "limits",
        "builder",
        "pipeline",
        "time_axis",
    ] {
        assert!(!roots.contains(&gone), "`{gone}` is back at the root");
    }
}

/// The code of a source file above its test module (`#[cfg(test)] mod tests`), where a test
/// may build what it checks from any layer.
fn code_above_tests(text: &str) -> &str {
    text.find("#[cfg(test)]\nmod tests")
        .map_or(text, |at| &text[..at])
}

/// Every file of `src/<module>` (a folder or a file) that names `crate::<forbidden>` in its
/// code, with the line.
fn imports_of(module: &str, forbidden: &str) -> (usize, Vec<String>) {
    let src = crate::common::root().join("src");
    let mut files = Vec::new();
    if src.join(module).is_dir() {
        rust_files(&src.join(module), &mut files);
    } else {
        files.push(src.join(format!("{module}.rs")));
    }
    let needle = format!("crate::{forbidden}");
    let mut found = Vec::new();
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        for (n, line) in code_above_tests(&text).lines().enumerate() {
            let code = code_of(line);
            let hit = code.find(&needle).is_some_and(|at| {
                let after = code[at + needle.len()..].chars().next();
                !after.is_some_and(|c| c.is_alphanumeric() || c == '_')
            });
            if hit {
                found.push(format!("{}:{}: {}", f.display(), n + 1, line.trim()));
            }
        }
    }
    (files.len(), found)
}

/// The layers run one way (the flow's order in ARCHITECTURE.md): the scene does not know
/// the display list built from it, the splines do not know the reader (file-level fitting
/// is `fit`, above both), and the backends draw the display list with the paint values,
/// never reading the option table.
#[test]
fn the_layers_run_one_way() {
    for (module, forbidden, min_files) in [
        ("scene", "display", 5),
        ("spline", "input", 4),
        ("spline", "fit", 4),
        ("render", "style", 5),
        ("render", "scene", 5),
        ("render", "options", 5),
        ("paint", "style", 1),
        ("input", "spline", 5),
        ("input", "fit", 5),
        ("fit", "style", 2),
        ("fit", "scene", 2),
    ] {
        let (files, found) = imports_of(module, forbidden);
        assert!(files >= min_files, "src/{module} has {files} files");
        assert!(
            found.is_empty(),
            "src/{module} imports crate::{forbidden}:\n{}",
            found.join("\n")
        );
    }
}

#[test]
fn the_import_check_sees_an_import_and_skips_tests_and_comments() {
    let text = "use crate::style::Color;\n// crate::input\n#[cfg(test)]\nmod tests { use crate::input; }\n";
    let above = code_above_tests(text);
    assert!(above.contains("crate::style"));
    assert!(!above.contains("mod tests"));
    assert!(code_of("// crate::input").trim().is_empty());
}

/// One module-file convention: a module with submodules is `name/mod.rs`, never `name.rs`
/// beside a `name/` folder.
#[test]
fn modules_with_submodules_are_folders_with_mod_rs() {
    fn walk(dir: &Path, out: &mut Vec<String>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                if path.with_extension("rs").is_file() {
                    out.push(path.with_extension("rs").display().to_string());
                }
                walk(&path, out);
            }
        }
    }
    let mut mixed = Vec::new();
    walk(&crate::common::root().join("src"), &mut mixed);
    assert!(mixed.is_empty(), "name.rs beside name/: {mixed:?}");
}

/// Explicit imports: a file shows what it uses. Only test modules (`mod tests`, indented,
/// or a `tests.rs` file) may take their parent's items with `use super::*`.
#[test]
fn no_glob_imports_of_the_parent_outside_tests() {
    let mut files = Vec::new();
    rust_files(&crate::common::root().join("src"), &mut files);
    let globbing: Vec<String> = files
        .iter()
        .filter(|f| f.file_name().is_some_and(|n| n != "tests.rs"))
        .filter(|f| {
            std::fs::read_to_string(f)
                .unwrap()
                .lines()
                .any(|l| l == "use super::*;")
        })
        .map(|f| f.display().to_string())
        .collect();
    assert!(globbing.is_empty(), "use super::* in {globbing:?}");
}

/// The command's value enums are the library's (they derive clap's `ValueEnum` under the
/// `cli` feature): an enum of its own only where the command has a value the library has
/// no variant for (`--delimiter auto`, `--bc clamped` without its tangents, `explain
/// --coord all`, the diff report's text or JSON).
#[test]
fn the_command_mirrors_no_library_enum() {
    let mut files = Vec::new();
    rust_files(&crate::common::root().join("src/cli"), &mut files);
    let mut own = Vec::new();
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        for line in text.lines() {
            if let Some(rest) = line.trim_start().strip_prefix("pub enum ") {
                let name = rest.trim_end_matches(" {");
                if name.ends_with("Arg") {
                    own.push(name.to_string());
                }
            }
        }
    }
    own.sort();
    assert_eq!(own, ["BcArg", "CoordArg", "DelimiterArg", "DiffFormatArg"]);
}

/// The documented surface: the root's re-exports and these modules. Every other root module
/// is private or `#[doc(hidden)]` (the stages' insides the command, the Python crate and the
/// tests reach): a new documented module is a decision, made here.
#[test]
fn the_documented_modules_are_the_front_door() {
    let lib = std::fs::read_to_string(crate::common::root().join("src/lib.rs")).unwrap();
    let mut documented = Vec::new();
    let mut hidden = false;
    for line in lib.lines().map(str::trim) {
        if line == "#[doc(hidden)]" {
            hidden = true;
            continue;
        }
        if let Some(m) = line
            .strip_prefix("pub mod ")
            .and_then(|m| m.strip_suffix(';'))
            && !hidden
        {
            documented.push(m);
        }
        if !line.starts_with("#[") {
            hidden = false;
        }
    }
    assert_eq!(
        documented,
        [
            "batch", "diff", "fit", "flatten", "golden", "image", "input", "options", "paint",
            "panels", "render", "spline", "style", "suite", "view"
        ]
    );
}

/// A test that cannot run skips through `common::skip`, which prints `SKIPPED test: why`
/// where `cargo test` shows it and fails under CI: no test decides on `CI` itself or says
/// "skipped" with `eprintln!` (captured, so the run shows a bare `ok`).
#[test]
fn every_skip_goes_through_common_skip() {
    let dir = crate::common::root().join("tests");
    let mut found = Vec::new();
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "rs") || path.ends_with("house.rs") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        for (n, line) in text.lines().enumerate() {
            let quiet_skip = line.contains("eprintln!") && line.to_lowercase().contains("skip");
            if quiet_skip || line.contains("var_os(\"CI\")") {
                found.push(format!("{}:{}: {}", path.display(), n + 1, line.trim()));
            }
        }
    }
    assert!(
        found.is_empty(),
        "skips outside common::skip:\n{}",
        found.join("\n")
    );
}
