//! The crate dependency rules of ARCHITECTURE.md, read from `cargo metadata`, so that they
//! cannot drift: data flow one way (mesh, operators, spectrum, descriptors, landmarks,
//! learning, cohort), the front ends (the `spdeshape` binary, the Python module and the
//! benchmark binary) are depended on by nobody, and the crates made for one job stay in the crate that owns it.
use std::collections::{BTreeMap, BTreeSet};

/// Each workspace crate and the workspace crates it may depend on (normal dependencies).
const ALLOWED: &[(&str, &[&str])] = &[
    ("spdeshape-names", &[]),
    ("spdeshape-mesh", &[]),
    ("spdeshape-testkit", &[]),
    ("spdeshape-io", &["spdeshape-mesh"]),
    ("spdeshape-fem", &["spdeshape-mesh"]),
    ("spdeshape-meshgen", &["spdeshape-mesh"]),
    (
        "spdeshape-tetgen",
        &["spdeshape-mesh", "spdeshape-io", "spdeshape-meshgen"],
    ),
    // The sparse solves know matrices only, not meshes.
    ("spdeshape-sparse", &[]),
    (
        "spdeshape-spectrum",
        &[
            "spdeshape-mesh",
            "spdeshape-io",
            "spdeshape-fem",
            "spdeshape-sparse",
        ],
    ),
    (
        "spdeshape-descriptors",
        &[
            "spdeshape-mesh",
            "spdeshape-fem",
            "spdeshape-sparse",
            "spdeshape-spectrum",
        ],
    ),
    (
        "spdeshape-thickness",
        &[
            "spdeshape-mesh",
            "spdeshape-fem",
            "spdeshape-sparse",
            "spdeshape-spectrum",
        ],
    ),
    (
        "spdeshape-landmarks",
        &[
            "spdeshape-mesh",
            "spdeshape-fem",
            "spdeshape-sparse",
            "spdeshape-spectrum",
            "spdeshape-descriptors",
            "spdeshape-thickness",
        ],
    ),
    ("spdeshape-learn", &[]),
    ("spdeshape-gp", &["spdeshape-learn"]),
    ("spdeshape-stats", &[]),
    ("spdeshape-render", &["spdeshape-mesh", "spdeshape-io"]),
    (
        "spdeshape-pipeline",
        &[
            "spdeshape-mesh",
            "spdeshape-io",
            "spdeshape-fem",
            "spdeshape-meshgen",
            "spdeshape-tetgen",
            "spdeshape-sparse",
            "spdeshape-spectrum",
            "spdeshape-descriptors",
            "spdeshape-thickness",
            "spdeshape-landmarks",
            "spdeshape-render",
        ],
    ),
    (
        "spdeshape-cohort",
        &[
            "spdeshape-mesh",
            "spdeshape-io",
            "spdeshape-fem",
            "spdeshape-meshgen",
            "spdeshape-sparse",
            "spdeshape-spectrum",
            "spdeshape-descriptors",
            "spdeshape-thickness",
            "spdeshape-landmarks",
            "spdeshape-pipeline",
            "spdeshape-learn",
            "spdeshape-gp",
            "spdeshape-stats",
            "spdeshape-render",
        ],
    ),
];

/// The front ends (and the benchmark binary): they may use any library crate, and no crate
/// uses them.
const FRONT_ENDS: &[&str] = &["spdeshape", "spdeshape-python", "spdeshape-bench"];

/// External crates made for one job, and the workspace crates that may use them.
const OWNERS: &[(&str, &[&str])] = &[
    // Binaries only: errors with context, arguments, signals.
    ("anyhow", &["spdeshape", "spdeshape-bench"]),
    ("clap", &["spdeshape", "spdeshape-bench"]),
    ("signal-hook", &["spdeshape"]),
    // Progress on a terminal: the front ends.
    ("indicatif", &["spdeshape", "spdeshape-python"]),
    ("pyo3", &["spdeshape-python"]),
    ("numpy", &["spdeshape-python"]),
    ("candle-core", &["spdeshape-gp"]),
    ("linfa", &["spdeshape-learn"]),
    ("linfa-svm", &["spdeshape-learn"]),
    ("statrs", &["spdeshape-stats"]),
    // The ordering and the SIMD kernels of the factorization.
    ("metis-sys", &["spdeshape-sparse"]),
    ("multiversion", &["spdeshape-sparse"]),
    ("robust", &["spdeshape-meshgen"]),
    ("quick-xml", &["spdeshape-io"]),
    ("png", &["spdeshape-render"]),
    // Charts and pictures: the renderer draws them all (`render::chart`).
    ("plotters", &["spdeshape-render"]),
];

