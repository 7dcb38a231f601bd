//! The smallest eigenpairs of `K φ = λ M φ` for the operators of `spdeshape-fem`, and
//! the spectrum files.
//!
//! One front door: [`eigenpairs`] takes an [`EigenRequest`] (how many pairs, [`Pairs`], and
//! the solver's settings) and returns the [`Spectrum`] (`0 = λ_0 <= λ_1 <= ...` with
//! `M`-orthonormal eigenvectors, `Φᵀ M Φ = I`) and an [`EigenReport`]: the
//! [`Diagnostics`] that say whether to trust the result (residuals, orthonormality, the
//! inertia [`Certificate`]s) apart from the [`Profile`] that says where the time went.
//!
//! The solver is shift-invert thick-restart block Lanczos on a METIS-ordered supernodal
//! Cholesky factorization of `K − σM` (σ < 0, `spdeshape-sparse`); small problems
//! (`n <= 400`) are solved densely. Every pair's residual
//! `‖Kφ − λMφ‖ / (max(λ, u) ‖Mφ‖)`, `u = |Ω|^(−2/d)` the unit of the eigenvalues (of the
//! pair's component), does not change when the mesh is scaled. Each connected component is
//! solved on its own, in its own units (docs/math.md §13).
//!
//! [`read_spectrum`] and [`write_spectrum`] keep a spectrum beside its mesh ([`store`]);
//! [`dense_eigenpairs`] is the dense reference the tests check the solver against.
//!
//! Conventions follow `spdeshape-fem`: `K` symmetric PSD with `K·1 = 0`, `M` SPD.
#![doc(html_no_source)]

mod dense;
mod driver;
mod lanczos;
pub mod store;

pub use dense::dense_eigenpairs;
use spdeshape_fem::FemOperators;
use spdeshape_sparse::{component_labels, memory, FactorInfo, SparseError};
pub use store::{read_spectrum, write_spectrum, SpectrumHeader};

use faer::{Mat, Par};

/// Why a solve failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SpectrumError {
    /// More eigenpairs than the mesh has vertices.
    #[error(
        "{k} eigenpairs were asked for but the mesh has only {n} vertices; ask for at most {n}"
    )]
    TooManyEigenpairs {
        /// Requested.
        k: usize,
        /// Matrix order.
        n: usize,
    },
    /// A parameter out of range.
    #[error("invalid parameter: {0}")]
    Parameter(String),
    /// A factorization, an ordering or a memory estimate failed (zero mass, a pivot that
    /// is not positive, the memory limit).
    #[error(transparent)]
    Sparse(#[from] SparseError),
    /// The iteration stopped before every pair converged.
    #[error("the eigensolver did not converge: {0}")]
    NoConvergence(String),
    /// Inconsistent inputs.
    #[error("{0}")]
    Shape(String),
    /// A spectrum file could not be written or read back (the message names the file).
    #[error("{0}")]
    File(String),
}

impl SpectrumError {
    /// A failed pivot's row renumbered through `rows` ([`SparseError::renumber`]); other
    /// errors unchanged.
    pub(crate) fn renumber(self, rows: &[usize]) -> Self {
        match self {
            SpectrumError::Sparse(e) => SpectrumError::Sparse(e.renumber(rows)),
            other => other,
        }
    }
}

/// How many eigenpairs to compute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pairs {
    /// The `k` smallest, null pairs (`λ = 0`, one per connected component) included.
    Smallest(usize),
    /// The `n` smallest above the null pairs, with the null pairs before them: `n + c`
    /// pairs for a mesh of `c` connected components ([`spdeshape_sparse::pattern_components`]
    /// of `K`). This is what every `-k` of the command line counts (docs/math.md §0).
    BeyondNull(usize),
}

