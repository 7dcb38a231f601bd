//! The eigensolver behind [`crate::eigenpairs`]: one connected problem in normalised units
//! ([`connected`]), several components merged exactly ([`by_component`]), the inertia
//! certificate and its recovery ([`certify`]), and the final Rayleigh–Ritz extraction
//! ([`finish`]). docs/math.md §13 states the units and the certificate.
use std::time::Instant;

use faer::reborrow::*;
use faer::sparse::SparseColMat;
use faer::{Mat, Par};
use spdeshape_fem::FemOperators;
use spdeshape_sparse::products::{gemm_tn, sym_spmm, sym_spmm_with};
use spdeshape_sparse::{
    combine, memory, pack, permute, Analysis, Factorization, SparseError, LANES,
};

use crate::{
    dense_eigenpairs, lanczos, Certificate, EigenReport, EigenRequest, Spectrum, SpectrumError,
};

/// Several components: each is solved on its own ([`connected`], in its own units, so
/// parts of very different sizes are each solved at their own scale) and the pairs merged,
/// null pairs first, then ascending. A component is first asked for its share of the `k`
/// pairs by Weyl's law (the count below `Λ` grows like `|Ω_c| Λ^(d/2)`, so the share is its
/// fraction of the measure, with a margin); while a component's largest computed
/// eigenvalue is at or below the merged `k`-th one, more may hide there, and its count is
/// doubled (up to its vertices). The merge is therefore exact: the result is the `k`
/// smallest of the whole spectrum.
pub(crate) fn by_component(
    ops: &FemOperators,
    labels: &[usize],
    count: usize,
    params: &EigenRequest,
    k: usize,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<(Spectrum, EigenReport), SpectrumError> {
    let n = labels.len();
    let mut members: Vec<Vec<usize>> = vec![Vec::new(); count];
    for (v, &c) in labels.iter().enumerate() {
        members[c].push(v);
    }
    let ms = ops.mass.symbolic();
    let mut measure = vec![0.0f64; count];
    for j in 0..n {
        let col: f64 = ops.mass.val()[ms.col_ptr()[j]..ms.col_ptr()[j + 1]]
            .iter()
            .sum();
        measure[labels[j]] += col;
    }
    let total: f64 = measure.iter().sum();
    let mut want: Vec<usize> = (0..count)
        .map(|c| {
            let share = (1.25 * k as f64 * measure[c] / total).ceil() as usize;
            (share + 3).min(members[c].len())
        })
        .collect();
    let mut solved: Vec<Option<(Spectrum, EigenReport, f64)>> = vec![None; count];
    loop {
        for c in 0..count {
            if solved[c]
                .as_ref()
                .is_some_and(|s| s.0.values.len() == want[c])
            {
                continue;
            }
            let sub = spdeshape_fem::restrict(ops, &members[c])
                .map_err(|e| SpectrumError::Shape(e.to_string()))?;
            let (spec, info) = connected(&sub, params, want[c], &mut |_, _| {})
                .map_err(|e| e.renumber(&members[c]))?;
            let (unit, _) = units(&sub)?;
            solved[c] = Some((spec, info, unit));
            let done: usize = solved.iter().flatten().map(|s| s.0.values.len()).sum();
            progress(done.min(k), k);
        }
        let merged = merge_order(&solved);
        let cut = merged.get(k - 1).map_or(f64::INFINITY, |m| m.2);
        let mut again = false;
        for c in 0..count {
            let Some((spec, _, _)) = &solved[c] else {
                continue;
            };
            let largest = spec.values.last().copied().unwrap_or(f64::NEG_INFINITY);
            if want[c] < members[c].len() && largest <= cut {
                want[c] = (2 * want[c]).min(members[c].len());
                again = true;
            }
        }
        if !again {
            let mut values = Vec::with_capacity(k);
            let mut vectors = Mat::<f64>::zeros(n, k);
            let mut info = EigenReport::default();
            info.diagnostics.converged = true;
            info.diagnostics.method = "dense";
            let largest = (0..count)
                .max_by(|&a, &b| measure[a].total_cmp(&measure[b]))
                .unwrap_or(0);
            for (c, s) in solved.iter().enumerate() {
                let Some((_, ci, _)) = s else { continue };
                if ci.diagnostics.method == "lanczos" {
                    info.diagnostics.method = "lanczos";
                }
                if c == largest {
                    info.diagnostics.sigma = ci.diagnostics.sigma;
                    info.diagnostics.block = ci.diagnostics.block;
                    info.diagnostics.basis = ci.diagnostics.basis;
                    info.profile.factor = ci.profile.factor.clone();
                }
                info.profile.add(&ci.profile);
                info.diagnostics.restarts += ci.diagnostics.restarts;
                info.diagnostics.passes = info.diagnostics.passes.max(ci.diagnostics.passes);
                info.diagnostics.orthonormality_error = info
                    .diagnostics
                    .orthonormality_error
                    .max(ci.diagnostics.orthonormality_error);
                info.diagnostics
                    .certificates
                    .extend(ci.diagnostics.certificates.iter().cloned());
            }
            for (col, &(null, c, value, i)) in merged.iter().take(k).enumerate() {
                let Some((spec, ci, _)) = &solved[c] else {
                    continue;
                };
                values.push(value);
                info.diagnostics.residuals.push(ci.diagnostics.residuals[i]);
                info.diagnostics.zero_eigenvalues += usize::from(null);
                for (r, &v) in members[c].iter().enumerate() {
                    vectors[(v, col)] = spec.vectors[(r, i)];
                }
            }
            info.diagnostics.max_residual = info
                .diagnostics
                .residuals
                .iter()
                .copied()
                .fold(0.0, f64::max);
            return Ok((Spectrum { values, vectors }, info));
        }
    }
}

/// Every computed pair as `(null, component, λ, index)`, null pairs (`|λ| <= 1e-6 u_c`, in
/// their own component's units) first, then by eigenvalue, ties by component and index.
fn merge_order(solved: &[Option<(Spectrum, EigenReport, f64)>]) -> Vec<(bool, usize, f64, usize)> {
    let mut all: Vec<(bool, usize, f64, usize)> = solved
        .iter()
        .enumerate()
        .filter_map(|(c, s)| s.as_ref().map(|s| (c, s)))
        .flat_map(|(c, (spec, _, unit))| {
            spec.values
                .iter()
                .enumerate()
                .map(move |(i, &l)| (l.abs() <= 1e-6 * unit, c, l, i))
        })
        .collect();
    all.sort_by(|a, b| {
        b.0.cmp(&a.0)
            .then(a.2.total_cmp(&b.2))
            .then(a.1.cmp(&b.1))
            .then(a.3.cmp(&b.3))
    });
    all
}

/// `a` with every stored value multiplied by `s`.
fn scaled(a: &SparseColMat<usize, f64>, s: f64) -> SparseColMat<usize, f64> {
    let mut out = a.clone();
    out.val_mut().iter_mut().for_each(|v| *v *= s);
    out
}

/// `K̂ = ks·K` and `M̂ = ms·M` without copying `K` and `M`.
struct Pencil<'a> {
    k: &'a SparseColMat<usize, f64>,
    m: &'a SparseColMat<usize, f64>,
    ks: f64,
    ms: f64,
}

