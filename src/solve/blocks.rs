//! The structure of the system's Jacobians (MODEL.md, "Equations of
//! motion"): a lumped mass couples only to its neighbours on its line, and
//! each line's first mass to the body. A [`BlockMatrix`] stores exactly those
//! blocks — per line a block-tridiagonal band of 2×2 blocks, plus the body's
//! 3×3 block and its coupling to each line's first mass — is built by finite
//! differences in a handful of colour groups, and is solved in O(masses) by
//! block elimination along each line and a 3×3 Schur complement for the body.
//! The static solver and the implicit integrator share it.

use nalgebra::{Matrix2, Matrix3, SMatrix, Vector2, Vector3};

use crate::physics::System;

/// One line's blocks.
#[derive(Clone, Debug, PartialEq)]
pub struct LineBlocks {
    pub diag: Vec<Matrix2<f64>>,
    /// `lower[k]` couples mass k to mass k − 1 (k ≥ 1), `upper[k]` to k + 1.
    pub lower: Vec<Matrix2<f64>>,
    pub upper: Vec<Matrix2<f64>>,
    /// Rows of the first mass, columns of the body; rows of the body, columns of the first mass.
    pub from_body: SMatrix<f64, 2, 3>,
    pub to_body: SMatrix<f64, 3, 2>,
}

/// Scratch space of [`BlockMatrix::solve_with`].
#[derive(Clone, Debug, Default)]
pub struct SolveWork {
    cprime: Vec<Matrix2<f64>>,
    sols: Vec<Vec<SMatrix<f64, 2, 4>>>,
}

/// A square matrix over the system's generalised coordinates with the
/// coupling structure of the model.
#[derive(Clone, Debug, PartialEq)]
pub struct BlockMatrix {
    pub body: Matrix3<f64>,
    pub lines: Vec<LineBlocks>,
    offsets: Vec<usize>,
    dof: usize,
}

impl BlockMatrix {
    pub fn zeros(sys: &System) -> BlockMatrix {
        BlockMatrix {
            body: Matrix3::zeros(),
            lines: sys
                .lines
                .iter()
                .map(|l| LineBlocks {
                    diag: vec![Matrix2::zeros(); l.n],
                    lower: vec![Matrix2::zeros(); l.n],
                    upper: vec![Matrix2::zeros(); l.n],
                    from_body: SMatrix::zeros(),
                    to_body: SMatrix::zeros(),
                })
                .collect(),
            offsets: (0..sys.lines.len()).map(|i| sys.line_offset(i)).collect(),
            dof: sys.dof(),
        }
    }