struct Package {
    /// Normal (not dev or build) dependencies.
    deps: BTreeSet<String>,
    /// `dependency/feature` for each feature a normal dependency is built with.
    features: BTreeSet<String>,
    /// Dev-dependencies.
    dev: BTreeSet<String>,
}

fn metadata() -> BTreeMap<String, Package> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let out = std::process::Command::new(cargo)
        .args([
            "metadata",
            "--format-version",
            "1",
            "--no-deps",
            "--offline",
        ])
        .current_dir(root)
        .output()
        .expect("cargo metadata runs");
    assert!(
        out.status.success(),
        "cargo metadata: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let m: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    m["packages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let of = |kind: Option<&str>| -> BTreeSet<String> {
                p["dependencies"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .filter(|d| d["kind"].as_str() == kind)
                    .map(|d| d["name"].as_str().unwrap().to_string())
                    .collect()
            };
            (
                p["name"].as_str().unwrap().to_string(),
                Package {
                    deps: of(None),
                    features: p["dependencies"]
                        .as_array()
                        .unwrap()
                        .iter()
                        .filter(|d| d["kind"].is_null())
                        .flat_map(|d| {
                            let name = d["name"].as_str().unwrap().to_string();
                            d["features"]
                                .as_array()
                                .into_iter()
                                .flatten()
                                .map(move |f| format!("{name}/{}", f.as_str().unwrap()))
                        })
                        .collect(),
                    dev: of(Some("dev")),
                },
            )
        })
        .collect()
}

#[test]
fn crates_depend_only_on_the_crates_before_them_in_the_data_flow() {
    let m = metadata();
    let allowed: BTreeMap<&str, &[&str]> = ALLOWED.iter().copied().collect();
    let mut broken = Vec::new();
    for (name, p) in &m {
        let front = FRONT_ENDS.contains(&name.as_str());
        let Some(ok) = allowed.get(name.as_str()) else {
            if !front {
                broken.push(format!(
                    "{name} is not in ALLOWED: say which crates it may use"
                ));
            }
            continue;
        };
        // Every crate may use the option names.
        for d in p
            .deps
            .iter()
            .filter(|d| m.contains_key(*d) && d.as_str() != "spdeshape-names")
        {
            if !ok.contains(&d.as_str()) {
                broken.push(format!("{name} depends on {d}, which is not before it"));
            }
        }
    }
    for (name, p) in &m {
        for d in p.deps.iter().chain(&p.dev) {
            if FRONT_ENDS.contains(&d.as_str()) {
                broken.push(format!("{name} depends on the front end {d}"));
            }
        }
        if p.deps.contains("spdeshape-testkit") {
            broken.push(format!("{name}: the testkit is a dev-dependency only"));
        }
    }
    assert!(broken.is_empty(), "{}", broken.join("\n"));
}

#[test]
fn single_purpose_crates_stay_in_the_crate_that_owns_their_job() {
    let m = metadata();
    let mut broken = Vec::new();
    for (dep, owners) in OWNERS {
        for (name, p) in &m {
            if p.deps.contains(*dep) && !owners.contains(&name.as_str()) {
                broken.push(format!("{name} uses {dep}, which belongs to {owners:?}"));
            }
        }
    }
    // The viewer's bundle is compiled only into the front ends that write viewer pages
    // (and the binary does write them: the feature list is read).
    assert!(m["spdeshape"].features.contains("spdeshape-render/viewer"));
    for (name, p) in &m {
        if p.features.contains("spdeshape-render/viewer") && !FRONT_ENDS.contains(&name.as_str()) {
            broken.push(format!(
                "{name} builds the HTML viewer, which only the front ends write"
            ));
        }
    }
    // Every library crate has its own error enum, by thiserror (ARCHITECTURE.md).
    for (name, p) in &m {
        let library = !FRONT_ENDS.contains(&name.as_str())
            && !matches!(
                name.as_str(),
                "spdeshape-testkit" | "spdeshape-tetgen" | "spdeshape-names"
            );
        if library && !p.deps.contains("thiserror") {
            broken.push(format!("{name} is a library without thiserror"));
        }
    }
    assert!(broken.is_empty(), "{}", broken.join("\n"));
}