impl Pencil<'_> {
    /// `a·M̂ + b·K̂` ([`combine`]).
    fn combine(&self, a: f64, b: f64) -> Result<SparseColMat<usize, f64>, SpectrumError> {
        Ok(combine(self.m, self.k, a * self.ms, b * self.ks)?)
    }
}

/// The scale of a connected problem: `u = |Ω|^(−2/d)` (`|Ω| = 1ᵀM1`), the unit of its
/// eigenvalues, and `c = |Ω|/#V`, the mean mass of a vertex.
fn units(ops: &FemOperators) -> Result<(f64, f64), SpectrumError> {
    let total: f64 = ops.mass.val().iter().sum();
    let d = ops.info.dim.max(1) as f64;
    let unit = total.abs().powf(-2.0 / d);
    let c = total / ops.mass.nrows().max(1) as f64;
    if !(unit.is_finite() && unit > 0.0 && c.is_finite() && c > 0.0) {
        return Err(SpectrumError::Parameter(format!(
            "the mesh's measure {total:e} is not a positive finite number; rescale the coordinates"
        )));
    }
    Ok((unit, c))
}

/// One connected problem, solved in scale-normalised units (docs/math.md §13): the solver
/// works on `M̂ = M/c` and `K̂ = K/(u c)` ([`units`]), whose eigenvalues `λ̂ = λ/u` and
/// `M̂`-orthonormal vectors `φ̂ = √c φ` do not depend on the mesh's size; the shift, the
/// tolerances and the null threshold are set in those units, and the results are mapped
/// back before they are returned.
pub(crate) fn connected(
    ops: &FemOperators,
    params: &EigenRequest,
    k: usize,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<(Spectrum, EigenReport), SpectrumError> {
    let n = ops.stiffness.nrows();
    let (unit, c) = units(ops)?;
    // K̂ and M̂ as the caller's matrices with their scales (copies would add two
    // matrices to the peak memory).
    let pencil = Pencil {
        k: &ops.stiffness,
        m: &ops.mass,
        ks: 1.0 / (unit * c),
        ms: 1.0 / c,
    };
    let sigma = params.sigma.map_or(-0.01, |s| s / unit);
    if !(sigma.is_finite() && sigma < 0.0) {
        return Err(SpectrumError::Parameter(format!(
            "sigma must be negative (K − σM must be positive definite), got {}",
            sigma * unit
        )));
    }
    let mut info = EigenReport::default();
    info.diagnostics.sigma = sigma * unit;
    let par = params.par;
    let block = if params.block == 0 { 8 } else { params.block };
    let basis = params
        .basis
        .unwrap_or_else(|| (3 * k).min(2 * k + 100).max(k + 3 * block).div_ceil(block) * block);
    // Small problems, and k so close to #V that no Krylov basis fits, are solved densely.
    let dense = n <= 400 || (params.basis.is_none() && basis + block > n && n <= 5000);
    if dense {
        // K, M, their factor and the projected matrix with its eigenvectors.
        memory::reserve(
            &format!("the dense eigenproblem of {n} vertices"),
            memory::bytes_of(5 * n as u128 * n as u128, 8),
        )?;
    } else {
        // The basis with the next block, and five n × k arrays in the final extraction.
        memory::reserve(
            &format!("the Lanczos basis of {basis} vectors and {k} eigenvectors for {n} vertices"),
            memory::bytes_of(
                n as u128 * (basis as u128 + 2 * block as u128 + 5 * k as u128),
                8,
            ),
        )?;
    }
    let result = if dense {
        info.diagnostics.method = "dense";
        info.diagnostics.converged = true;
        let (khat, mhat) = (scaled(pencil.k, pencil.ks), scaled(pencil.m, pencil.ms));
        let (_, vectors) = dense_eigenpairs(&khat, &mhat, k)?;
        finish(&pencil, vectors, par)
    } else {
        info.diagnostics.method = "lanczos";
        if basis < k + 2 * block || basis % block != 0 || basis + block > n {
            return Err(SpectrumError::Parameter(format!(
                "basis {basis} must be a multiple of the block {block}, at least k + 2·block = {} and at most #V − block = {}",
                k + 2 * block,
                n.saturating_sub(block)
            )));
        }
        info.diagnostics.block = block;
        info.diagnostics.basis = basis;
        let shifted = pencil.combine(-sigma, 1.0)?;
        let analysis = Analysis::new(&shifted)?;
        let factor = analysis
            .factor_many(&[&shifted], par)
            .map_err(|e| {
                if params.sigma.is_some() {
                    e.in_matrix(
                        &format!("K − σM with the given σ = {:.4e}", sigma * unit),
                        "σ must be negative (below the smallest eigenvalue, 0)",
                    )
                } else {
                    e.in_matrix(
                        &format!(
                            "K − σM (σ = {:.4e}, the default −0.01·|Ω|^(−2/d))",
                            sigma * unit
                        ),
                        "look for degenerate or repeated elements at that vertex (`spdeshape info` lists them)",
                    )
                }
            })?
            .remove(0);
        // Rebuilt in the rare recovery that needs it: not held through the iteration.
        drop(shifted);
        // What the ordering, the analysis and the shifted matrix freed goes back before the
        // basis is allocated (112 MiB on the 52³ cube, docs/benchmarks.md).
        memory::trim();
        info.profile.factor = factor.info.clone();
        let t1 = Instant::now();
        let (perm, iperm) = factor.perms();
        // P M̂ Pᵀ: on the analysis's pattern when M has that of K − σM (P1 elements: K and
        // M share one pattern), its values alone; a copy of the pattern otherwise.
        let (mp_values, mp_owned);
        let mp = match analysis.permuted_values(pencil.m, pencil.ms) {
            Some(v) => {
                mp_values = v;
                faer::sparse::SparseColMatRef::new(analysis.permuted_pattern(), &mp_values)
            }
            None => {
                let mut m = permute(pencil.m, perm, iperm);
                m.val_mut().iter_mut().for_each(|v| *v *= pencil.ms);
                mp_owned = m;
                mp_owned.as_ref()
            }
        };
        let op = lanczos::Operator {
            factor: &factor,
            mass: mp,
            par,
        };
        let excluded = match &params.exclude {
            None => Mat::<f64>::zeros(n, 0),
            Some(x) if x.nrows() == n && x.ncols() < n => {
                let j = x.ncols();
                let mut px = Mat::<f64>::zeros(n, j);
                for c in 0..j {
                    for (new, &old) in perm.iter().enumerate() {
                        px[(new, c)] = x[(old, c)];
                    }
                }
                let mut y = Mat::<f64>::zeros(n, j);
                sym_spmm(mp, px.as_ref(), y.as_mut());
                factor.l_solve(y.as_mut());
                lanczos::orthonormalize(y, par)
            }
            Some(x) => {
                return Err(SpectrumError::Parameter(format!(
                    "the excluded directions are {} by {}; they must be #V = {n} by fewer than #V",
                    x.nrows(),
                    x.ncols()
                )))
            }
        };
        // The operator tolerance bounds the generalized residual only up to the factor's
        // conditioning; when the true residuals miss the target, iterate again tighter.
        // A tighter pass that does not converge (rounding sets a floor) leaves the last
        // converged result standing.
        let mut tol = params.tol;
        let mut last: Option<(Finished, lanczos::Columns, f64)> = None;
        let (r, y, next_theta) = loop {
            let lp = lanczos::LanczosParams {
                k,
                block,
                basis,
                tol,
                max_restarts: params.max_restarts,
                seed: params.seed,
            };
            let out = lanczos::run(&op, &lp, excluded.as_ref(), progress)?;
            info.diagnostics.passes += 1;
            info.add_run(&out, block, k);
            if !out.converged {
                if let Some(r) = last.take() {
                    break r;
                }
            }
            info.diagnostics.converged = out.converged;
            let tf = Instant::now();
            let r = finish(&pencil, to_mesh_space(&factor, out.y.as_ref()), par);
            info.profile.finish_seconds += tf.elapsed().as_secs_f64();
            // Null pairs are left out of the retry decision: their residual is measured
            // against the floor max(λ̂, 1) and stays at rounding level.
            let worst = r
                .values
                .iter()
                .zip(&r.residuals)
                .filter(|(l, _)| l.abs() > 1e-6)
                .map(|(_, x)| *x)
                .fold(0.0, f64::max);
            if worst <= params.residual_target || tol <= 1e-14 || !out.converged {
                break (r, out.y, out.next_theta);
            }
            tol *= 1e-2;
            last = Some((r, out.y, out.next_theta));
        };
        let r = if params.certify && info.diagnostics.converged {
            let upper = if next_theta > 0.0 {
                sigma + 1.0 / next_theta
            } else {
                f64::INFINITY
            };
            // The shift-invert factor goes before the count's factor is made (two factors
            // of 90M entries at once doubled the peak on the 52³ cube); the recovery, rarely
            // needed, makes it again.
            drop(factor);
            let ctx = CertifyContext {
                analysis: &analysis,
                sigma,
                mass: mp,
                pencil: &pencil,
                k,
                block,
                tol,
                params,
            };
            let (r, mut cert) = certify(&ctx, r, y, upper, &mut info)?;
            cert.shift *= unit;
            info.diagnostics.certificates.push(cert);
            r
        } else {
            r
        };
        info.profile.eigensolve_seconds = t1.elapsed().as_secs_f64();
        r
    };
    let Finished {
        values: mut vals,
        vectors: mut out,
        residuals,
        max_residual,
        orthonormality_error,
    } = result;
    info.diagnostics.residuals = residuals;
    info.diagnostics.max_residual = max_residual;
    info.diagnostics.orthonormality_error = orthonormality_error;
    info.diagnostics.zero_eigenvalues = vals.iter().filter(|&&l| l.abs() <= 1e-6).count();
    vals.iter_mut().for_each(|l| *l *= unit);
    let back = 1.0 / c.sqrt();
    for j in 0..k {
        out.col_mut(j).iter_mut().for_each(|v| *v *= back);
    }
    if !info.diagnostics.converged {
        return Err(SpectrumError::NoConvergence(format!(
            "{} restarts; largest residual {:.2e}; raise max_restarts or the basis size",
            info.diagnostics.restarts, info.diagnostics.max_residual
        )));
    }
    Ok((
        Spectrum {
            values: vals,
            vectors: out,
        },
        info,
    ))
}

/// `φ = Pᵀ L⁻ᵀ y` for Lanczos vectors `y` (`n by j`, the operator's space).
fn to_mesh_space(factor: &Factorization, y: faer::MatRef<'_, f64>) -> Mat<f64> {
    let (n, j) = (y.nrows(), y.ncols());
    let iperm = factor.perms().1;
    let mut phi = Mat::<f64>::zeros(n, j);
    if factor.rows_solves() {
        // Blocks of LANES columns straight from y into row-major order and back out
        // through the permutation: no copy of y.
        let w = LANES;
        let mut rows = factor.take_vec(n * w);
        for c0 in (0..j).step_by(w) {
            let m = w.min(j - c0);
            pack(y, c0, m, &mut rows);
            factor.lt_solve_rows(&mut rows);
            // One row of the block (one cache line) per vertex, written to m columns.
            let mut dst: Vec<&mut [f64]> = phi
                .as_mut()
                .subcols_mut(c0, m)
                .col_iter_mut()
                .map(|c| {
                    c.try_as_col_major_mut()
                        .expect("dense columns are contiguous")
                        .as_slice_mut()
                })
                .collect();
            for (old, &p) in iperm.iter().enumerate() {
                let r = &rows[p * w..p * w + m];
                for (d, &v) in dst.iter_mut().zip(r) {
                    d[old] = v;
                }
            }
        }
        factor.give_vecs([rows]);
        return phi;
    }
    let mut y = y.to_owned();
    factor.lt_solve(y.as_mut());
    for c in 0..j {
        let (src, dst) = (y.col_as_slice(c), phi.col_as_slice_mut(c));
        for (d, &p) in dst.iter_mut().zip(iperm.iter()) {
            *d = src[p];
        }
    }
    phi
}

/// What [`certify`] works with (normalised units).
struct CertifyContext<'a> {
    analysis: &'a Analysis,
    /// The shift `σ` (`K − σM` is rebuilt for a recovery) and `P M Pᵀ`, to rebuild the
    /// shift-invert operator.
    sigma: f64,
    mass: faer::sparse::SparseColMatRef<'a, usize, f64>,
    pencil: &'a Pencil<'a>,
    k: usize,
    block: usize,
    tol: f64,
    params: &'a EigenRequest,
}

