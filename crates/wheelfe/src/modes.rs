//! Modes of every requested harmonic, solved in parallel, with their identification.

use crate::assembly::{Boundary, FIXED, Harmonic};
use crate::eigen::{self, Method};
use crate::element::{Material, physical};
use crate::mesh::Mesh;
use crate::{Error, Result};
use rayon::prelude::*;
use squeal_core::modal::ModeType;
use std::f64::consts::PI;

/// What to solve for.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Numbers of nodal diameters n.
    pub harmonics: Vec<u32>,
    /// All modes below this frequency (Hz).
    pub f_max: f64,
    pub boundary: Boundary,
    pub method: Method,
    /// Nodes with `r ≥ rim_radius` form the rim whose motion names the mode type;
    /// `None`: the outer 15 % of the radial extent.
    pub rim_radius: Option<f64>,
    /// Checked before and after every harmonic's eigen-solve (Ctrl-C from the binding);
    /// ticked once per finished harmonic.
    pub interrupt: squeal_core::Interrupt,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            harmonics: (0..=12).collect(),
            f_max: 12_000.0,
            boundary: Boundary::free(),
            method: Method::Auto,
            rim_radius: None,
            interrupt: squeal_core::Interrupt::default(),
        }
    }
}

/// One mode of one harmonic (the `Cos` member for n ≥ 1).
#[derive(Debug, Clone, PartialEq)]
pub struct HarmonicMode {
    /// Natural frequency (Hz; 0 for a rigid-body mode).
    pub frequency: f64,
    pub kind: ModeType,
    pub nodal_circles: u32,
    /// Nodal amplitudes `(U_r, U_θ, U_z)` per node (zeros at fixed DOFs), normalised to
    /// unit per-radian mass `∫ ρ |U|² r dA = 1` (divide by √π, or √(2π) at n = 0, for the
    /// 3-D normalisation).
    pub shape: Vec<[f64; 3]>,
}

/// The modes of one number of nodal diameters.
#[derive(Debug, Clone, PartialEq)]
pub struct HarmonicModes {
    pub n: u32,
    pub modes: Vec<HarmonicMode>,
    /// Free DOFs of the eigenproblem.
    pub ndof: usize,
}

/// All harmonics of one cross-section.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    pub mesh: Mesh,
    pub material: Material,
    pub harmonics: Vec<HarmonicModes>,
}

/// Solve every harmonic of `options` (in parallel, one rayon task per harmonic).
pub fn solve(mesh: &Mesh, material: &Material, options: &Options) -> Result<Solution> {
    let material = material.validated()?;
    check(options)?;
    let ctx = Context::new(mesh, &material, options)?;
    let harmonics = options
        .harmonics
        .par_iter()
        .map(|&n| {
            let h = Harmonic::assemble(mesh, &material, &options.boundary, n)?;
            Ok(ctx.modes(&h)?.0)
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(Solution {
        mesh: mesh.clone(),
        material,
        harmonics,
    })
}

/// Check the options' band and harmonics.
pub(crate) fn check(options: &Options) -> Result<()> {
    contact::error::positive("f_max", options.f_max)?;
    if options.harmonics.is_empty() {
        return Err(Error::input("harmonics", "is empty"));
    }
    if let Some(&n) = options.harmonics.iter().find(|&&n| n > 1000) {
        return Err(Error::input(
            "harmonics",
            format!("n = {n} is unreasonably large"),
        ));
    }
    let mut sorted = options.harmonics.clone();
    sorted.sort_unstable();
    sorted.dedup();
    if sorted.len() != options.harmonics.len() {
        return Err(Error::input("harmonics", "contains duplicates"));
    }
    Ok(())
}

/// What solving one assembled harmonic needs besides its matrices.
pub(crate) struct Context<'a> {
    interrupt: &'a squeal_core::Interrupt,
    mesh: &'a Mesh,
    material: &'a Material,
    lambda_max: f64,
    method: Method,
    rim: f64,
    lo: f64,
    hi: f64,
}

impl<'a> Context<'a> {
    pub(crate) fn new(
        mesh: &'a Mesh,
        material: &'a Material,
        options: &'a Options,
    ) -> Result<Self> {
        let (lo, hi) = mesh_bounds(mesh);
        let rim = match options.rim_radius {
            Some(r) => contact::error::finite("rim_radius", r)?,
            None => hi - 0.15 * (hi - lo),
        };
        Ok(Context {
            interrupt: &options.interrupt,
            mesh,
            material,
            lambda_max: (2.0 * PI * options.f_max).powi(2),
            method: options.method,
            rim,
            lo,
            hi,
        })
    }

    /// The modes of an assembled harmonic below `f_max`, identified, and their reduced
    /// eigenvectors (M-normalised).
    pub(crate) fn modes(&self, h: &Harmonic) -> Result<(HarmonicModes, Vec<Vec<f64>>)> {
        // Ctrl-C is seen between the eigen-solves (each one bounded by the band)
        self.interrupt.check("wheel FE")?;
        let pairs = eigen::solve(h, self.lambda_max, self.method)?;
        self.interrupt.check("wheel FE")?;
        self.interrupt.tick();
        let modes = pairs
            .lambda
            .iter()
            .zip(&pairs.vectors)
            .map(|(&lam, v)| {
                let shape = expand(h, v);
                let (kind, nodal_circles) =
                    identify(self.mesh, self.material, &shape, self.rim, self.lo, self.hi);
                HarmonicMode {
                    frequency: lam.max(0.0).sqrt() / (2.0 * PI),
                    kind,
                    nodal_circles,
                    shape,
                }
            })
            .collect();
        Ok((
            HarmonicModes {
                n: h.n,
                modes,
                ndof: h.dofs.ndof,
            },
            pairs.vectors,
        ))
    }
}

fn mesh_bounds(mesh: &Mesh) -> (f64, f64) {
    mesh.nodes
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p[0]), b.max(p[0]))
        })
}