/// The top-level modules of a crate's `src` and, for each, the other top-level modules its
/// files name as `crate::module` (in `use crate::{...}` lists too). The crate root (`lib.rs`,
/// `main.rs`) only declares and re-exports, so it is left out.
fn module_graph(src: &std::path::Path) -> BTreeMap<String, BTreeSet<String>> {
    fn files(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap().flatten() {
            let p = e.path();
            if p.is_dir() {
                files(&p, out);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    let mut all = Vec::new();
    files(src, &mut all);
    let top = |p: &std::path::Path| -> Option<String> {
        let rel = p.strip_prefix(src).ok()?;
        let first = rel.components().next()?.as_os_str().to_str()?.to_string();
        let name = first.trim_end_matches(".rs").to_string();
        (name != "lib" && name != "main").then_some(name)
    };
    let modules: BTreeSet<String> = all.iter().filter_map(|p| top(p)).collect();
    let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for p in &all {
        let Some(m) = top(p) else { continue };
        let text = std::fs::read_to_string(p).unwrap();
        // Code only: the part before an inline test module is what the crate builds.
        let code = text.split("#[cfg(test)]").next().unwrap_or("");
        let mut names = BTreeSet::new();
        for (i, _) in code.match_indices("crate::") {
            let rest = &code[i + 7..];
            if let Some(list) = rest.strip_prefix('{') {
                let list = &list[..list.find('}').unwrap_or(0)];
                for item in list.split(',') {
                    names.insert(item.trim().split("::").next().unwrap_or("").to_string());
                }
            } else {
                let name: String = rest
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                names.insert(name);
            }
        }
        let e = g.entry(m.clone()).or_default();
        for n in names {
            if modules.contains(&n) && n != m {
                e.insert(n);
            }
        }
    }
    g
}

#[test]
fn no_crate_has_an_import_cycle_between_its_modules() {
    let root = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."));
    let mut cycles = Vec::new();
    for e in std::fs::read_dir(root).unwrap().flatten() {
        let src = e.path().join("src");
        if !src.is_dir() {
            continue;
        }
        let g = module_graph(&src);
        // Depth-first search; a back edge closes a cycle.
        fn visit(
            m: &str,
            g: &BTreeMap<String, BTreeSet<String>>,
            state: &mut BTreeMap<String, u8>,
            path: &mut Vec<String>,
            out: &mut Vec<String>,
        ) {
            state.insert(m.to_string(), 1);
            path.push(m.to_string());
            for n in g.get(m).into_iter().flatten() {
                match state.get(n.as_str()).copied().unwrap_or(0) {
                    0 => visit(n, g, state, path, out),
                    1 => {
                        let at = path.iter().position(|p| p == n).unwrap_or(0);
                        out.push(format!("{} -> {n}", path[at..].join(" -> ")));
                    }
                    _ => {}
                }
            }
            path.pop();
            state.insert(m.to_string(), 2);
        }
        let mut state = BTreeMap::new();
        let mut found = Vec::new();
        for m in g.keys() {
            if state.get(m.as_str()).copied().unwrap_or(0) == 0 {
                visit(m, &g, &mut state, &mut Vec::new(), &mut found);
            }
        }
        for c in found {
            cycles.push(format!("{}: {c}", e.file_name().to_string_lossy()));
        }
    }
    assert!(
        cycles.is_empty(),
        "module import cycles:\n{}",
        cycles.join("\n")
    );
}
