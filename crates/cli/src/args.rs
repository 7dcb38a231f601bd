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
        impl ValueEnum for $arg {
            fn value_variants<'a>() -> &'a [Self] {
                static ALL: std::sync::LazyLock<Vec<$arg>> =
                    std::sync::LazyLock::new(|| <$lib>::ALL.iter().map(|&v| $arg(v)).collect());
                &ALL
            }
            fn to_possible_value(&self) -> Option<PossibleValue> {
                Some(PossibleValue::new(self.0.name()).help(self.0.help()))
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
        default_value_t = 1e-9,
        requires = "repair"
    )]
    pub weld_tolerance: f64,
}

/// What [`RepairArgs::apply`] did, to be written beside the output once it exists.
pub struct Repaired(Option<(spdeshape_mesh::repair::RepairReport, &'static str)>);

impl RepairArgs {
    /// Repairs `data` when `--repair` was given; other data is returned unchanged. What
    /// changed is printed by [`Repaired::write`], once the command's output exists (so a
    /// failure stays one line).
    ///
    /// # Errors
    /// `--repair` on data that is not a mesh; repair failures.
    pub fn apply(&self, data: Data) -> anyhow::Result<(Data, Repaired)> {
        use spdeshape_mesh::repair::{repair_tet, repair_tri, RepairOptions};
        if !self.repair {
            return Ok((data, Repaired(None)));
        }
        let options = RepairOptions {
            weld_tolerance: self.weld_tolerance,
            orient: true,
        };
        let (data, report, element) = match data {
            Data::Tri(m) => {
                let (r, rep) = repair_tri(&m, &options)?;
                (Data::Tri(r), rep, "triangle")
            }
            Data::Tet(m) => {
                let (r, rep) = repair_tet(&m, &options)?;
                (Data::Tet(r), rep, "tetrahedron")
            }
            other => anyhow::bail!(
                "--repair works on triangle and tet meshes; this input is a {}",
                other.kind_name()
            ),
        };
        Ok((data, Repaired(Some((report, element)))))
    }
}

impl Repaired {
    /// One line per kind of change (empty without `--repair` or when nothing changed).
    pub fn summary(&self) -> Vec<String> {
        self.0
            .as_ref()
            .map(|(r, e)| r.summary(e))
            .unwrap_or_default()
    }

    /// The repaired mesh's vertex of input vertex `v` (`v` itself without `--repair`).
    ///
    /// # Errors
    /// `v` was dropped by the repair, or is out of range.
    pub fn vertex(&self, v: usize) -> anyhow::Result<usize> {
        let Some((report, _)) = &self.0 else {
            return Ok(v);
        };
        match report.vertex_map.get(v) {
            Some(Some(j)) => Ok(*j as usize),
            Some(None) => anyhow::bail!(
                "vertex {v} was dropped by --repair (no kept element uses it); choose another vertex"
            ),
            None => anyhow::bail!(
                "vertex {v} is out of range: the mesh has {} vertices",
                report.vertex_map.len()
            ),
        }
    }

    /// Writes `OUT.vertex_map.tsv` and `OUT.repair.tsv` beside `out` (its extension
    /// replaced), atomically, and prints one line per kind of change unless `quiet`;
    /// nothing without `--repair`.
    ///
    /// # Errors
    /// I/O errors, naming the file.
    pub fn write(&self, out: &std::path::Path, quiet: bool) -> anyhow::Result<()> {
        let Some((report, element)) = &self.0 else {
            return Ok(());
        };
        let stem = out.with_extension("");
        let name = |suffix: &str| {
            let mut s = stem.clone().into_os_string();
            s.push(suffix);
            std::path::PathBuf::from(s)
        };
        let (map, changes) = (name(".vertex_map.tsv"), name(".repair.tsv"));
        spdeshape_io::write_bytes(&map, report.vertex_map_tsv().as_bytes())?;
        spdeshape_io::write_bytes(&changes, report.to_tsv(element).as_bytes())?;
        if !quiet {
            let lines = report.summary(element);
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

/// Declares a `ValueEnum` that maps one to one onto a library enum.
macro_rules! value_enum {
    ($(#[$m:meta])* $name:ident => $target:ty { $($(#[$vm:meta])* $v:ident = $t:expr),+ $(,)? }) => {
        $(#[$m])*
        #[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
        pub enum $name { $($(#[$vm])* $v),+ }
        impl From<$name> for $target {
            fn from(a: $name) -> Self {
                match a { $($name::$v => $t),+ }
            }
        }
    };
}

value_enum!(
    /// Text or binary output.
    EncodingArg => spdeshape_io::Encoding {
        /// The format's usual encoding.
        Default = spdeshape_io::Encoding::Default,
        /// Text.
        Ascii = spdeshape_io::Encoding::Ascii,
        /// Binary, little-endian.
        Binary = spdeshape_io::Encoding::Binary,
        /// Binary, big-endian (PLY).
        BigEndian = spdeshape_io::Encoding::BinaryBigEndian,
    }
);

value_enum!(
    /// How per-vertex values move from a subject's sphere onto the template.
    ResampleArg => spdeshape_cohort::Resample {
        /// Barycentric interpolation in the subject's spherical triangle.
        Barycentric = spdeshape_cohort::Resample::Barycentric,
        /// The nearest subject vertex on the sphere (mri_surf2surf --mapmethod nnf).
        Nearest = spdeshape_cohort::Resample::Nearest,
    }
);

value_enum!(
    /// Where descriptor features are sampled.
    SitesArg => spdeshape_cohort::Sites {
        /// Each subject's own landmarks.
        Landmarks = spdeshape_cohort::Sites::Landmarks,
        /// Template vertices, through each subject's sphere.
        Template = spdeshape_cohort::Sites::Template,
    }
);

value_enum!(
    /// The mass matrix.
    MassArg => spdeshape_fem::MassKind {
        /// Galerkin P1 mass.
        Consistent = spdeshape_fem::MassKind::Consistent,
        /// Row sums on the diagonal.
        Lumped = spdeshape_fem::MassKind::Lumped,
        /// The thesis's Eq. 4.5 (tets only; for reproducing the thesis).
        #[value(name = "thesis-eq4.5")]
        ThesisEq45 = spdeshape_fem::MassKind::ThesisEq4_5,
        /// The thesis's Eq. 4.14 (tets only; for reproducing the thesis).
        #[value(name = "thesis-eq4.14")]
        ThesisEq414 = spdeshape_fem::MassKind::ThesisEq4_14,
    }
);

value_enum!(
    /// SIWKS normalization.
    SiwksNormArg => spdeshape_descriptors::SiwksNorm {
        /// `λ_K^(−d/2)`: scale invariant in any dimension (default).
        Lambda = spdeshape_descriptors::SiwksNorm::LambdaPow,
        /// The measure `|Ω|`.
        Volume = spdeshape_descriptors::SiwksNorm::Volume,
        /// The thesis's `1/λ_K` (scale invariant on surfaces only).
        Thesis = spdeshape_descriptors::SiwksNorm::Thesis,
    }
);

value_enum!(
    /// Heat-step boundary condition of the heat method.
    BoundaryArg => spdeshape_descriptors::HeatBoundary {
        /// Neumann (default).
        Neumann = spdeshape_descriptors::HeatBoundary::Neumann,
        /// Mean of the Neumann and Dirichlet solutions (Crane et al.).
        Average = spdeshape_descriptors::HeatBoundary::Average,
    }
);

library_enum!(
    /// Factorization precision of the heat method (`spdeshape_descriptors::GeodesicPrecision`).
    PrecisionArg => spdeshape_descriptors::GeodesicPrecision
);

value_enum!(
    /// Edge-walk score.
    ScoreArg => spdeshape_thickness::trace::Score {
        /// `h_m − h_n` (the thesis).
        Drop = spdeshape_thickness::trace::Score::Drop,
        /// `(h_m − h_n) / length`.
        Gradient = spdeshape_thickness::trace::Score::Gradient,
        /// `w_mn (h_m − h_n)`, the cotangent-weighted flux through the edge.
        Flux = spdeshape_thickness::trace::Score::Flux,
    }
);

/// How thickness is measured.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum ThicknessMethodArg {
    /// RK4 streamlines of the heat gradient (falls back to the edge walk).
    Streamline,
    /// The thesis's edge walk.
    EdgeWalk,
    /// The FreeSurfer-style closest-point baseline.
    ClosestPoint,
    /// Yezzi and Prince's Eulerian lengths L0 + L1 on the same heat field (no tracing).
    Eulerian,
}

/// How trajectories are traced (tHFS).
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum TrajectoryArg {
    /// RK4 streamlines of the heat gradient.
    Streamline,
    /// The thesis's edge walk (drop score).
    EdgeWalk,
}

impl From<TrajectoryArg> for spdeshape_thickness::trace::Method {
    fn from(a: TrajectoryArg) -> Self {
        match a {
            TrajectoryArg::Streamline => Self::Streamline,
            TrajectoryArg::EdgeWalk => Self::EdgeWalk(spdeshape_thickness::trace::Score::Drop),
        }
    }
}

/// Which surface trajectories start from.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum SideArg {
    /// Pial and white.
    Both,
    /// Pial only.
    Pial,
    /// White only.
    White,
}

value_enum!(
    /// Landmark method.
    MethodArg => spdeshape_landmarks::Method {
        /// Periodic potential diffusion (default).
        Ppd = spdeshape_landmarks::Method::Ppd,
        /// SIWKS distance map and heat-flow entropy (gray-matter tet meshes).
        Mgp = spdeshape_landmarks::Method::Mgp,
        /// Gao et al.'s heat-kernel map.
        Hk = spdeshape_landmarks::Method::Hk,
        /// The spectral heat kernel from 300 non-null eigenpairs (triangle or tet meshes).
        HkSpectral = spdeshape_landmarks::Method::HkSpectral,
        /// Gao et al.'s curvature-weighted map (surfaces).
        Wgp = spdeshape_landmarks::Method::Wgp,
        /// Spectral mixture baseline.
        Sm = spdeshape_landmarks::Method::Sm,
        /// Periodic baseline.
        Periodic = spdeshape_landmarks::Method::Periodic,
        /// RBF baseline.
        Rbf = spdeshape_landmarks::Method::Rbf,
        /// Matérn 5/2 baseline.
        Matern = spdeshape_landmarks::Method::Matern,
        /// Matérn 3/2 baseline.
        Matern32 = spdeshape_landmarks::Method::Matern32,
        /// Mesh saliency (Lee et al. 2005), no GP.
        Saliency = spdeshape_landmarks::Method::Saliency,
    }
);

value_enum!(
    /// PPD base function.
    PpdVariantArg => spdeshape_landmarks::PpdVariant {
        /// The authors' MICCAI 2020 code (default).
        Code = spdeshape_landmarks::PpdVariant::Code,
        /// The thesis's Eq. 5.30 read literally.
        Thesis = spdeshape_landmarks::PpdVariant::Thesis,
        /// Physically consistent.
        Physical = spdeshape_landmarks::PpdVariant::Physical,
    }
);

value_enum!(
    /// The weight `W` of `K = T W T`.
    WeightArg => spdeshape_landmarks::kernels::Weight {
        /// Row sums of `|T|` (PSD; default).
        Abs = spdeshape_landmarks::kernels::Weight::AbsRowSum,
        /// The signed mean of the directed row (the authors' code).
        SignedMean = spdeshape_landmarks::kernels::Weight::SignedMean,
    }
);

/// HKS normalization.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum HksNormArg {
    /// As it is.
    None,
    /// Divided by the heat trace (the paper's scaled HKS).
    Trace,
    /// Divided by the mass-weighted total (the authors' ComputeHKS.m).
    Mass,
}

value_enum!(
    /// The W-GP weight.
    WgpWeightArg => spdeshape_landmarks::WgpWeight {
        /// Half Gaussian, half mean curvature (the paper; default).
        Curvature = spdeshape_landmarks::WgpWeight::Curvature,
        /// Surface variation over 10 neighbours (the released code).
        SurfaceVariation = spdeshape_landmarks::WgpWeight::SurfaceVariation,
    }
);

/// The operators' options shared by `spectrum`, `describe`, `thfs` and `landmarks`.
#[derive(Args, Clone, Debug)]
pub struct FemArgs {
    /// Mass matrix (the thesis-* ones: tets only, for reproducing the thesis).
    #[arg(long, value_enum, default_value = "consistent")]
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

value_enum!(
    /// A per-subject feature of `cohort classify`.
    FeatureArg => spdeshape_cohort::FeatureKind {
        /// The tHFS vector form, coded by the grouped tHFS.
        Thfs = spdeshape_cohort::FeatureKind::Thfs,
        /// Thickness per input vertex, on the --template's vertices (or paired by index
        /// when every subject has one shared triangulation).
        Thickness = spdeshape_cohort::FeatureKind::Thickness,
        /// The per-vertex file named by --field, on the template like thickness.
        Field = spdeshape_cohort::FeatureKind::Field,
        /// Mean thickness per region of --annot on the template (FreeSurfer's aparcstats).
        Regions = spdeshape_cohort::FeatureKind::Regions,
        /// SIWKS at the landmarks.
        Siwks = spdeshape_cohort::FeatureKind::Siwks,
        /// WKS at the landmarks.
        Wks = spdeshape_cohort::FeatureKind::Wks,
        /// SIHKS at the landmarks.
        Sihks = spdeshape_cohort::FeatureKind::Sihks,
    }
);

value_enum!(
    /// How a landmark matrix becomes one vector.
    ModeArg => spdeshape_learn::Mode {
        /// Principal axes, sign-fixed, flattened.
        PcaAxes = spdeshape_learn::Mode::PcaAxes,
        /// The covariance's scaled upper triangle.
        PcaCov = spdeshape_learn::Mode::PcaCov,
        /// The rows in landmark order.
        Concat = spdeshape_learn::Mode::Concat,
    }
);

value_enum!(
    /// Pooling of the grouped-tHFS codes.
    PoolingArg => spdeshape_learn::Pooling {
        /// The segment codes concatenated.
        Concat = spdeshape_learn::Pooling::Concat,
        /// The largest |code| per atom.
        Max = spdeshape_learn::Pooling::Max,
    }
);

value_enum!(
    /// A colour map.
    ColormapArg => spdeshape_render::Colormap {
        /// Perceptually uniform, dark blue to yellow.
        Viridis = spdeshape_render::Colormap::Viridis,
        /// Perceptually uniform, black to light yellow.
        Magma = spdeshape_render::Colormap::Magma,
        /// Diverging blue-grey-red, for signed fields.
        Coolwarm = spdeshape_render::Colormap::Coolwarm,
        /// Black to white.
        Gray = spdeshape_render::Colormap::Gray,
    }
);

value_enum!(
    /// A named view (RAS coordinates).
    ViewArg => spdeshape_render::View {
        /// From outside the hemisphere (the side of the mesh's centroid).
        Lateral = spdeshape_render::View::Lateral,
        /// From the midline.
        Medial = spdeshape_render::View::Medial,
        /// From anterior (+y).
        Front = spdeshape_render::View::Front,
        /// From posterior (-y).
        Back = spdeshape_render::View::Back,
        /// From above (+z), anterior up.
        Top = spdeshape_render::View::Top,
        /// From below (-z), anterior up.
        Bottom = spdeshape_render::View::Bottom,
    }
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