/// What to compute and how: the count ([`Pairs`]) and the solver's settings. `Default` asks
/// for 50 pairs beyond the null ones.
#[derive(Clone, Debug, PartialEq)]
pub struct EigenRequest {
    /// How many pairs.
    pub pairs: Pairs,
    /// Shift; `None` = `−0.01 |Ω|^(−2/d)` (`|Ω| = 1ᵀM1`, `d` the mesh dimension), which is
    /// negative, scales like the eigenvalues and lies well below `λ_1` for ordinary shapes.
    pub sigma: Option<f64>,
    /// Lanczos block size (vectors per operator application); `0` = 8.
    pub block: usize,
    /// Basis size; `None` = `max(min(3k, 2k + 100), k + 3·block)` rounded up to a multiple
    /// of the block (3k rather than 2k: on the 52³ cube, k = 50, it cut the solves from 346
    /// to 314 and the restarts from 6 to 2).
    pub basis: Option<usize>,
    /// Convergence: `‖A y − θ y‖ <= tol·θ` for the shift-inverted operator.
    pub tol: f64,
    /// Restarts before giving up.
    pub max_restarts: usize,
    /// Largest acceptable residual `‖Kφ − λMφ‖ / (max(λ, u) ‖Mφ‖)` (`u = |Ω|^(−2/d)`); when the iteration
    /// converges above it, it runs again with a 100x tighter `tol` (down to 1e-14).
    pub residual_target: f64,
    /// Seed of the start block.
    pub seed: u64,
    /// Threads for factorization and dense kernels.
    pub par: Par,
    /// Certify that no eigenvalue was missed ([`Certificate`]: Sylvester's law of inertia
    /// on `K − σ'M`, σ' between `λ_k` and `λ_{k+1}`), recovering missed pairs by
    /// deflated Lanczos when the count disagrees. Lanczos path only; the dense path
    /// computes the whole spectrum.
    pub certify: bool,
    /// Directions the Lanczos iteration is kept away from (`#V by j`, the mesh's vertex
    /// numbering; `None` for none), to make it miss eigenpairs on purpose and see the
    /// certificate catch them: every block is deflated against `L⁻¹ P M X`, the
    /// operator's images of `X`, which for eigenvectors `X` excludes exactly them. The
    /// certificate's recovery does not apply it.
    pub exclude: Option<Mat<f64>>,
}

impl Default for EigenRequest {
    fn default() -> Self {
        EigenRequest {
            pairs: Pairs::BeyondNull(50),
            sigma: None,
            block: 0,
            basis: None,
            tol: 1e-10,
            max_restarts: 300,
            residual_target: 1e-9,
            seed: 42,
            par: Par::rayon(0),
            certify: true,
            exclude: None,
        }
    }
}

impl EigenRequest {
    /// The default settings for the `k` smallest pairs, null pairs included.
    pub fn smallest(k: usize) -> Self {
        EigenRequest {
            pairs: Pairs::Smallest(k),
            ..Default::default()
        }
    }

    /// The default settings for `n` pairs beyond the null ones ([`Pairs::BeyondNull`]).
    pub fn beyond_null(n: usize) -> Self {
        EigenRequest {
            pairs: Pairs::BeyondNull(n),
            ..Default::default()
        }
    }
}

/// Eigenpairs, ascending.
#[derive(Clone, Debug)]
pub struct Spectrum {
    /// `k` eigenvalues, ascending.
    pub values: Vec<f64>,
    /// `#V by k`, column `i` the eigenvector of `values[i]`, `M`-orthonormal.
    pub vectors: Mat<f64>,
}

/// What the eigensolver did: whether to trust the result, and where the time went. On a
/// mesh of several connected components (each solved alone), `sigma`, `block`, `basis` and
/// `factor` describe the largest component's solve; counts, times and residuals cover all
/// of them.
#[derive(Clone, Debug, Default)]
pub struct EigenReport {
    /// What was solved and how well.
    pub diagnostics: Diagnostics,
    /// Counts and timings.
    pub profile: Profile,
}

/// Whether to trust a spectrum: the method and its settings, the residuals, the
/// orthonormality and the inertia certificates.
#[derive(Clone, Debug, Default)]
pub struct Diagnostics {
    /// `"lanczos"` or `"dense"`.
    pub method: &'static str,
    /// The shift used.
    pub sigma: f64,
    /// Block size (vectors per operator application).
    pub block: usize,
    /// Basis size.
    pub basis: usize,
    /// Thick restarts.
    pub restarts: usize,
    /// Lanczos passes: 1, plus one per tighter retry when the residuals missed
    /// `residual_target`.
    pub passes: usize,
    /// `‖Kφ − λMφ‖ / (max(λ, u) ‖Mφ‖)` (`u = |Ω|^(−2/d)`) per pair.
    pub residuals: Vec<f64>,
    /// Largest of `residuals`.
    pub max_residual: f64,
    /// `max_ij |φ_iᵀ M φ_j − δ_ij|`.
    pub orthonormality_error: f64,
    /// Eigenvalues below `1e-6 |Ω|^(−2/d)`: the number of connected components.
    pub zero_eigenvalues: usize,
    /// Every pair met the tolerance.
    pub converged: bool,
    /// The inertia certificates, one per connected component solved by Lanczos (empty
    /// when `certify` is off or every component was solved densely).
    pub certificates: Vec<Certificate>,
}