/// Reduced eigenvector to nodal `(U_r, U_θ, U_z)`.
fn expand(h: &Harmonic, v: &[f64]) -> Vec<[f64; 3]> {
    let nn = h.dofs.reduced.len() / 3;
    (0..nn)
        .map(|i| {
            let mut u = [0.0; 3];
            for d in 0..3 {
                let g = h.dofs.reduced[3 * i + d];
                if g != FIXED {
                    u[d] = h.dofs.coef[3 * i + d] * v[g];
                }
            }
            u
        })
        .collect()
}

/// Mode type from the rim's motion as a rigid section (as for a ring): out-of-plane
/// (axial translation + twist about the circumferential axis) → axial; in-plane radial or
/// circumferential translation otherwise, whichever carries more kinetic energy.
/// Nodal circles: sign changes along the radius of the dominant component (axial for
/// axial modes), averaged in radial bands and ignoring bands below 10 % of the peak.
fn identify(
    mesh: &Mesh,
    mat: &Material,
    shape: &[[f64; 3]],
    rim: f64,
    lo: f64,
    hi: f64,
) -> (ModeType, u32) {
    const BANDS: usize = 40;
    let mut bands = vec![[0.0f64; 3]; BANDS];
    let mut weight = vec![0.0f64; BANDS];
    // Rim samples (weight, r, z, u) at element centroids.
    let mut rim_pts: Vec<(f64, f64, f64, [f64; 3])> = Vec::new();
    for (e, nodes) in mesh.elements.iter().enumerate() {
        let x = mesh.element_coords(e);
        let (nn, _, _, r, det) = physical(&x, 1.0 / 3.0, 1.0 / 3.0);
        let z: f64 = (0..6).map(|a| nn[a] * x[a][1]).sum();
        let mut u = [0.0; 3];
        for a in 0..6 {
            for d in 0..3 {
                u[d] += nn[a] * shape[nodes[a]][d];
            }
        }
        let w = 0.5 * det * r * mat.density;
        if r >= rim {
            rim_pts.push((w, r, z, u));
        }
        let b = (((r - lo) / (hi - lo) * BANDS as f64) as usize).min(BANDS - 1);
        for d in 0..3 {
            bands[b][d] += w * u[d];
        }
        weight[b] += w;
    }
    let mass: f64 = rim_pts.iter().map(|p| p.0).sum();
    let (mut rc, mut zc, mut um) = (0.0, 0.0, [0.0f64; 3]);
    for &(w, r, z, u) in &rim_pts {
        rc += w * r / mass;
        zc += w * z / mass;
        for d in 0..3 {
            um[d] += w * u[d] / mass;
        }
    }
    let (mut num, mut inertia) = (0.0, 0.0);
    for &(w, r, z, u) in &rim_pts {
        let (dr, dz) = (r - rc, z - zc);
        num += w * ((u[2] - um[2]) * dr - (u[0] - um[0]) * dz);
        inertia += w * (dr * dr + dz * dz);
    }
    let psi = if inertia > 0.0 { num / inertia } else { 0.0 };
    let out_of_plane = mass * um[2] * um[2] + inertia * psi * psi;
    let (radial, circ) = (mass * um[0] * um[0], mass * um[1] * um[1]);
    let (kind, d) = if out_of_plane >= radial && out_of_plane >= circ {
        (ModeType::Axial, 2)
    } else if radial >= circ {
        (ModeType::Radial, 0)
    } else {
        (ModeType::Circumferential, 1)
    };
    let mean: Vec<f64> = (0..BANDS)
        .filter(|&b| weight[b] > 0.0)
        .map(|b| bands[b][d] / weight[b])
        .collect();
    let peak = mean.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    let mut circles = 0;
    let mut last = 0.0f64;
    for &v in mean.iter().filter(|v| v.abs() >= 0.1 * peak) {
        if last != 0.0 && v.signum() != last.signum() {
            circles += 1;
        }
        last = v;
    }
    (kind, circles)
}