/// Rounds of deflated Lanczos the recovery may run before it gives up.
const RECOVERY_ROUNDS: usize = 4;

/// The inertia certificate ([`Certificate`], docs/math.md §13) of the `k` pairs `r` found
/// from Lanczos vectors `y`, with `upper` an upper bound of `λ_{k+1}` (all in normalised
/// units), and their recovery when it fails.
///
/// The shift is `σ' = λ_k + (upper − λ_k)/2`, kept between `1e-8` and `1e-6` of `λ_k`
/// above it: beyond rounding and the Lanczos error in `λ_k`, and below nearly every
/// neighbour (an eigenvalue equal to `λ_k`, a multiple one across the `k`-th, is counted
/// and found by the recovery, and is not a miss). When the count `ν` of eigenvalues below `σ'`
/// exceeds the computed ones, the missed `ν − computed` are found by Lanczos deflated
/// against every vector held (a fresh seeded start), the pool is re-finished, and the `k`
/// smallest of it are returned; the count is then checked again against the pool.
fn certify(
    c: &CertifyContext<'_>,
    r: Finished,
    y: lanczos::Columns,
    upper: f64,
    info: &mut EigenReport,
) -> Result<(Finished, Certificate), SpectrumError> {
    let t = Instant::now();
    let k = c.k;
    let lam_k = r.values[k - 1];
    let scale = lam_k.abs().max(1.0);
    // Just above λ_k: far beyond its rounding and Lanczos error (1e-10 relative), close
    // enough that an unconverged neighbour rarely falls below it.
    let mut shift = lam_k + (0.5 * (upper - lam_k)).clamp(1e-8 * scale, 1e-6 * scale);
    // Eigenvalues that appear below λ_k (minus its error) after recovery were missed;
    // ties with λ_k found by it (a multiple eigenvalue across the k-th) were not.
    let strictly_below = |f: &Finished| {
        f.values
            .iter()
            .filter(|&&l| l < lam_k - 1e-8 * scale)
            .count()
    };
    let before = strictly_below(&r);
    // A zero pivot means the shift sits on an eigenvalue (or a singular leading block):
    // move it a little and count again.
    let mut count = None;
    for _ in 0..3 {
        let a = c.pencil.combine(-shift, 1.0)?;
        match c.analysis.inertia(&a, c.params.par) {
            Ok((inertia, _)) => {
                count = Some(inertia.negative);
                break;
            }
            Err(SparseError::Factorization(_)) => shift += 1e-6 * shift.abs().max(1.0),
            Err(e) => return Err(e.into()),
        }
    }
    let Some(count) = count else {
        return Err(SparseError::Factorization(format!(
            "the inertia count of K − σ'M met zero pivots at three shifts near {shift:.6e} (normalised units)"
        ))
        .into());
    };
    let below = |f: &Finished| f.values.iter().filter(|&&l| l < shift).count();
    let factor = if below(&r) < count {
        Some(
            c.analysis
                .factor_many(&[&c.pencil.combine(-c.sigma, 1.0)?], c.params.par)?
                .remove(0),
        )
    } else {
        None
    };
    let mut pool = y;
    let mut r = r;
    let mut round = 0;
    while below(&r) < count {
        if round == RECOVERY_ROUNDS {
            return Err(SpectrumError::NoConvergence(format!(
                "the inertia count (Sylvester's law) finds {count} eigenvalues below {:.6e}, the solver only {} after {RECOVERY_ROUNDS} rounds of deflated Lanczos; try another --seed or a larger basis",
                shift, below(&r)
            )));
        }
        round += 1;
        let want = (count - below(&r)).min(pool.nrows() - pool.ncols());
        let basis = (3 * want)
            .min(2 * want + 100)
            .max(want + 3 * c.block)
            .div_ceil(c.block)
            * c.block;
        if want == 0 || basis + c.block + pool.ncols() > pool.nrows() {
            break;
        }
        let lp = lanczos::LanczosParams {
            k: want,
            block: c.block,
            basis,
            tol: c.tol,
            max_restarts: c.params.max_restarts,
            seed: c
                .params
                .seed
                .wrapping_add(0x9e37_79b9_7f4a_7c15u64.wrapping_mul(round as u64)),
        };
        let Some(factor) = &factor else { break };
        let op = lanczos::Operator {
            factor,
            mass: c.mass,
            par: c.params.par,
        };
        let out = lanczos::run(&op, &lp, pool.as_ref(), &mut |_, _| {})?;
        info.add_run(&out, c.block, want);
        if !out.converged {
            return Err(SpectrumError::NoConvergence(format!(
                "the inertia count finds {count} eigenvalues below {shift:.6e} (normalised units) but only {} were computed, and the deflated Lanczos that looks for the rest did not converge",
                below(&r)
            )));
        }
        let mut grown = lanczos::Columns::zeros(pool.nrows(), pool.ncols() + want);
        grown
            .as_mut()
            .subcols_mut(0, pool.ncols())
            .copy_from(pool.as_ref());
        grown
            .as_mut()
            .subcols_mut(pool.ncols(), want)
            .copy_from(out.y.as_ref());
        pool = grown;
        r = finish(c.pencil, to_mesh_space(factor, pool.as_ref()), c.params.par);
    }
    let recovered = strictly_below(&r).saturating_sub(before);
    let computed = below(&r);
    if computed > count {
        return Err(SpectrumError::NoConvergence(format!(
            "the inertia count (Sylvester's law) finds {count} eigenvalues below {shift:.6e} (normalised units) but {computed} were computed there: some computed pairs are not accurate; tighten --tol"
        )));
    }
    let r = r.truncate(k);
    Ok((
        r,
        Certificate {
            shift,
            count,
            computed,
            recovered,
            seconds: t.elapsed().as_secs_f64(),
        },
    ))
}

