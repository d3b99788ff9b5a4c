//! Normal surface velocity of the FE modes over the whole outer surface, for sound power.
//!
//! A radiating surface sees only the normal velocity. For every mode of a [`Solution`] the
//! mean square normal displacement is integrated over the boundary of the cross-section
//! swept round the axis, split by the direction of the outward normal `(n_r, n_z)`: each
//! surface element counts with weight `n_z²` to the axial family (web, rim and hub faces)
//! and `n_r²` to the radial family (tread, rim underside, bore), so that a chamfer at 45°
//! counts half to each and no face is classified by a tie. These are the two surface families of the
//! wheel radiation models (Thompson, *Railway Noise and Vibration*, 2009, §5.4: axial
//! and radial motion radiate with different efficiencies).
//!
//! With the 3-D mass normalisation of the modal table (÷√π for n ≥ 1, ÷√(2π) at n = 0) the
//! circumferential integral of `cos² nθ` cancels the normalisation exactly, so
//! `∫_S u_n² dS = ∫_Γ U_n² r ds` with the per-radian nodal shape `U` of [`HarmonicMode`]
//! and `Γ` the outline. A mode moving with modal velocity amplitude `q̇` then has the
//! space- and time-averaged mean square normal velocity `⟨v²⟩ = ½ q̇² · integral / area`
//! on each family.

use crate::mesh::Mesh;
use crate::modes::Solution;
use squeal_core::modal::ModeType;
use std::collections::HashMap;
use std::f64::consts::PI;

/// Area and normal-displacement integral of one surface family.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Family {
    /// Weighted 3-D surface area `2π ∫ w r ds` (m²).
    pub area: f64,
    /// `∫_S u_n² dS` of the 3-D mass-normalised mode (m⁴/kg).
    pub normal_square: f64,
}

/// One mode of one harmonic, on the surface.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceMode {
    pub n: u32,
    /// Index of the mode within its harmonic (as in [`Solution::harmonics`]).
    pub index: usize,
    pub frequency: f64,
    pub kind: ModeType,
    pub nodal_circles: u32,
    /// Axial family (weight `n_z²`).
    pub axial: Family,
    /// Radial family (weight `n_r²`).
    pub radial: Family,
}

/// Boundary edges of a 6-node mesh as (corner, mid, corner), in the element's
/// counter-clockwise order (so the outward normal is the tangent turned clockwise).
pub fn boundary_edges(mesh: &Mesh) -> Vec<[usize; 3]> {
    let mut count: HashMap<(usize, usize), (usize, [usize; 3])> = HashMap::new();
    for e in &mesh.elements {
        for edge in [[e[0], e[3], e[1]], [e[1], e[4], e[2]], [e[2], e[5], e[0]]] {
            let key = (edge[0].min(edge[2]), edge[0].max(edge[2]));
            count.entry(key).or_insert((0, edge)).0 += 1;
        }
    }
    let mut edges: Vec<[usize; 3]> = count
        .into_values()
        .filter(|(c, _)| *c == 1)
        .map(|(_, e)| e)
        .collect();
    edges.sort_unstable();
    edges
}

/// Four-point Gauss–Legendre rule on [-1, 1]: exact to degree 7, which covers
/// `U_n² r |x'|` on a quadratic edge (4 + 2 + 1).
const GAUSS: [(f64, f64); 4] = [
    (-0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
    (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
];

/// One Gauss point of the boundary.
struct Sample {
    /// Edge nodes (corner, mid, corner) and their shape-function values.
    nodes: [usize; 3],
    shape: [f64; 3],
    /// Outward unit normal `(n_r, n_z)`.
    normal: [f64; 2],
    /// `r |x'| w`: the weight of `∫ · r ds`.
    weight: f64,
}

/// Surface integrals of every mode of `solution`, harmonic by harmonic.
pub fn surface_modes(solution: &Solution) -> Vec<SurfaceMode> {
    surface_modes_except(solution, None)
}

/// [`surface_modes`] without the bore (edges whose nodes all lie at `r ≤ bore`): a wheel on
/// its axle ([`crate::wheelset`]) moves its bore with the axle, a surface that does not
/// radiate.
pub fn surface_modes_except(solution: &Solution, bore: Option<f64>) -> Vec<SurfaceMode> {
    let mesh = &solution.mesh;
    let mut edges = boundary_edges(mesh);
    if let Some(b) = bore {
        let tol = 1e-9 * mesh.nodes.iter().fold(0.0f64, |s, p| s.max(p[0]));
        edges.retain(|e| e.iter().any(|&i| mesh.nodes[i][0] > b + tol));
    }
    let mut samples: Vec<Sample> = Vec::new();
    for e in &edges {
        let x = e.map(|i| mesh.nodes[i]);
        for &(s, w) in &GAUSS {
            let nn = [0.5 * s * (s - 1.0), 1.0 - s * s, 0.5 * s * (s + 1.0)];
            let dn = [s - 0.5, -2.0 * s, s + 0.5];
            let (mut r, mut dr, mut dz) = (0.0, 0.0, 0.0);
            for a in 0..3 {
                r += nn[a] * x[a][0];
                dr += dn[a] * x[a][0];
                dz += dn[a] * x[a][1];
            }
            let jac = (dr * dr + dz * dz).sqrt();
            if jac == 0.0 || r <= 0.0 {
                continue;
            }
            samples.push(Sample {
                nodes: *e,
                shape: nn,
                normal: [dz / jac, -dr / jac],
                weight: r * jac * w,
            });
        }
    }
    let mut out = Vec::new();
    for h in &solution.harmonics {
        for (index, m) in h.modes.iter().enumerate() {
            let (mut axial, mut radial) = (Family::default(), Family::default());
            for Sample {
                nodes,
                shape,
                normal,
                weight: w,
            } in &samples
            {
                let (mut ur, mut uz) = (0.0, 0.0);
                for a in 0..3 {
                    ur += shape[a] * m.shape[nodes[a]][0];
                    uz += shape[a] * m.shape[nodes[a]][2];
                }
                let un = ur * normal[0] + uz * normal[1];
                // split by the normal's direction cosines: a 45° chamfer counts half to each
                let (wz, wr) = (normal[1] * normal[1], normal[0] * normal[0]);
                axial.area += 2.0 * PI * w * wz;
                axial.normal_square += un * un * w * wz;
                radial.area += 2.0 * PI * w * wr;
                radial.normal_square += un * un * w * wr;
            }
            out.push(SurfaceMode {
                n: h.n,
                index,
                frequency: m.frequency,
                kind: m.kind,
                nodal_circles: m.nodal_circles,
                axial,
                radial,
            });
        }
    }
    out
}
