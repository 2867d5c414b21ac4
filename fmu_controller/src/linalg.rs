//! In-place LU factorization with partial pivoting on preallocated nalgebra storage.
//!
//! nalgebra's `LU` owns its matrix and allocates a permutation per factorization; the controller
//! solves two systems per step and should not allocate, so the factorization lives in buffers the
//! controller owns.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// An LU factorization `P·M = L·U` held in place (unit lower part below the diagonal, `U` on and
/// above it) together with the row permutation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LuBuf {
    lu: DMatrix<f64>,
    /// `perm[i]` = row of the original matrix that ended up in row `i`.
    perm: Vec<usize>,
    tmp: DVector<f64>,
}

impl LuBuf {
    /// True if the buffers are those of `n × n` systems with a permutation of `0..n`
    /// (a restored state is checked with it).
    pub fn has_size(&self, n: usize) -> bool {
        let mut seen = vec![false; n];
        self.lu.shape() == (n, n)
            && self.tmp.len() == n
            && self.perm.len() == n
            && self
                .perm
                .iter()
                .all(|&p| p < n && !std::mem::replace(&mut seen[p], true))
    }

    /// Buffers for `n × n` systems.
    pub fn new(n: usize) -> Self {
        LuBuf {
            lu: DMatrix::zeros(n, n),
            perm: (0..n).collect(),
            tmp: DVector::zeros(n),
        }
    }

    /// Factorizes `m` (copied). Returns the smallest pivot magnitude, `0` when a whole column is
    /// zero (exactly singular) and `NaN` when `m` holds non-finite entries.
    pub fn factor(&mut self, m: &DMatrix<f64>) -> f64 {
        let n = self.lu.nrows();
        debug_assert_eq!(m.shape(), (n, n));
        self.lu.copy_from(m);
        for (i, p) in self.perm.iter_mut().enumerate() {
            *p = i;
        }
        let mut min_pivot = f64::INFINITY;
        for k in 0..n {
            // Partial pivoting: the largest magnitude in column k at or below the diagonal.
            let mut piv = k;
            let mut best = self.lu[(k, k)].abs();
            for r in k + 1..n {
                let v = self.lu[(r, k)].abs();
                if v > best {
                    best = v;
                    piv = r;
                }
            }
            if best.is_nan() {
                return f64::NAN;
            }
            min_pivot = min_pivot.min(best);
            if best == 0.0 {
                // Exactly singular: leave the rest; the caller must not solve with it.
                return 0.0;
            }
            if piv != k {
                self.lu.swap_rows(k, piv);
                self.perm.swap(k, piv);
            }
            let d = self.lu[(k, k)];
            for r in k + 1..n {
                let f = self.lu[(r, k)] / d;
                self.lu[(r, k)] = f;
                if f != 0.0 {
                    for c in k + 1..n {
                        let u = self.lu[(k, c)];
                        self.lu[(r, c)] -= f * u;
                    }
                }
            }
        }
        if n == 0 {
            return f64::INFINITY;
        }
        min_pivot
    }

    /// Solves `M·x = b` with the last factorization.
    pub fn solve(&mut self, b: &DVector<f64>, x: &mut DVector<f64>) {
        let n = self.lu.nrows();
        // Forward substitution on the permuted right-hand side (unit lower triangle).
        for i in 0..n {
            let mut s = b[self.perm[i]];
            for j in 0..i {
                s -= self.lu[(i, j)] * self.tmp[j];
            }
            self.tmp[i] = s;
        }
        // Back substitution with U.
        for i in (0..n).rev() {
            let mut s = self.tmp[i];
            for j in i + 1..n {
                s -= self.lu[(i, j)] * x[j];
            }
            x[i] = s / self.lu[(i, i)];
        }
    }

    /// Solves `Mᵀ·x = b` with the last factorization: `Mᵀ = Uᵀ·Lᵀ·P`, so solve `Uᵀ w = b`,
    /// `Lᵀ q = w`, then `x = Pᵀ q`.
    pub fn solve_transpose(&mut self, b: &DVector<f64>, x: &mut DVector<f64>) {
        let n = self.lu.nrows();
        for i in 0..n {
            let mut s = b[i];
            for j in 0..i {
                s -= self.lu[(j, i)] * self.tmp[j];
            }
            self.tmp[i] = s / self.lu[(i, i)];
        }
        for i in (0..n).rev() {
            let mut s = self.tmp[i];
            for j in i + 1..n {
                s -= self.lu[(j, i)] * self.tmp[j];
            }
            self.tmp[i] = s;
        }
        for i in 0..n {
            x[self.perm[i]] = self.tmp[i];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(n: usize, k: u64) -> DMatrix<f64> {
        // A deterministic, well-conditioned but non-symmetric matrix with rows out of order,
        // so pivoting is exercised.
        DMatrix::from_fn(n, n, |i, j| {
            let a = ((i * 7 + j * 13 + k as usize) % 11) as f64 / 11.0 - 0.5;
            if (i + 1) % n == j {
                a + 3.0
            } else {
                a
            }
        })
    }

    #[test]
    fn lu_solves_match_nalgebra() {
        for n in [1usize, 2, 3, 5, 15] {
            let m = sample(n, n as u64);
            let b = DVector::from_fn(n, |i, _| (i as f64 * 0.37).sin());
            let mut lu = LuBuf::new(n);
            let p = lu.factor(&m);
            assert!(p > 0.1, "n={n} pivot {p}");
            let mut x = DVector::zeros(n);
            lu.solve(&b, &mut x);
            let x_ref = m.clone().lu().solve(&b).unwrap();
            assert!((&x - &x_ref).amax() < 1e-12, "n={n}");
            let mut xt = DVector::zeros(n);
            lu.solve_transpose(&b, &mut xt);
            let xt_ref = m.transpose().lu().solve(&b).unwrap();
            assert!((&xt - &xt_ref).amax() < 1e-12, "n={n} transpose");
        }
    }

    #[test]
    fn singular_matrix_reports_zero_pivot() {
        let mut lu = LuBuf::new(3);
        let m = DMatrix::from_row_slice(3, 3, &[1.0, 2.0, 3.0, 2.0, 4.0, 6.0, 0.0, 0.0, 0.0]);
        assert!(lu.factor(&m) < 1e-12);
        assert_eq!(lu.factor(&DMatrix::zeros(3, 3)), 0.0);
    }
}
