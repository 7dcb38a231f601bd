//! Kernels in feature-map form `K = Ψᵀ diag(ω) Ψ` (docs/math.md §6).

use crate::LandmarkError;

/// A positive semidefinite kernel on `n` points that the greedy engine can query: the
/// diagonal and single columns, never the whole matrix.
pub trait Kernel: Sync {
    /// Number of points.
    fn n(&self) -> usize;
    /// `diag(K)` (`n` values).
    fn diag(&self) -> Vec<f64>;
    /// Column `p` of `K`: its non-zeros as `(row, value)`, rows ascending, into `out`
    /// (cleared first). `work` is scratch of length `n`, all zeros on entry and exit.
    fn column(&self, p: usize, out: &mut Vec<(u32, f64)>, work: &mut [f64]);
}

/// Any kernel as a dense `n by n` matrix, column by column (tests and small meshes only).
pub fn dense(kernel: &dyn Kernel) -> Vec<Vec<f64>> {
    let n = kernel.n();
    let mut k = vec![vec![0.0; n]; n];
    let mut work = vec![0.0; n];
    let mut col = Vec::new();
    for p in 0..n {
        kernel.column(p, &mut col, &mut work);
        for &(i, v) in &col {
            k[i as usize][p] = v;
        }
    }
    k
}

/// `K = Ψᵀ diag(ω) Ψ` with `Ψ` an `m by n` sparse matrix (rows are local "patches") and
/// weights `ω` (`m`). Both orientations of Ψ are kept, so `diag(K)_i = Σ_m ω_m Ψ_mi²` and
/// `K(:,p) = Ψᵀ(ω ⊙ Ψ(:,p))` cost what the patches through `p` cost.
#[derive(Clone, Debug)]
pub struct FeatureMap {
    n: usize,
    // Rows of Ψ (CSR).
    row_ptr: Vec<usize>,
    row_col: Vec<u32>,
    row_val: Vec<f64>,
    // Columns of Ψ (CSC).
    col_ptr: Vec<usize>,
    col_row: Vec<u32>,
    col_val: Vec<f64>,
    weight: Vec<f64>,
}

impl FeatureMap {
    /// From the rows of Ψ (`rows[m]` = the non-zeros `(column, value)` of row `m`) and the
    /// weights ω (one per row).
    ///
    /// # Errors
    /// [`LandmarkError::Parameter`] for a column index `>= n`, a length mismatch, or a
    /// non-finite value.
    pub fn new(
        n: usize,
        rows: Vec<Vec<(u32, f64)>>,
        weight: Vec<f64>,
    ) -> Result<Self, LandmarkError> {
        if rows.len() != weight.len() {
            return Err(LandmarkError::Parameter(format!(
                "{} feature rows but {} weights",
                rows.len(),
                weight.len()
            )));
        }
        if let Some(m) = weight.iter().position(|w| !w.is_finite()) {
            return Err(LandmarkError::Parameter(format!(
                "weight {m} is not finite"
            )));
        }
        let mut row_ptr = vec![0usize];
        let mut row_col = Vec::new();
        let mut row_val = Vec::new();
        let mut count = vec![0usize; n + 1];
        for (m, r) in rows.iter().enumerate() {
            let mut r = r.clone();
            r.sort_unstable_by_key(|e| e.0);
            for (c, v) in r {
                if c as usize >= n || !v.is_finite() {
                    return Err(LandmarkError::Parameter(format!(
                        "feature row {m}: entry ({c}, {v}) is out of range or not finite"
                    )));
                }
                if v != 0.0 {
                    row_col.push(c);
                    row_val.push(v);
                    count[c as usize + 1] += 1;
                }
            }
            row_ptr.push(row_col.len());
        }
        for i in 0..n {
            count[i + 1] += count[i];
        }
        let col_ptr = count.clone();
        let mut fill = count;
        let mut col_row = vec![0u32; row_col.len()];
        let mut col_val = vec![0.0; row_col.len()];
        for m in 0..rows.len() {
            for k in row_ptr[m]..row_ptr[m + 1] {
                let c = row_col[k] as usize;
                col_row[fill[c]] = m as u32;
                col_val[fill[c]] = row_val[k];
                fill[c] += 1;
            }
        }
        Ok(FeatureMap {
            n,
            row_ptr,
            row_col,
            row_val,
            col_ptr,
            col_row,
            col_val,
            weight,
        })
    }

    /// The weights ω.
    pub fn weights(&self) -> &[f64] {
        &self.weight
    }

    /// Row `m` of Ψ.
    pub fn row(&self, m: usize) -> impl Iterator<Item = (u32, f64)> + '_ {
        (self.row_ptr[m]..self.row_ptr[m + 1]).map(move |k| (self.row_col[k], self.row_val[k]))
    }

    /// The dense matrix (tests and small meshes only).
    pub fn dense(&self) -> Vec<Vec<f64>> {
        dense(self)
    }
}

impl Kernel for FeatureMap {
    fn n(&self) -> usize {
        self.n
    }

    fn diag(&self) -> Vec<f64> {
        (0..self.n)
            .map(|i| {
                (self.col_ptr[i]..self.col_ptr[i + 1])
                    .map(|k| {
                        let v = self.col_val[k];
                        self.weight[self.col_row[k] as usize] * v * v
                    })
                    .sum()
            })
            .collect()
    }

    fn column(&self, p: usize, out: &mut Vec<(u32, f64)>, work: &mut [f64]) {
        out.clear();
        let mut touched: Vec<u32> = Vec::new();
        for k in self.col_ptr[p]..self.col_ptr[p + 1] {
            let m = self.col_row[k] as usize;
            let coef = self.weight[m] * self.col_val[k];
            if coef == 0.0 {
                continue;
            }
            for q in self.row_ptr[m]..self.row_ptr[m + 1] {
                let i = self.row_col[q];
                if work[i as usize] == 0.0 {
                    touched.push(i);
                }
                // A value that cancels to 0 and grows again is pushed twice: dedup below.
                work[i as usize] += coef * self.row_val[q];
            }
        }
        touched.sort_unstable();
        touched.dedup();
        for i in touched {
            out.push((i, work[i as usize]));
            work[i as usize] = 0.0;
        }
    }
}
