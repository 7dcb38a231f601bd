//! `spdeshape subject`: options parsed into [`SubjectSettings`]; the work is
//! `spdeshape_pipeline::run_subject`.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use spdeshape_landmarks::KernelSpec;
use spdeshape_pipeline::{run_subject, SubjectSettings};

use crate::args::{MassArg, MethodArg};
use crate::gm::{GmOptions, SurfacePair};

/// Options of `spdeshape subject`.
#[derive(Args)]
pub struct SubjectArgs {
    #[command(flatten)]
    surfaces: SurfacePair,
    #[command(flatten)]
    mesh: GmOptions,
    /// Non-null eigenpairs (the null one comes with them).
    #[arg(short, default_value_t = 50)]
    k: usize,
    /// Mass matrix of the spectrum, tHFS and SIWKS (the thesis's Tables 2-3 also use the
    /// lumped one; the thesis-* ones reproduce its formulas).
    #[arg(long, value_enum, default_value_t = MassArg(spdeshape_fem::MassKind::default()))]
    mass: MassArg,
    /// Landmarks.
    #[arg(long, default_value_t = 200)]
    landmarks: usize,
    /// Landmark method (see `landmarks`).
    #[arg(long, value_enum, default_value = "ppd")]
    method: MethodArg,
    /// Landmark neighbours B.
    #[arg(long)]
    neighbours: Option<usize>,
    /// Run the spectrum beside the heat field, thickness and landmarks instead of one stage
    /// at a time (the same outputs; more peak memory: on 2 cores 41-48 % more for 0-6 % less
    /// time, so it is for machines with more cores).
    #[arg(long)]
    overlap: bool,
    /// Output folder.
    #[arg(short, long)]
    output: PathBuf,
}

impl SubjectArgs {
    /// The library settings these options ask for.
    fn settings(&self) -> SubjectSettings {
        let mut s = SubjectSettings::new(
            self.surfaces.pial.clone(),
            self.surfaces.white.clone(),
            self.output.clone(),
        );
        s.gm = self.mesh.settings();
        s.eigenpairs = self.k;
        s.mass = self.mass.into();
        s.landmarks = self.landmarks;
        s.kernel = KernelSpec::new(self.method.into()).with_neighbours(self.neighbours);
        s.concurrent = self.overlap;
        s
    }
}

/// `spdeshape subject`'s options alone, to read the options a cohort command passes on.
#[derive(clap::Parser)]
#[command(name = "spdeshape subject")]
struct SubjectOnly {
    #[command(flatten)]
    a: SubjectArgs,
}

/// The settings of `spdeshape subject` with `options` (what follows `--` in `cohort run`
/// and `cohort resources`), for any subject: the surfaces, mask and folder come from the
/// manifest, so naming them is an error.
///
/// # Errors
/// One line naming the option that is wrong.
pub fn settings_of_options(options: &[String]) -> Result<SubjectSettings> {
    for o in options {
        let name = o.split('=').next().unwrap_or(o);
        if ["--pial", "--white", "--mask", "-o", "--output"].contains(&name) {
            anyhow::bail!(
                "{o} comes from the manifest; leave it out of the subject options after --"
            );
        }
    }
    let mut probe = vec!["subject", "--pial", "p", "--white", "w", "-o", "o"];
    probe.extend(options.iter().map(String::as_str));
    match <SubjectOnly as clap::Parser>::try_parse_from(&probe) {
        Ok(p) => Ok(p.a.settings()),
        Err(e) => anyhow::bail!(
            "subject options after --: {}",
            crate::one_line(&e).trim_start_matches("error: ")
        ),
    }
}

/// `spdeshape subject`.
pub fn run(a: SubjectArgs, quiet: bool) -> Result<()> {
    let s = a.settings();
    if !quiet {
        println!(
            "subject {} -> {}",
            a.surfaces.pial.display(),
            a.output.display()
        );
    }
    let summary = run_subject(&s, &mut |r| {
        if quiet {
            return;
        }
        match r.seconds {
            Some(t) if r.ran => println!("  {:<12} {t:8.2} s", r.stage),
            _ => println!("  {:<12} done before, skipped", r.stage),
        }
    })?;
    if !quiet {
        for w in &summary.warnings {
            eprintln!("warning: {w}");
        }
        println!(
            "  total        {:8.2} s; summary {}",
            summary.seconds,
            s.outputs().summary.display()
        );
    }
    Ok(())
}
