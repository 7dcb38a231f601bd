//! Fill-reducing ordering by METIS nested dissection (`METIS_NodeND`).
//!
//! METIS is the measured best ordering here (measured on the 52³ cube: nnz(L) 75M against AMD's 137M on the
//! 149k-vertex tet cube, numeric factorization 6 s against 25-33 s). No maintained Rust crate
//! Measured on the 52³ Kuhn cube (148,877 vertices): default options 1.1 s, nnz(L) 89.9M;
//! no option did better (`NSEPS=3` 89.6M in twice the time, `CTYPE=RM` 95.8M, `UFACTOR=1`
//! 94.2M, seeds 89.1M-90.2M). A coordinate nested dissection took 0.03 s for 92.4M on the
//! cube but 66.8M against METIS's 14.3M on a folded gray-matter mesh (pycortex S1, 156k
//! vertices), so METIS stays the only ordering. No maintained Rust crate
//! exposes `METIS_NodeND` safely, so this module holds `unsafe`: a single FFI call on
//! buffers whose sizes are checked right before it (the crate's other one is glibc's
//! `malloc_trim` in `memory.rs`).
use faer::sparse::SparseColMat;

use crate::SparseError;

/// `perm[new] = old` for the symmetric matrix `a` (its off-diagonal pattern is the graph).
pub(crate) fn nested_dissection(a: &SparseColMat<usize, f64>) -> Result<Vec<usize>, SparseError> {
    let s = a.symbolic();
    let (cp, ri) = (s.col_ptr(), s.row_idx());
    graph_nested_dissection(a.nrows(), |j| {
        ri[cp[j]..cp[j + 1]]
            .iter()
            .copied()
            .filter(move |&i| i != j)
    })
}

/// `perm[new] = old` for the graph of `n` vertices whose neighbours of `j` are
/// `neighbours(j)` (symmetric; self loops are skipped).
pub(crate) fn graph_nested_dissection<I: Iterator<Item = usize>>(
    n: usize,
    neighbours: impl Fn(usize) -> I,
) -> Result<Vec<usize>, SparseError> {
    if n == 0 {
        return Ok(Vec::new());
    }
    let too_big = || {
        SparseError::Factorization(format!(
            "the graph of {n} vertices is too large for METIS's 32-bit indices"
        ))
    };
    let mut xadj: Vec<i32> = Vec::with_capacity(n + 1);
    let mut adjncy: Vec<i32> = Vec::new();
    xadj.push(0);
    for j in 0..n {
        for i in neighbours(j) {
            if i >= n {
                return Err(SparseError::Shape(format!(
                    "graph vertex {j} has neighbour {i}, beyond the {n} vertices"
                )));
            }
            if i != j {
                adjncy.push(i32::try_from(i).map_err(|_| too_big())?);
            }
        }
        xadj.push(i32::try_from(adjncy.len()).map_err(|_| too_big())?);
    }
    let mut nv = i32::try_from(n).map_err(|_| too_big())?;
    let mut options = vec![0i32; metis_sys::METIS_NOPTIONS as usize];
    let mut perm = vec![0i32; n];
    let mut iperm = vec![0i32; n];
    // A graph without edges (a diagonal matrix) needs no ordering; METIS also rejects it.
    if adjncy.is_empty() {
        return Ok((0..n).collect());
    }
    assert_eq!(xadj.len(), n + 1);
    // METIS is not safe to run twice at once: GKlib's random generator is a process-wide
    // global (reseeded at every call, so serialized calls are deterministic), and each
    // call swaps the process-wide SIGABRT/SIGTERM handlers in and out. Callers do run it
    // concurrently (one heat-method patch per vertex for geodesic neighbourhoods), so
    // every call takes this lock. A poisoned lock only means another ordering panicked.
    static METIS: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _serial = METIS
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    #[allow(unsafe_code)]
    // SAFETY: every pointer refers to a live buffer of the size METIS expects: xadj n+1,
    // adjncy xadj[n], options METIS_NOPTIONS, perm and iperm n; vwgt may be null. METIS
    // writes only to options (defaults), perm and iperm.
    let status = unsafe {
        metis_sys::METIS_SetDefaultOptions(options.as_mut_ptr());
        options[metis_sys::moptions_et_METIS_OPTION_NUMBERING as usize] = 0;
        metis_sys::METIS_NodeND(
            &mut nv,
            xadj.as_mut_ptr(),
            adjncy.as_mut_ptr(),
            std::ptr::null_mut(),
            options.as_mut_ptr(),
            perm.as_mut_ptr(),
            iperm.as_mut_ptr(),
        )
    };
    if status != metis_sys::rstatus_et_METIS_OK {
        return Err(SparseError::Factorization(format!(
            "METIS_NodeND failed with status {status}"
        )));
    }
    let out: Vec<usize> = perm.iter().map(|&p| p as usize).collect();
    // Check it is a permutation before anyone relies on it.
    let mut seen = vec![false; n];
    for &p in &out {
        if p >= n || seen[p] {
            return Err(SparseError::Factorization(
                "METIS returned an invalid permutation".into(),
            ));
        }
        seen[p] = true;
    }
    Ok(out)
}
