//! Global harmonic stiffness and mass, constrained DOFs removed, lower triangle stored.

use crate::element::{Material, matrices};
use crate::mesh::Mesh;
use crate::{Error, Result};
use faer::sparse::{Pair, SparseColMat, SymbolicSparseColMat};

/// Which DOFs are held: `fixed_radius` fixes every node with `r ≤ b` (the axle fit at the
/// hub bore); `fixed_nodes` holds chosen `(U_r, U_θ, U_z)` of chosen nodes.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Boundary {
    pub fixed_radius: Option<f64>,
    pub fixed_nodes: Vec<(usize, [bool; 3])>,
}

impl Boundary {
    /// A free body.
    pub fn free() -> Self {
        Self::default()
    }

    /// Every node with `r ≤ radius` fixed.
    pub fn fixed_radius(radius: f64) -> Self {
        Boundary {
            fixed_radius: Some(radius),
            fixed_nodes: Vec::new(),
        }
    }
}

/// The DOF map of one harmonic: global DOF `3 node + {r, θ, z}` to reduced index, times
/// `coef` (1 for a free DOF; a slaved DOF, e.g. a bore node tied to the axle in
/// [`crate::wheelset`], is `coef ×` the reduced DOF it follows).
#[derive(Debug, Clone)]
pub struct DofMap {
    pub reduced: Vec<usize>,
    pub coef: Vec<f64>,
    pub ndof: usize,
}

pub const FIXED: usize = usize::MAX;

impl DofMap {
    /// Apply the boundary, plus the regularity conditions on the axis `r = 0` for harmonic
    /// `n` (u_r = u_θ = 0 for n = 0; u_z = 0 for n = 1; all zero for n ≥ 2).
    pub fn new(mesh: &Mesh, boundary: &Boundary, n: u32) -> Result<Self> {
        let nn = mesh.nodes.len();
        let mut fixed = vec![false; 3 * nn];
        if let Some(b) = boundary.fixed_radius {
            contact::error::finite("fixed_radius", b)?;
            let mut any = false;
            let tol = 1e-9 * mesh.nodes.iter().fold(0.0f64, |s, p| s.max(p[0]));
            for (i, p) in mesh.nodes.iter().enumerate() {
                if p[0] <= b + tol {
                    fixed[3 * i..3 * i + 3].fill(true);
                    any = true;
                }
            }
            if !any {
                return Err(Error::input(
                    "fixed_radius",
                    format!("{b} m is below the smallest radius of the cross-section"),
                ));
            }
        }
        for &(node, dofs) in &boundary.fixed_nodes {
            if node >= nn {
                return Err(Error::input(
                    "fixed_nodes",
                    format!("node {node} out of range (mesh has {nn})"),
                ));
            }
            for d in 0..3 {
                fixed[3 * node + d] |= dofs[d];
            }
        }
        for (i, p) in mesh.nodes.iter().enumerate() {
            if p[0] == 0.0 {
                let axis = match n {
                    0 => [true, true, false],
                    1 => [false, false, true],
                    _ => [true, true, true],
                };
                for d in 0..3 {
                    fixed[3 * i + d] |= axis[d];
                }
            }
        }
        let mut reduced = vec![FIXED; 3 * nn];
        let mut ndof = 0;
        for (g, f) in fixed.iter().enumerate() {
            if !f {
                reduced[g] = ndof;
                ndof += 1;
            }
        }
        if ndof == 0 {
            return Err(Error::input("fixed_radius", "every DOF is fixed"));
        }
        let coef = vec![1.0; reduced.len()];
        Ok(DofMap {
            reduced,
            coef,
            ndof,
        })
    }
}

/// Stiffness and mass of one harmonic on a shared lower-triangular pattern.
pub struct Harmonic {
    pub n: u32,
    pub dofs: DofMap,
    pub k: SparseColMat<usize, f64>,
    pub m: SparseColMat<usize, f64>,
}

/// Extra entries `(row, col, k, m)` of the reduced matrices (row ≥ col), e.g. the axle's
/// beam elements in [`crate::wheelset`].
pub type Extra = Vec<(usize, usize, f64, f64)>;

impl Harmonic {
    pub fn assemble(mesh: &Mesh, mat: &Material, boundary: &Boundary, n: u32) -> Result<Self> {
        let dofs = DofMap::new(mesh, boundary, n)?;
        Self::assemble_with(mesh, mat, dofs, n, &[])
    }

    /// Assemble on a given DOF map (slaved DOFs weighted by their `coef`), plus `extra`
    /// entries on reduced DOFs.
    pub fn assemble_with(
        mesh: &Mesh,
        mat: &Material,
        dofs: DofMap,
        n: u32,
        extra: &[(usize, usize, f64, f64)],
    ) -> Result<Self> {
        let ne = mesh.elements.len();
        let mut idx: Vec<Pair<usize, usize>> = Vec::with_capacity(ne * 171 + extra.len());
        let mut kv: Vec<f64> = Vec::with_capacity(ne * 171 + extra.len());
        let mut mv: Vec<f64> = Vec::with_capacity(ne * 171 + extra.len());
        let (mut ke, mut me) = ([0.0; 324], [0.0; 324]);
        for e in 0..ne {
            let x = mesh.element_coords(e);
            matrices(&x, n, mat, &mut ke, &mut me);
            let nodes = mesh.elements[e];
            for i in 0..18 {
                let li = 3 * nodes[i / 3] + i % 3;
                let gi = dofs.reduced[li];
                if gi == FIXED {
                    continue;
                }
                for j in 0..18 {
                    let lj = 3 * nodes[j / 3] + j % 3;
                    let gj = dofs.reduced[lj];
                    if gj == FIXED || gi < gj {
                        continue;
                    }
                    idx.push(Pair::new(gi, gj));
                    // Free DOFs have coef 1: the products are exact, the matrices unchanged.
                    let c = dofs.coef[li] * dofs.coef[lj];
                    kv.push(c * ke[i * 18 + j]);
                    mv.push(c * me[i * 18 + j]);
                }
            }
        }
        for &(i, j, k, m) in extra {
            debug_assert!(i >= j && i < dofs.ndof);
            idx.push(Pair::new(i, j));
            kv.push(k);
            mv.push(m);
        }
        let err = |e: String| Error::input("mesh", format!("sparse assembly failed: {e}"));
        let (sym, order) = SymbolicSparseColMat::try_new_from_indices(dofs.ndof, dofs.ndof, &idx)
            .map_err(|e| err(format!("{e:?}")))?;
        let k = SparseColMat::new_from_argsort(sym.clone(), &order, &kv)
            .map_err(|e| err(format!("{e:?}")))?;
        let m =
            SparseColMat::new_from_argsort(sym, &order, &mv).map_err(|e| err(format!("{e:?}")))?;
        Ok(Harmonic { n, dofs, k, m })
    }
}

/// `y = A x` for a symmetric matrix stored by its lower triangle.
pub fn sym_matvec(a: &SparseColMat<usize, f64>, x: &[f64], y: &mut [f64]) {
    y.fill(0.0);
    let a = a.as_ref();
    let (cp, ri, v) = (a.col_ptr(), a.row_idx(), a.val());
    for j in 0..a.ncols() {
        let xj = x[j];
        let mut acc = 0.0;
        for p in cp[j]..cp[j + 1] {
            let i = ri[p];
            y[i] += v[p] * xj;
            if i != j {
                acc += v[p] * x[i];
            }
        }
        y[j] += acc;
    }
}
