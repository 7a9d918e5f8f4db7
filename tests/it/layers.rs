//! The crate's layers, read from its source: each folder of `src/` names only itself and
//! the folders below it, and inside the crate every path names its folder
//! (`crate::play::tactics::Tactic`, not the root's `crate::tactics::Tactic`, which is
//! for users), so that an import shows which layer it reaches into.
//!
//! From the bottom: `engine` (with `error.rs` and `input.rs` at its level), then `model`
//! and `games` side by side (neither knows the other), `play`, then `plot` and
//! `boundary`. The CLI (`src/bin/`) sits above them all and is not read here.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The layer of a file (its folder under `src/`, or its own name at the root) and the
/// layers it may name.
fn allowed(layer: &str) -> Option<&'static [&'static str]> {
    const ENGINE: &[&str] = &["engine", "error", "input"];
    Some(match layer {
        "engine" | "error" | "input" => ENGINE,
        "model" => &["engine", "error", "input", "model"],
        "games" => &["engine", "error", "input", "games"],
        "play" => &["engine", "error", "input", "model", "games", "play"],
        "plot" => &["engine", "error", "input", "model", "games", "play", "plot"],
        "boundary" => &[
            "engine", "error", "input", "model", "games", "play", "boundary",
        ],
        _ => return None,
    })
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            if path.file_name().is_some_and(|n| n != "bin") {
                rust_files(&path, out);
            }
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The code of a line: what comes before a `//` comment (doc links to other layers
/// are allowed; they document, they do not depend).
fn code(line: &str) -> &str {
    line.find("//").map_or(line, |i| &line[..i])
}

/// The first segment of every `crate::` path on a line, groups (`crate::{a, b::c}`)
/// included.
fn crate_roots(line: &str) -> Vec<String> {
    let mut roots = Vec::new();
    let mut rest = line;
    while let Some(i) = rest.find("crate::") {
        let before = rest[..i].chars().last();
        rest = &rest[i + "crate::".len()..];
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == '$') {
            continue;
        }
        if let Some(group) = rest.strip_prefix('{') {
            let end = group.find('}').unwrap_or(group.len());
            for item in group[..end].split(',') {
                let name: String = item
                    .trim()
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                if !name.is_empty() {
                    roots.push(name);
                }
            }
        } else {
            let name: String = rest
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            roots.push(name);
        }
    }
    roots
}

/// Every breach in the crate's source at `src`: `(file:line, what)`.
fn breaches(src: &Path) -> Vec<String> {
    let mut files = Vec::new();
    rust_files(src, &mut files);
    files.sort();
    let folders: BTreeSet<&str> = [
        "engine", "error", "input", "model", "games", "play", "plot", "boundary",
    ]
    .into();
    let mut found = Vec::new();
    for file in files {
        let rel = file.strip_prefix(src).unwrap();
        let first = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_str()
            .unwrap();
        let layer = first.strip_suffix(".rs").unwrap_or(first);
        if layer == "lib" {
            continue;
        }
        let Some(may) = allowed(layer) else {
            found.push(format!(
                "{}: a file outside the known layers",
                rel.display()
            ));
            continue;
        };
        let text = std::fs::read_to_string(&file).unwrap();
        for (n, line) in text.lines().enumerate() {
            for root in crate_roots(code(line)) {
                let at = format!("src/{}:{}", rel.display(), n + 1);
                if !folders.contains(root.as_str()) {
                    found.push(format!(
                        "{at}: crate::{root} is a root alias; name the folder"
                    ));
                } else if !may.contains(&root.as_str()) {
                    found.push(format!("{at}: the {layer} layer names crate::{root}"));
                }
            }
        }
    }
    found
}

#[test]
fn each_layer_names_only_the_layers_below_it_by_their_folders() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let found = breaches(&src);
    assert!(found.is_empty(), "layer breaches:\n{}", found.join("\n"));
}

#[test]
fn the_check_sees_a_breach_of_each_kind() {
    let dir = std::env::temp_dir().join(format!("layers-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    for (file, text) in [
        ("games/a.rs", "use crate::play::tactics::Tactic;\n"),
        (
            "engine/b.rs",
            "fn f() { crate::model::dogfight::Dogfight::paper(); }\n",
        ),
        (
            "model/c.rs",
            "use crate::{engine::game, games::GameSpec};\n",
        ),
        ("play/d.rs", "use crate::tactics::Tactic;\n"),
        (
            "plot/e.rs",
            "// a link to [`crate::boundary`] is no dependency\n",
        ),
        ("input.rs", "use crate::engine::rng::Rng;\n"),
    ] {
        let path = dir.join(file);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, text).unwrap();
    }
    let found = breaches(&dir);
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(
        found,
        [
            "src/engine/b.rs:1: the engine layer names crate::model",
            "src/games/a.rs:1: the games layer names crate::play",
            "src/model/c.rs:1: the model layer names crate::games",
            "src/play/d.rs:1: crate::tactics is a root alias; name the folder",
        ]
    );
}
