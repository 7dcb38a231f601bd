//! Options shared by several commands, and every enumerated option as a `ValueEnum`
//! mapped onto the library's own type.

use clap::builder::PossibleValue;
use clap::{Args, ValueEnum};
use spdeshape_io::{Data, Format, ReadOptions};
use spdeshape_mesh::{BuildOptions, Policy};

/// A file format on the command line (`--from`, `--to`): the names of
/// [`Format::name`].
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct FormatArg(pub Format);

/// Every format, in `Format::ALL` order.
static FORMATS: std::sync::LazyLock<Vec<FormatArg>> =
    std::sync::LazyLock::new(|| Format::ALL.iter().map(|&f| FormatArg(f)).collect());

impl ValueEnum for FormatArg {
    fn value_variants<'a>() -> &'a [Self] {
        &FORMATS
    }
    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(self.0.name()))
    }
}

/// A library enum on the command line: a newtype whose values (`ALL`), names (`name`) and
/// help (`help`) are the library type's own, so that the command line, Python, the file names
/// and the docs spell every value one way.
macro_rules! library_enum {
    ($(#[$m:meta])* $arg:ident => $lib:ty) => {
        $(#[$m])*
        #[derive(Copy, Clone, Debug, PartialEq, Eq)]
        pub struct $arg(pub $lib);
        impl clap::ValueEnum for $arg {
            fn value_variants<'a>() -> &'a [Self] {
                static ALL: std::sync::LazyLock<Vec<$arg>> = std::sync::LazyLock::new(|| {
                    <$lib as spdeshape_names::Named>::ALL
                        .iter()
                        .map(|&v| $arg(v))
                        .collect()
                });
                &ALL
            }
            fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
                use spdeshape_names::Named;
                Some(clap::builder::PossibleValue::new(self.0.name()).help(self.0.help()))
            }
        }
        impl From<$arg> for $lib {
            fn from(a: $arg) -> Self {
                a.0
            }
        }
    };
}

library_enum!(
    /// A classifier (`spdeshape_cohort::ClassifierName`).
    ClassifierNameArg => spdeshape_cohort::ClassifierName
);

/// How to read input files.
#[derive(Args, Clone, Debug)]
pub struct ReadArgs {
    /// Input format (default: from the file name, else from its first bytes).
    #[arg(long, value_name = "FORMAT", value_enum)]
    pub from: Option<FormatArg>,
    /// STL: merge corners with identical coordinates into one vertex.
    #[arg(long)]
    pub weld: bool,
}

impl ReadArgs {
    /// The reader's options with mesh-building `policy`.
    pub fn options(&self, policy: Policy) -> ReadOptions {
        ReadOptions {
            format: self.from.map(|f| f.0),
            weld: self.weld,
            build: BuildOptions::with_policy(policy),
        }
    }
}

/// `--repair`: mesh repair before a command's work, every change reported.
#[derive(Args, Clone, Debug)]
pub struct RepairArgs {
    /// Repair the mesh first: weld vertices closer than --weld-tolerance, drop zero-area
    /// (zero-volume), collapsed and repeated elements and the vertices only they used, drop
    /// unused vertices, orient consistently (closed surfaces outward, inverted tets
    /// flipped). Prints what changed; beside the output writes OUT.vertex_map.tsv (input
    /// vertex, output vertex or -1) and OUT.repair.tsv (each change). Per-vertex outputs
    /// are on the repaired mesh.
    #[arg(long)]
    pub repair: bool,
    /// With --repair: the weld distance as a fraction of the bounding-box diagonal (0: only
    /// bit-identical coordinates).
    #[arg(
        long,
        value_name = "FRACTION",
        default_value_t = spdeshape_mesh::repair::RepairOptions::default().weld_tolerance,
        requires = "repair"
    )]
    pub weld_tolerance: f64,
}

/// What [`RepairArgs::apply`] did, to be written beside the output once it exists.
pub struct Repaired(Option<spdeshape_pipeline::repair::Repair>);

impl RepairArgs {
    /// Repairs `data` when `--repair` was given; other data is returned unchanged. What
    /// changed is printed by [`Repaired::write`], once the command's output exists (so a
    /// failure stays one line).
    ///
    /// # Errors
    /// `--repair` on data that is not a mesh; repair failures.
    pub fn apply(&self, data: Data) -> anyhow::Result<(Data, Repaired)> {
        if !self.repair {
            return Ok((data, Repaired(None)));
        }
        let options = spdeshape_mesh::repair::RepairOptions {
            weld_tolerance: self.weld_tolerance,
            orient: true,
        };
        let (data, r) = spdeshape_pipeline::repair::repair(data, &options)?;
        Ok((data, Repaired(Some(r))))
    }
}

impl Repaired {
    /// One line per kind of change (empty without `--repair` or when nothing changed).
    pub fn summary(&self) -> Vec<String> {
        self.0
            .as_ref()
            .map(|r| r.report.summary(r.element))
            .unwrap_or_default()
    }

    /// The repaired mesh's vertex of input vertex `v` (`v` itself without `--repair`).
    ///
    /// # Errors
    /// `v` was dropped by the repair, or is out of range.
    pub fn vertex(&self, v: usize) -> anyhow::Result<usize> {
        match &self.0 {
            None => Ok(v),
            Some(r) => Ok(r.vertex(v)?),
        }
    }