struct Finished {
    values: Vec<f64>,
    vectors: Mat<f64>,
    residuals: Vec<f64>,
    max_residual: f64,
    orthonormality_error: f64,
}

impl Finished {
    /// The first `k` pairs (the smallest); the orthonormality error of the larger set
    /// bounds theirs.
    fn truncate(self, k: usize) -> Finished {
        if self.values.len() <= k {
            return self;
        }
        let residuals: Vec<f64> = self.residuals[..k].to_vec();
        Finished {
            values: self.values[..k].to_vec(),
            vectors: self.vectors.subcols(0, k).to_owned(),
            max_residual: residuals.iter().copied().fold(0.0, f64::max),
            residuals,
            orthonormality_error: self.orthonormality_error,
        }
    }
}

/// Rayleigh quotients, `M`-normalization, ascending order, residuals and the
/// `M`-orthonormality error, with block sparse products on [`FINISH_CHUNK`] columns at a
/// time, so that beside `phi` only `n × FINISH_CHUNK` arrays are held (the `n × k` arrays
/// of `Mφ` and `Kφ` set the eigensolve's peak memory before: 5 of them, 320 MB for 50
/// pairs on a 156k-vertex mesh).
fn finish(pencil: &Pencil<'_>, mut phi: Mat<f64>, par: Par) -> Finished {
    let (n, k) = (phi.nrows(), phi.ncols());
    let w = FINISH_CHUNK.min(k.max(1));
    let mut mc = Mat::<f64>::zeros(n, w);
    let mut kc = Mat::<f64>::zeros(n, w);
    let mut lam = vec![0.0; k];
    let mut res = vec![0.0; k];
    let mut gram = Mat::<f64>::zeros(k, k);
    let (mut xr, mut yr) = (Vec::new(), Vec::new());
    for c0 in (0..k).step_by(w) {
        let c1 = (c0 + w).min(k);
        let m = c1 - c0;
        let (mut mcv, mut kcv) = (mc.as_mut().subcols_mut(0, m), kc.as_mut().subcols_mut(0, m));
        sym_spmm_with(
            pencil.m.as_ref(),
            phi.as_ref().subcols(c0, m),
            mcv.rb_mut(),
            &mut xr,
            &mut yr,
        );
        for col in mcv.rb_mut().col_iter_mut() {
            col.iter_mut().for_each(|v| *v *= pencil.ms);
        }
        for j in 0..m {
            let xm: f64 = phi.col(c0 + j).transpose() * mcv.rb().col(j);
            let s = 1.0 / xm.sqrt();
            phi.col_mut(c0 + j).iter_mut().for_each(|v| *v *= s);
            mcv.rb_mut().col_mut(j).iter_mut().for_each(|v| *v *= s);
        }
        sym_spmm_with(
            pencil.k.as_ref(),
            phi.as_ref().subcols(c0, m),
            kcv.rb_mut(),
            &mut xr,
            &mut yr,
        );
        for col in kcv.rb_mut().col_iter_mut() {
            col.iter_mut().for_each(|v| *v *= pencil.ks);
        }
        for j in 0..m {
            let l: f64 = phi.col(c0 + j).transpose() * kcv.rb().col(j);
            let (kv, mv) = (kcv.rb().col(j), mcv.rb().col(j));
            let r = (0..n)
                .map(|i| (kv[i] - l * mv[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            lam[c0 + j] = l;
            res[c0 + j] = r / (l.max(1.0) * mv.norm_l2());
        }
        // Columns c0..c1 of Φᵀ M Φ; the columns after them are normalized later, so
        // their rows are filled from the symmetric entries when their turn comes.
        let g = gemm_tn(phi.as_ref().subcols(0, c1), mcv.rb(), par);
        for i in 0..c1 {
            for j in 0..m {
                gram[(i, c0 + j)] = g[(i, j)];
                gram[(c0 + j, i)] = g[(i, j)];
            }
        }
    }
    let mut err: f64 = 0.0;
    for i in 0..k {
        for j in 0..k {
            err = err.max((gram[(i, j)] - if i == j { 1.0 } else { 0.0 }).abs());
        }
    }
    let mut order: Vec<usize> = (0..k).collect();
    order.sort_by(|&a, &b| lam[a].total_cmp(&lam[b]));
    // Columns into ascending order in place: follow each cycle of the permutation.
    let mut placed = vec![false; k];
    for start in 0..k {
        if placed[start] {
            continue;
        }
        let mut dst = start;
        loop {
            placed[dst] = true;
            let src = order[dst];
            if src == start {
                break;
            }
            for i in 0..n {
                let t = phi[(i, dst)];
                phi[(i, dst)] = phi[(i, src)];
                phi[(i, src)] = t;
            }
            dst = src;
        }
    }
    let values: Vec<f64> = order.iter().map(|&j| lam[j]).collect();
    let residuals: Vec<f64> = order.iter().map(|&j| res[j]).collect();
    let max_residual = residuals.iter().copied().fold(0.0, f64::max);
    Finished {
        values,
        vectors: phi,
        residuals,
        max_residual,
        orthonormality_error: err,
    }
}

/// Columns per block of [`finish`]'s sparse products.
const FINISH_CHUNK: usize = 8;
