//! A small fixed-size Cholesky factorisation (`A = L L^T`), unrolled by the compiler for the
//! 6x6 and 7x7 matrices of this crate (nalgebra's generic one is several times slower here).

use nalgebra::{SMatrix, SVector};

/// Lower-triangular Cholesky factor of a symmetric positive definite `N x N` matrix, with the
/// reciprocals of its pivots (which the factorisation computes anyway and the solves multiply
/// by).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Cholesky<const N: usize> {
    l: SMatrix<f64, N, N>,
    /// `1 / L_ii`.
    inv: SVector<f64, N>,
}

impl<const N: usize> Cholesky<N> {
    /// Factors `a` (only its lower triangle is read); `None` unless every pivot is positive.
    #[inline]
    pub(crate) fn new(a: &SMatrix<f64, N, N>) -> Option<Self> {
        let mut l = SMatrix::<f64, N, N>::zeros();
        let mut inv_diag = SVector::<f64, N>::zeros();
        for j in 0..N {
            let mut d = a[(j, j)];
            for k in 0..j {
                d -= l[(j, k)] * l[(j, k)];
            }
            // also rejects NaN
            if d.partial_cmp(&0.0) != Some(core::cmp::Ordering::Greater) {
                return None;
            }
            let ljj = d.sqrt();
            l[(j, j)] = ljj;
            let inv = 1.0 / ljj;
            inv_diag[j] = inv;
            for i in j + 1..N {
                let mut s = a[(i, j)];
                for k in 0..j {
                    s -= l[(i, k)] * l[(j, k)];
                }
                l[(i, j)] = s * inv;
            }
        }
        Some(Cholesky { l, inv: inv_diag })
    }

    /// Smallest over largest squared pivot `L_ii^2`: a cheap singularity indicator (each pivot
    /// bounds the smallest eigenvalue from above).
    #[inline]
    pub(crate) fn pivot_ratio(&self) -> f64 {
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        for i in 0..N {
            let p = self.l[(i, i)] * self.l[(i, i)];
            lo = lo.min(p);
            hi = hi.max(p);
        }
        lo / hi
    }

    /// `L^-1`, lower triangular (column `c` is zero above row `c`, so its substitution starts
    /// there).
    #[inline]
    pub(crate) fn lower_inverse(&self) -> SMatrix<f64, N, N> {
        let l = &self.l;
        let mut x = SMatrix::<f64, N, N>::zeros();
        for c in 0..N {
            x[(c, c)] = 1.0 / l[(c, c)];
            for i in c + 1..N {
                let mut s = 0.0;
                for k in c..i {
                    s -= l[(i, k)] * x[(k, c)];
                }
                x[(i, c)] = s / l[(i, i)];
            }
        }
        x
    }

    /// Solves `A X = B` in place (`B` becomes `X`): forward substitution with `L`, then
    /// backward with `L^T`, multiplying by the reciprocal pivots and subtracting the newest
    /// unknown last (the shortest chain of dependent operations). Rows outermost, so the
    /// columns' independent chains overlap (for the 6 x 7 solve of `(J J^T)^-1 J`, 1.4x
    /// faster than column by column with divisions; BENCHMARKS.md, 2026-12-15).
    #[inline]
    pub(crate) fn solve_mut<const M: usize>(&self, b: &mut SMatrix<f64, N, M>) {
        let (l, inv) = (&self.l, &self.inv);
        forward_substitution_reciprocal(l, inv, b);
        backward_substitution_reciprocal(l, inv, b);
    }

    /// `A^-1 B`.
    #[inline]
    pub(crate) fn solve<const M: usize>(&self, b: &SMatrix<f64, N, M>) -> SMatrix<f64, N, M> {
        let mut x = *b;
        self.solve_mut(&mut x);
        x
    }

    /// `A^-1`.
    #[inline]
    pub(crate) fn inverse(&self) -> SMatrix<f64, N, N> {
        self.solve(&SMatrix::<f64, N, N>::identity())
    }
}