impl Diagnostics {
    /// One line on the inertia certificates, `None` when none was made: the count below
    /// the shift(s), the computed pairs there, whether any was missed, and the pairs the
    /// recovery found.
    pub fn certificate_summary(&self) -> Option<String> {
        let c = &self.certificates;
        if c.is_empty() {
            return None;
        }
        let (count, computed): (usize, usize) = c
            .iter()
            .fold((0, 0), |(a, b), x| (a + x.count, b + x.computed));
        let recovered: usize = c.iter().map(|x| x.recovered).sum();
        let seconds: f64 = c.iter().map(|x| x.seconds).sum();
        let shift = if c.len() == 1 {
            format!("below sigma' = {:.6e}", c[0].shift)
        } else {
            format!("below each of {} components' shifts", c.len())
        };
        Some(format!(
            "certificate: {count} eigenvalues {shift} by Sylvester's law of inertia, {computed} computed there{}{} ({seconds:.2} s)",
            if c.iter().all(|x| x.holds()) { ": none missed" } else { ": SOME MISSED" },
            if recovered > 0 { format!("; {recovered} pair(s) the first iteration had missed were recovered") } else { String::new() }
        ))
    }
}

/// Where the eigensolver's time went.
#[derive(Clone, Debug, Default)]
pub struct Profile {
    /// Factorization sizes and timings (Lanczos only).
    pub factor: FactorInfo,
    /// Seconds in the iteration and the final extraction.
    pub eigensolve_seconds: f64,
    /// Seconds applying the shift-inverted operator (triangular solves and `M` products).
    pub apply_seconds: f64,
    /// Seconds reorthogonalizing against the basis (block Gram–Schmidt).
    pub orthogonalize_seconds: f64,
    /// Seconds orthonormalizing inside each new block.
    pub qr_seconds: f64,
    /// Seconds in Rayleigh–Ritz steps, thick restarts and the Ritz vectors' extraction.
    pub ritz_seconds: f64,
    /// Floating-point operations of the full reorthogonalization passes (`4 n c b` per
    /// pass against `c` basis vectors).
    pub orthogonalize_flops: f64,
    /// Bytes of basis the reorthogonalization passes read (`16 n c`).
    pub orthogonalize_bytes: f64,
    /// Seconds mapping vectors back, Rayleigh quotients and residuals (`K φ`, `M φ`).
    pub finish_seconds: f64,
    /// Block operator applications.
    pub block_applications: usize,
    /// Single-vector solves done (`block_applications · block` + the final extraction).
    pub solves: usize,
}

impl Profile {
    /// Adds another solve's counts and timings (not its factorization).
    pub(crate) fn add(&mut self, o: &Profile) {
        self.eigensolve_seconds += o.eigensolve_seconds;
        self.apply_seconds += o.apply_seconds;
        self.orthogonalize_seconds += o.orthogonalize_seconds;
        self.qr_seconds += o.qr_seconds;
        self.ritz_seconds += o.ritz_seconds;
        self.orthogonalize_flops += o.orthogonalize_flops;
        self.orthogonalize_bytes += o.orthogonalize_bytes;
        self.finish_seconds += o.finish_seconds;
        self.block_applications += o.block_applications;
        self.solves += o.solves;
    }
}

impl EigenReport {
    /// Adds one Lanczos run's counts and timings (blocks of `block`, `k` pairs extracted).
    pub(crate) fn add_run(&mut self, out: &lanczos::LanczosOut, block: usize, k: usize) {
        self.diagnostics.restarts += out.restarts;
        let p = &mut self.profile;
        p.apply_seconds += out.t_apply;
        p.orthogonalize_seconds += out.t_orth;
        p.qr_seconds += out.t_qr;
        p.ritz_seconds += out.t_ritz;
        p.orthogonalize_flops += out.orth_flops;
        p.orthogonalize_bytes += out.orth_bytes;
        p.block_applications += out.block_applications;
        p.solves += out.block_applications * block + k;
    }
}