    /// Fills `self` with the Jacobian of `f` (a map of the m generalised
    /// coordinates) at `v`, where `f0 = f(v)`, by forward differences of
    /// relative step `rel` (absolute below 1). With `skip_body` the body's
    /// columns are left zero.
    pub fn fill_finite_difference(&mut self, v: &[f64], f0: &[f64], rel: f64, skip_body: bool, mut f: impl FnMut(&[f64], &mut Vec<f64>)) {
        let jac = self;
        jac.body = Matrix3::zeros();
        for lb in &mut jac.lines {
            lb.from_body = SMatrix::zeros();
            lb.to_body = SMatrix::zeros();
        }
        let ns: Vec<usize> = jac.lines.iter().map(|l| l.diag.len()).collect();
        let offs = jac.offsets.clone();
        let mut vp = v.to_vec();
        let mut f1 = Vec::new();
        let row = |r: &[f64], off: usize, k: usize| Vector2::new(r[off + 2 * k], r[off + 2 * k + 1]);
        let step = |x: f64| rel * x.abs().max(1.0);
        if !skip_body {
            for j in 0..3 {
                let h = if j == 2 { rel } else { step(v[j]) };
                vp[j] = v[j] + h;
                f(&vp, &mut f1);
                vp[j] = v[j];
                for i in 0..3 {
                    jac.body[(i, j)] = (f1[i] - f0[i]) / h;
                }
                for (a, lb) in jac.lines.iter_mut().enumerate() {
                    lb.from_body.set_column(j, &((row(&f1, offs[a], 0) - row(f0, offs[a], 0)) / h));
                }
            }
        }
        // Each line's first mass alone: it also moves the body's rows.
        for (a, lb) in jac.lines.iter_mut().enumerate() {
            for c in 0..2 {
                let idx = offs[a] + c;
                let h = step(v[idx]);
                vp[idx] = v[idx] + h;
                f(&vp, &mut f1);
                vp[idx] = v[idx];
                lb.diag[0].set_column(c, &((row(&f1, offs[a], 0) - row(f0, offs[a], 0)) / h));
                if ns[a] > 1 {
                    lb.lower[1].set_column(c, &((row(&f1, offs[a], 1) - row(f0, offs[a], 1)) / h));
                }
                lb.to_body.set_column(c, &(Vector3::new(f1[0] - f0[0], f1[1] - f0[1], f1[2] - f0[2]) / h));
            }
        }
        // The other masses in three colours: a mass moves only its neighbours' rows.
        let mut hs = vec![0.0; v.len()];
        for colour in 0..3 {
            for c in 0..2 {
                let mut any = false;
                for a in 0..ns.len() {
                    for k in (1..ns[a]).filter(|k| k % 3 == colour) {
                        let idx = offs[a] + 2 * k + c;
                        hs[idx] = step(v[idx]);
                        vp[idx] = v[idx] + hs[idx];
                        any = true;
                    }
                }
                if !any {
                    continue;
                }
                f(&vp, &mut f1);
                for (a, lb) in jac.lines.iter_mut().enumerate() {
                    for k in (1..ns[a]).filter(|k| k % 3 == colour) {
                        let idx = offs[a] + 2 * k + c;
                        vp[idx] = v[idx];
                        let h = hs[idx];
                        let d = |kk: usize| (row(&f1, offs[a], kk) - row(f0, offs[a], kk)) / h;
                        lb.diag[k].set_column(c, &d(k));
                        lb.upper[k - 1].set_column(c, &d(k - 1));
                        if k + 1 < ns[a] {
                            lb.lower[k + 1].set_column(c, &d(k + 1));
                        }
                    }
                }
            }
        }
    }

    /// `self ← other` (same structure), without allocating.
    pub fn copy_from(&mut self, other: &BlockMatrix) {
        self.body = other.body;
        for (a, b) in self.lines.iter_mut().zip(&other.lines) {
            a.diag.copy_from_slice(&b.diag);
            a.lower.copy_from_slice(&b.lower);
            a.upper.copy_from_slice(&b.upper);
            a.from_body = b.from_body;
            a.to_body = b.to_body;
        }
    }

    /// `self ← α self + β other` (same structure).
    pub fn combine(&mut self, alpha: f64, other: &BlockMatrix, beta: f64) {
        self.body = self.body * alpha + other.body * beta;
        for (a, b) in self.lines.iter_mut().zip(&other.lines) {
            for (x, y) in a.diag.iter_mut().zip(&b.diag).chain(a.lower.iter_mut().zip(&b.lower)).chain(a.upper.iter_mut().zip(&b.upper)) {
                *x = *x * alpha + y * beta;
            }
            a.from_body = a.from_body * alpha + b.from_body * beta;
            a.to_body = a.to_body * alpha + b.to_body * beta;
        }
    }

    /// Adds `d[i]` to each diagonal entry.
    pub fn add_diagonal(&mut self, d: &[f64]) {
        for i in 0..3 {
            self.body[(i, i)] += d[i];
        }
        for (a, lb) in self.lines.iter_mut().enumerate() {
            for (k, b) in lb.diag.iter_mut().enumerate() {
                for c in 0..2 {
                    b[(c, c)] += d[self.offsets[a] + 2 * k + c];
                }
            }
        }
    }

    /// The diagonal entries.
    pub fn diagonal(&self) -> Vec<f64> {
        let mut d = vec![0.0; self.dof];
        for i in 0..3 {
            d[i] = self.body[(i, i)];
        }
        for (a, lb) in self.lines.iter().enumerate() {
            for (k, b) in lb.diag.iter().enumerate() {
                d[self.offsets[a] + 2 * k] = b[(0, 0)];
                d[self.offsets[a] + 2 * k + 1] = b[(1, 1)];
            }
        }
        d
    }

