//! The workspace's layout, checked the way a reviewer reads it: the imports between the files
//! of each crate form no cycle (a module that needs another never is needed by it, even
//! through a third), and fusion's public API stays at six modules.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Each crate's `src` folder.
fn crate_sources() -> Vec<PathBuf> {
    let crates = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(&crates)
        .unwrap()
        .map(|e| e.unwrap().path().join("src"))
        .filter(|p| p.is_dir())
        .collect();
    dirs.sort();
    dirs
}

/// The `.rs` files under `dir`.
fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// A file's code before its test module, without comments (doc links name other modules
/// too).
fn code(text: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let tests = lines.windows(2).position(|w| {
        let next = w[1].trim();
        w[0].trim() == "#[cfg(test)]" && next.starts_with("mod ") && next.ends_with('{')
    });
    lines[..tests.unwrap_or(lines.len())]
        .iter()
        .map(|l| l.find("//").map_or(*l, |i| &l[..i]))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The identifiers right after each `crate::` in `code`, braces of a `use` group opened one
/// level (`crate::{a, b::C}` names `a` and `b`).
fn crate_paths(code: &str) -> Vec<String> {
    let mut names = Vec::new();
    let ident = |s: &str| -> String {
        s.trim_start()
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect()
    };
    for (i, _) in code.match_indices("crate::") {
        let rest = &code[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            let (mut depth, mut start) = (0, 0);
            for (k, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => {
                        names.push(ident(&group[start..k]));
                        break;
                    }
                    '}' => depth -= 1,
                    ',' if depth == 0 => {
                        names.push(ident(&group[start..k]));
                        start = k + 1;
                    }
                    _ => {}
                }
            }
        } else {
            names.push(ident(rest));
        }
    }
    names.retain(|n| !n.is_empty());
    names
}

/// What the crate root re-exports from which module (`pub use writer::{LasWriter, ..}`).
fn root_reexports(lib: &str) -> BTreeMap<String, String> {
    let mut map = BTreeMap::new();
    for line in code(lib).lines() {
        let Some(path) = line.trim().strip_prefix("pub use ") else {
            continue;
        };
        let Some((module, items)) = path.trim_end_matches(';').split_once("::") else {
            continue;
        };
        for item in items.trim_matches(|c| c == '{' || c == '}').split(',') {
            let name = item.trim().rsplit("::").next().unwrap_or("").to_string();
            map.insert(name, module.to_string());
        }
    }
    map
}

/// The module graph of one crate: top-level module to the modules its files import.
fn module_graph(src: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let root = ["lib.rs", "main.rs"]
        .iter()
        .map(|f| std::fs::read_to_string(src.join(f)).unwrap_or_default())
        .collect::<String>();
    let reexports = root_reexports(&root);
    let mut files = Vec::new();
    rust_files(src, &mut files);
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in files {
        let rel = f.strip_prefix(src).unwrap();
        let top = rel.iter().next().unwrap().to_string_lossy();
        let top = top.trim_end_matches(".rs").to_string();
        if top == "lib" || top == "main" {
            continue;
        }
        let text = std::fs::read_to_string(&f).unwrap();
        for name in crate_paths(&code(&text)) {
            let module = reexports.get(&name).cloned().unwrap_or(name);
            let is_module = src.join(format!("{module}.rs")).exists() || src.join(&module).is_dir();
            if module != top && is_module {
                graph.entry(top.clone()).or_default().insert(module);
            }
        }
    }
    graph
}

/// A cycle through the graph, if there is one (as the modules on it, first repeated last).
fn find_cycle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        n: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
        path: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(i) = path.iter().position(|p| p == n) {
            let mut cycle = path[i..].to_vec();
            cycle.push(n.to_string());
            return Some(cycle);
        }
        if !done.insert(n.to_string()) {
            return None;
        }
        path.push(n.to_string());
        for next in graph.get(n).into_iter().flatten() {
            if let Some(c) = visit(next, graph, path, done) {
                return Some(c);
            }
        }
        path.pop();
        None
    }
    let mut done = BTreeSet::new();
    graph
        .keys()
        .find_map(|n| visit(n, graph, &mut Vec::new(), &mut done))
}

/// No crate's modules import each other in a circle.
#[test]
fn no_module_imports_itself_through_others() {
    let sources = crate_sources();
    assert!(sources.len() >= 8, "{sources:?}");
    for src in sources {
        let graph = module_graph(&src);
        if let Some(cycle) = find_cycle(&graph) {
            panic!(
                "{}: modules import in a circle: {}",
                src.display(),
                cycle.join(" -> ")
            );
        }
    }
}

/// The check sees a cycle where there is one, through a group import and a root re-export.
#[test]
fn the_cycle_check_finds_a_cycle() {
    let reexports = root_reexports("pub use writer::{LasWriter, OutPoint};\n");
    assert_eq!(reexports["OutPoint"], "writer");
    assert_eq!(
        crate_paths(&code(
            "use crate::{Error, place::Placed};\nlet x = crate::copc::Spill::new(); // crate::no"
        )),
        ["Error", "place", "copc"]
    );
    let edges = [("copc", "record"), ("writer", "copc"), ("record", "writer")];
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (a, b) in edges {
        graph.entry(a.into()).or_default().insert(b.into());
    }
    let cycle = find_cycle(&graph).unwrap();
    assert_eq!(cycle.first(), cycle.last());
    assert_eq!(cycle.len(), 4);
    graph.get_mut("record").unwrap().clear();
    assert!(find_cycle(&graph).is_none());
}

/// fusion shows six modules: the entry point, its config, its report, the stages, the writer
/// and the cloud reader; the rest is `pub(crate)` or private.
#[test]
fn fusion_has_six_public_modules() {
    let src = crate_sources()
        .into_iter()
        .find(|p| p.ends_with("fusion/src"))
        .unwrap();
    let lib = std::fs::read_to_string(src.join("lib.rs")).unwrap();
    let code = code(&lib);
    let public: Vec<&str> = code
        .lines()
        .filter_map(|l| l.trim().strip_prefix("pub mod "))
        .map(|l| l.trim_end_matches([';', '{', ' ']))
        .filter(|m| *m != "internals")
        .collect();
    assert_eq!(
        public,
        [
            "config",
            "georeference",
            "stages",
            "writer",
            "report",
            "cloud"
        ]
    );
}
