//! The crate dependency rules of ARCHITECTURE.md, read from `cargo metadata`, so that they
//! cannot drift: data flow one way (mesh, operators, spectrum, descriptors, landmarks,
//! learning, cohort), the front ends (the `spdeshape` binary, the Python module and the
//! benchmark binary) are depended on by nobody, and the crates made for one job stay in the crate that owns it.
use std::collections::{BTreeMap, BTreeSet};

/// Each workspace crate and the workspace crates it may depend on (normal dependencies).
const ALLOWED: &[(&str, &[&str])] = &[
    ("spdeshape-mesh", &[]),
    ("spdeshape-testkit", &[]),
    ("spdeshape-io", &["spdeshape-mesh"]),
    ("spdeshape-fem", &["spdeshape-mesh"]),
    ("spdeshape-meshgen", &["spdeshape-mesh"]),
    (
        "spdeshape-tetgen",
        &["spdeshape-mesh", "spdeshape-io", "spdeshape-meshgen"],
    ),
    (
        "spdeshape-spectrum",
        &["spdeshape-mesh", "spdeshape-io", "spdeshape-fem"],
    ),
    (
        "spdeshape-descriptors",
        &["spdeshape-mesh", "spdeshape-fem", "spdeshape-spectrum"],
    ),
    (
        "spdeshape-thickness",
        &["spdeshape-mesh", "spdeshape-fem", "spdeshape-spectrum"],
    ),
    (
        "spdeshape-landmarks",
        &[
            "spdeshape-mesh",
            "spdeshape-fem",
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
    ("metis-sys", &["spdeshape-spectrum"]),
    ("robust", &["spdeshape-meshgen"]),
    ("quick-xml", &["spdeshape-io"]),
    ("png", &["spdeshape-render"]),
    // Charts: the renderer, and the report and plot code not yet moved into it (issue:
    // reports as a layer over data).
    (
        "plotters",
        &["spdeshape-render", "spdeshape-pipeline", "spdeshape"],
    ),
];

struct Package {
    /// Normal (not dev or build) dependencies.
    deps: BTreeSet<String>,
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
        for d in p.deps.iter().filter(|d| m.contains_key(*d)) {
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
    // Every library crate has its own error enum, by thiserror (ARCHITECTURE.md).
    for (name, p) in &m {
        let library = !FRONT_ENDS.contains(&name.as_str())
            && !matches!(name.as_str(), "spdeshape-testkit" | "spdeshape-tetgen");
        if library && !p.deps.contains("thiserror") {
            broken.push(format!("{name} is a library without thiserror"));
        }
    }
    assert!(broken.is_empty(), "{}", broken.join("\n"));
}