    /// Writes the repair's tables beside `out` and prints one line per kind of change
    /// unless `quiet`; nothing without `--repair`.
    ///
    /// # Errors
    /// I/O errors, naming the file.
    pub fn write(&self, out: &std::path::Path, quiet: bool) -> anyhow::Result<()> {
        let Some(r) = &self.0 else {
            return Ok(());
        };
        let (map, changes) = r.write_beside(out)?;
        if !quiet {
            let lines = r.report.summary(r.element);
            if lines.is_empty() {
                eprintln!("repair: nothing to repair");
            }
            for l in lines {
                eprintln!("repair: {l}");
            }
            eprintln!(
                "repair: vertex map in {}, each change in {}",
                map.display(),
                changes.display()
            );
        }
        Ok(())
    }
}

library_enum!(
    /// Text or binary output.
    EncodingArg => spdeshape_io::Encoding
);

library_enum!(
    /// How per-vertex values move from a subject's sphere onto the template.
    ResampleArg => spdeshape_cohort::Resample
);

library_enum!(
    /// Where descriptor features are sampled.
    SitesArg => spdeshape_cohort::Sites
);

library_enum!(
    /// The mass matrix.
    MassArg => spdeshape_fem::MassKind
);

library_enum!(
    /// SIWKS normalization.
    SiwksNormArg => spdeshape_descriptors::SiwksNorm
);

library_enum!(
    /// Heat-step boundary condition of the heat method.
    BoundaryArg => spdeshape_descriptors::HeatBoundary
);

library_enum!(
    /// Factorization precision of the heat method (`spdeshape_descriptors::GeodesicPrecision`).
    PrecisionArg => spdeshape_descriptors::GeodesicPrecision
);

library_enum!(
    /// Edge-walk score.
    ScoreArg => spdeshape_thickness::trace::Score
);

library_enum!(
    /// How thickness is measured.
    ThicknessMethodArg => spdeshape_pipeline::ThicknessEstimator
);

library_enum!(
    /// How trajectories are traced (tHFS).
    TrajectoryArg => spdeshape_thickness::trace::TrajectoryKind
);

library_enum!(
    /// Which surface trajectories start from (`spdeshape_pipeline::Sides`).
    SideArg => spdeshape_pipeline::Sides
);

library_enum!(
    /// Landmark method.
    MethodArg => spdeshape_landmarks::Method
);

library_enum!(
    /// PPD base function.
    PpdVariantArg => spdeshape_landmarks::PpdVariant
);

library_enum!(
    /// The weight `W` of `K = T W T`.
    WeightArg => spdeshape_landmarks::kernels::Weight
);

library_enum!(
    /// HKS normalization.
    HksNormArg => spdeshape_descriptors::HksNormName
);

library_enum!(
    /// The W-GP weight.
    WgpWeightArg => spdeshape_landmarks::WgpWeight
);

/// The operators' options shared by `spectrum`, `describe`, `thfs` and `landmarks`.
#[derive(Args, Clone, Debug)]
pub struct FemArgs {
    /// Mass matrix (the thesis-* ones: tets only, for reproducing the thesis).
    #[arg(long, value_enum, default_value_t = MassArg(spdeshape_fem::MassKind::default()))]
    pub mass: MassArg,
    /// Stiffness scale: 1 is the P1 constant; 0.5 reproduces the thesis's 1/12 (halves
    /// every eigenvalue).
    #[arg(long, default_value_t = 1.0)]
    pub stiffness_scale: f64,
}

impl FemArgs {
    /// The assembly parameters.
    pub fn params(&self) -> spdeshape_fem::FemParams {
        spdeshape_fem::FemParams {
            mass: self.mass.into(),
            stiffness_scale: self.stiffness_scale,
            ..Default::default()
        }
    }
}

library_enum!(
    /// A per-subject feature of `cohort classify`.
    FeatureArg => spdeshape_cohort::FeatureKind
);

library_enum!(
    /// How a landmark matrix becomes one vector.
    ModeArg => spdeshape_learn::Mode
);

library_enum!(
    /// Pooling of the grouped-tHFS codes.
    PoolingArg => spdeshape_learn::Pooling
);

library_enum!(
    /// A colour map.
    ColormapArg => spdeshape_render::Colormap
);

library_enum!(
    /// A named view (RAS coordinates).
    ViewArg => spdeshape_render::ViewName
);

/// Fails at once, before any work, when an output's directory does not exist (the
/// outputs are written last, after minutes of solving): "the output directory ... does
/// not exist; create it first".
pub fn output_dir_exists(path: &std::path::Path) -> anyhow::Result<()> {
    match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() && !dir.is_dir() => anyhow::bail!(
            "the output directory {} of {} does not exist; create it first (mkdir -p {})",
            dir.display(),
            path.display(),
            dir.display()
        ),
        _ => Ok(()),
    }
}

library_enum!(
    /// A feature of `shapes classify`.
    ShapeFeatureArg => spdeshape_cohort::ShapeFeature
);