/// Forward substitution in column `c` of `b`: `b_c <- L^-1 b_c`, reading only the lower
/// triangle of `l`.
#[inline]
pub(crate) fn forward_substitution<const N: usize, const M: usize>(
    l: &SMatrix<f64, N, N>,
    b: &mut SMatrix<f64, N, M>,
    c: usize,
) {
    for i in 0..N {
        let mut s = b[(i, c)];
        for k in 0..i {
            s -= l[(i, k)] * b[(k, c)];
        }
        b[(i, c)] = s / l[(i, i)];
    }
}

/// Forward substitution in every column of `b`, `b <- L^-1 b`, with `inv` = the reciprocals
/// `1 / L_ii` of the pivots: each row multiplied by its reciprocal instead of divided by the
/// pivot (within rounding of [`forward_substitution`]), the newest unknown subtracted last, and
/// rows outermost, so the columns' independent chains overlap.
#[inline]
pub(crate) fn forward_substitution_reciprocal<const N: usize, const M: usize>(
    l: &SMatrix<f64, N, N>,
    inv: &SVector<f64, N>,
    b: &mut SMatrix<f64, N, M>,
) {
    for i in 0..N {
        for c in 0..M {
            let mut s = b[(i, c)];
            for k in 0..i {
                s -= l[(i, k)] * b[(k, c)];
            }
            b[(i, c)] = s * inv[i];
        }
    }
}

/// Backward substitution with `L^T` in every column of `b`, `b <- L^-T b`, as
/// [`forward_substitution_reciprocal`]: reciprocal pivots, the newest unknown subtracted
/// last, rows outermost.
#[inline]
pub(crate) fn backward_substitution_reciprocal<const N: usize, const M: usize>(
    l: &SMatrix<f64, N, N>,
    inv: &SVector<f64, N>,
    b: &mut SMatrix<f64, N, M>,
) {
    for i in (0..N).rev() {
        for c in 0..M {
            let mut s = b[(i, c)];
            for k in (i + 1..N).rev() {
                s -= l[(k, i)] * b[(k, c)];
            }
            b[(i, c)] = s * inv[i];
        }
    }
}

/// The Cholesky factor `M = L L^T` of a symmetric positive definite matrix in the operation
/// order of `nalgebra::Cholesky` (left-looking columns divided by the pivot; the backward
/// substitution subtracts one dot product per row), so it gives nalgebra's factor and
/// solutions bit for bit at a fraction of its cost for these fixed sizes. It factors the joint
/// mass matrix of a simulation step ([`MassFactor`]), where results are kept identical to
/// those computed with nalgebra's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LltFactor<const N: usize> {
    l: SMatrix<f64, N, N>,
}

/// [`LltFactor`] of the 7x7 joint-space mass matrix.
pub type MassFactor = LltFactor<7>;

impl<const N: usize> LltFactor<N> {
    /// The factor of the identity.
    pub fn identity() -> Self {
        LltFactor {
            l: SMatrix::identity(),
        }
    }

    /// Factors `a` (only its lower triangle is read); `None` unless every pivot is positive
    /// (also for NaN), as `nalgebra::Cholesky::new`.
    #[inline]
    pub fn new(a: &SMatrix<f64, N, N>) -> Option<Self> {
        let mut l = SMatrix::<f64, N, N>::zeros();
        for j in 0..N {
            for i in j..N {
                let mut s = a[(i, j)];
                for k in 0..j {
                    s -= l[(j, k)] * l[(i, k)];
                }
                l[(i, j)] = s;
            }
            let d = l[(j, j)];
            if d.partial_cmp(&0.0) != Some(core::cmp::Ordering::Greater) {
                return None;
            }
            let ljj = d.sqrt();
            l[(j, j)] = ljj;
            for i in j + 1..N {
                l[(i, j)] /= ljj;
            }
        }
        Some(LltFactor { l })
    }

    /// `L` (lower triangular, zeros above the diagonal).
    #[inline]
    pub fn l(&self) -> &SMatrix<f64, N, N> {
        &self.l
    }

    /// `A^-1 b`: forward substitution with `L`, then backward with `L^T`.
    #[inline]
    pub fn solve(&self, b: &SVector<f64, N>) -> SVector<f64, N> {
        let l = &self.l;
        let mut x = *b;
        forward_substitution(l, &mut x, 0);
        for i in (0..N).rev() {
            let mut dot = 0.0;
            for k in i + 1..N {
                dot += l[(k, i)] * x[k];
            }
            x[i] = (x[i] - dot) / l[(i, i)];
        }
        x
    }