/// A certificate that no eigenvalue was missed: the `L D Lᵀ` factorization of
/// `K − σ'M` (no pivoting, the solver's ordering) has exactly `count` negative pivots,
/// which by Sylvester's law of inertia is the number of eigenvalues of `K φ = λ M φ`
/// below `σ'`. It holds when that equals `computed`, the eigenvalues the solver found
/// below `σ'`; then the reported pairs are the smallest ones, none skipped. The shift
/// `σ'` lies between the computed `λ_k` and the solver's upper bound of `λ_{k+1}`.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Certificate {
    /// The shift `σ'` (the mesh's units).
    pub shift: f64,
    /// Negative pivots of `L D Lᵀ = K − σ'M`: eigenvalues below `σ'`.
    pub count: usize,
    /// Computed eigenvalues below `σ'` (after any recovery).
    pub computed: usize,
    /// Eigenvalues below `λ_k` that the first iteration had missed and the recovery found
    /// (ties with `λ_k`, a multiple eigenvalue across the `k`-th, are not counted: any `k`
    /// of a tie are the `k` smallest).
    pub recovered: usize,
    /// Seconds of the inertia factorization(s) and the recovery.
    pub seconds: f64,
}

impl Certificate {
    /// The count agrees: no eigenvalue below `σ'` was missed.
    pub fn holds(&self) -> bool {
        self.count == self.computed
    }
}

/// The eigenpairs a request asks for, with the report of the solve.
/// `progress(converged, k)` is called as pairs converge (`k` the total count).
///
/// # Errors
/// [`SpectrumError::TooManyEigenpairs`] when more pairs than vertices are asked for;
/// [`SpectrumError::Parameter`] for none, or for [`Pairs::BeyondNull`] beyond what the mesh's
/// components leave; [`SparseError::ZeroMass`] for unreferenced vertices;
/// [`SpectrumError::NoConvergence`] when the restarts run out (the message gives the
/// residuals reached).
pub fn eigenpairs(
    ops: &FemOperators,
    request: &EigenRequest,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<(Spectrum, EigenReport), SpectrumError> {
    let (kmat, mmat) = (&ops.stiffness, &ops.mass);
    let n = kmat.nrows();
    // The components once: they count the null pairs and split the solve.
    let (labels, count) = component_labels(kmat);
    let k = match request.pairs {
        Pairs::Smallest(k) => k,
        Pairs::BeyondNull(non_null) => {
            if non_null == 0 {
                return Err(SpectrumError::Parameter(
                    "at least one non-null eigenpair is needed".into(),
                ));
            }
            let c = count;
            if non_null + c > n {
                return Err(SpectrumError::Parameter(format!(
                    "{non_null} non-null eigenpairs were asked for but the mesh has only {n} vertices in {c} connected component(s); ask for at most {}",
                    n.saturating_sub(c)
                )));
            }
            non_null + c
        }
    };
    if k == 0 {
        return Err(SpectrumError::Parameter("k must be at least 1".into()));
    }
    if k > n {
        return Err(SpectrumError::TooManyEigenpairs { k, n });
    }
    if !(request.tol > 0.0 && request.tol < 1.0) {
        return Err(SpectrumError::Parameter(format!(
            "tol must be in (0, 1), got {}",
            request.tol
        )));
    }
    // Zero mass rows come from vertices no element uses.
    let ms = mmat.symbolic();
    for j in 0..n {
        let diag = (ms.col_ptr()[j]..ms.col_ptr()[j + 1])
            .find(|&p| ms.row_idx()[p] == j)
            .map(|p| mmat.val()[p])
            .unwrap_or(0.0);
        if diag <= 0.0 {
            return Err(SparseError::ZeroMass(j).into());
        }
    }
    // The eigenvectors alone, before anything else is spent on an absurd k.
    memory::reserve(
        &format!("{k} eigenvectors of {n} vertices"),
        memory::bytes_of(n as u128 * k as u128, 8),
    )?;
    if count == 1 {
        driver::connected(ops, request, k, progress)
    } else {
        driver::by_component(ops, &labels, count, request, k, progress)
    }
}