    /// Removes the body's coupling: its rows and columns become `body`.
    pub fn decouple_body(&mut self, body: Matrix3<f64>) {
        self.body = body;
        for lb in &mut self.lines {
            lb.from_body = SMatrix::zeros();
            lb.to_body = SMatrix::zeros();
        }
    }

    /// `out = self · x`.
    pub fn mul(&self, x: &[f64], out: &mut [f64]) {
        let xb = Vector3::new(x[0], x[1], x[2]);
        let mut ob = self.body * xb;
        for (a, lb) in self.lines.iter().enumerate() {
            let off = self.offsets[a];
            let n = lb.diag.len();
            let node = |k: usize| Vector2::new(x[off + 2 * k], x[off + 2 * k + 1]);
            for k in 0..n {
                let mut y = lb.diag[k] * node(k);
                if k > 0 {
                    y += lb.lower[k] * node(k - 1);
                }
                if k + 1 < n {
                    y += lb.upper[k] * node(k + 1);
                }
                if k == 0 {
                    y += lb.from_body * xb;
                    ob += lb.to_body * node(0);
                }
                out[off + 2 * k] = y.x;
                out[off + 2 * k + 1] = y.y;
            }
        }
        out[0] = ob.x;
        out[1] = ob.y;
        out[2] = ob.z;
    }

    /// Solves `self · x = rhs`. With `hold_body` the body's unknowns are
    /// fixed at zero and its rows ignored. `None` if a block is singular.
    pub fn solve(&self, rhs: &[f64], hold_body: bool, x: &mut [f64]) -> Option<()> {
        self.solve_with(rhs, hold_body, x, &mut SolveWork::default())
    }

    /// [`BlockMatrix::solve`] with reusable workspace (no allocation once warm).
    pub fn solve_with(&self, rhs: &[f64], hold_body: bool, x: &mut [f64], work: &mut SolveWork) -> Option<()> {
        // Per line: T [Y | Z] = [g | C], T the band, C the body coupling on
        // the first block row; then the body from its Schur complement.
        let mut schur = self.body;
        let mut rhs_b = Vector3::new(rhs[0], rhs[1], rhs[2]);
        work.sols.resize_with(self.lines.len(), Vec::new);
        for (a, lb) in self.lines.iter().enumerate() {
            let off = self.offsets[a];
            let n = lb.diag.len();
            let cprime = &mut work.cprime;
            cprime.clear();
            let dprime = &mut work.sols[a];
            dprime.clear();
            for k in 0..n {
                let mut dk = lb.diag[k];
                let mut b = SMatrix::<f64, 2, 4>::zeros();
                b[(0, 0)] = rhs[off + 2 * k];
                b[(1, 0)] = rhs[off + 2 * k + 1];
                if k == 0 {
                    b.fixed_view_mut::<2, 3>(0, 1).copy_from(&lb.from_body);
                }
                if k > 0 {
                    dk -= lb.lower[k] * cprime[k - 1];
                    b -= lb.lower[k] * dprime[k - 1];
                }
                let inv = dk.try_inverse()?;
                cprime.push(inv * lb.upper[k]);
                dprime.push(inv * b);
            }
            for k in (0..n.saturating_sub(1)).rev() {
                let next = dprime[k + 1];
                dprime[k] -= cprime[k] * next;
            }
            let first = dprime[0];
            schur -= lb.to_body * first.fixed_view::<2, 3>(0, 1);
            rhs_b -= lb.to_body * first.column(0);
        }
        let xb = if hold_body { Vector3::zeros() } else { schur.try_inverse()? * rhs_b };
        x[0] = xb.x;
        x[1] = xb.y;
        x[2] = xb.z;
        for (a, dp) in work.sols.iter().enumerate() {
            let off = self.offsets[a];
            for (k, s) in dp.iter().enumerate() {
                let v = s.column(0) - s.fixed_view::<2, 3>(0, 1) * xb;
                x[off + 2 * k] = v.x;
                x[off + 2 * k + 1] = v.y;
            }
        }
        x.iter().all(|v| v.is_finite()).then_some(())
    }
}