    /// `A^-1 b` within rounding of [`LltFactor::solve`] (not nalgebra's bits), shaped for the
    /// latency of the substitutions, a chain in which every unknown waits for the previous
    /// ones: each row multiplies by the reciprocal pivot `1 / L_ii` (the N divisions are
    /// independent of each other and off the chain) instead of dividing, and the backward
    /// substitution subtracts the newest unknown last (the plant's stage solve 1.5x faster,
    /// BENCHMARKS.md, 2026-12-15).
    #[inline]
    pub fn solve_reciprocal(&self, b: &SVector<f64, N>) -> SVector<f64, N> {
        let l = &self.l;
        let inv = SVector::<f64, N>::from_fn(|i, _| 1.0 / l[(i, i)]);
        let mut x = *b;
        forward_substitution_reciprocal(l, &inv, &mut x);
        backward_substitution_reciprocal(l, &inv, &mut x);
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{SMatrix, SVector};

    /// Seeded uniform deviates in [-0.5, 0.5) (xorshift64).
    fn uniform(mut seed: u64) -> impl FnMut() -> f64 {
        move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        }
    }

    /// Reference: `nalgebra::Cholesky`, whose operation order `LltFactor` follows: the same
    /// factor and the same solution bit for bit on the Panda's mass matrix along a path and
    /// on random SPD matrices, and the same refusals.
    #[test]
    fn llt_factor_is_nalgebra_bit_for_bit() {
        let model = crate::Panda::gaz2019();
        let mut data = crate::Data::new(&model);
        let mut next = uniform(0x9e37_79b9_7f4a_7c15);
        for k in 0..200 {
            let a: SMatrix<f64, 7, 7> = if k % 2 == 0 {
                let q = crate::Vector7::from_fn(|_, _| 2.0 * next());
                crate::crba(&model, &mut data, &q).unwrap().clone_owned()
            } else {
                let g = SMatrix::<f64, 7, 7>::from_fn(|_, _| next());
                g * g.transpose() + SMatrix::identity() * 1e-3
            };
            let b = SVector::<f64, 7>::from_fn(|_, _| next());
            let ours = LltFactor::new(&a).unwrap();
            let theirs = nalgebra::Cholesky::new(a).unwrap();
            assert_eq!(ours.l(), &theirs.l(), "factor of {a}");
            assert_eq!(ours.solve(&b), theirs.solve(&b), "solution for {a}");
        }
        let mut bad = SMatrix::<f64, 7, 7>::identity();
        for x in [0.0, -1.0, f64::NAN] {
            bad[(3, 3)] = x;
            assert!(LltFactor::new(&bad).is_none());
            assert!(nalgebra::Cholesky::new(bad).is_none());
        }
    }

    /// `solve_reciprocal` against `solve` (nalgebra's order) on the same factors of the
    /// Panda's mass matrix at random configurations: within 1e-12 relative to the solution,
    /// a residual at rounding level, and different bits somewhere (another operation order).
    #[test]
    fn reciprocal_solve_is_solve_within_rounding() {
        let model = crate::Panda::gaz2019();
        let mut data = crate::Data::new(&model);
        let mut next = uniform(0x2545_f491_4f6c_dd1d);
        let mut differs = false;
        for _ in 0..200 {
            let q = crate::Vector7::from_fn(|_, _| 2.0 * next());
            let a = crate::crba(&model, &mut data, &q).unwrap().clone_owned();
            let b = SVector::<f64, 7>::from_fn(|_, _| next());
            let f = LltFactor::new(&a).unwrap();
            let (x, y) = (f.solve(&b), f.solve_reciprocal(&b));
            differs |= x != y;
            assert!((x - y).amax() <= 1e-12 * x.amax(), "{x} vs {y}");
            assert!(
                (a * y - b).amax() <= 1e-12 * (a.amax() * y.amax()),
                "residual {}",
                a * y - b
            );
        }
        assert!(
            differs,
            "a different operation order gives different bits somewhere"
        );
    }
}
