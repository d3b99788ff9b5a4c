//! One FASTSIM cell with a local friction law and friction memory: the steady map from the
//! trial traction (the upstream cell's traction plus the rigid-slip increment of the step)
//! and the upstream friction coefficient to this cell's traction and μ, and its Jacobian.
//!
//! Units: traction (Pa), flexibilities `L1, L2` (m/Pa), step `h` (m), slip `σ` per unit
//! rolled distance. A slipping cell keeps FASTSIM's radial projection: `p = g p_t/|p_t|`
//! with `g = μ p_n`, and its slip is `s = (L1 Δp_x, L2 Δp_y)/h`, `Δp = p − p_t`, so that
//! `σ = (|p_t| − g) c_L / h` with `c_L = |(L1 n_x, L2 n_y)|`, `n = p_t/|p_t|`.

use super::law::{LocalLaw, Memory};
use crate::error::{Error, Result};

/// Inputs of a cell that do not change with the state.
#[derive(Debug, Clone, Copy)]
pub struct CellParams<'a> {
    pub law: &'a LocalLaw,
    pub memory: Option<&'a Memory>,
    pub flex: [f64; 2],
    pub speed: f64,
}

/// The solved cell: traction, μ, slip, and `∂(p_x, p_y, μ)/∂(p_t,x, p_t,y, μ_prev)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cell {
    pub p: [f64; 2],
    pub mu: f64,
    pub sigma: f64,
    pub slip: bool,
    pub jac: [[f64; 3]; 3],
}

/// μ after one step at slip `σ` from `mu_prev`, and `dμ/dσ`, `dμ/dμ_prev`.
fn step_mu(c: &CellParams, h: f64, sigma: f64, mu_prev: f64) -> (f64, f64, f64) {
    let (ms, dms) = c.law.eval(sigma, c.speed);
    match c.memory {
        None => (ms, dms, 0.0),
        Some(m) => {
            let (th, dth) = m.theta(h, sigma, c.speed);
            (
                th * mu_prev + (1.0 - th) * ms,
                dth * (mu_prev - ms) + (1.0 - th) * dms,
                th,
            )
        }
    }
}

/// Solve one cell of step `h` with normal pressure `pn`. `frozen`: μ does not respond to a
/// perturbation (constant friction, the `λ = 0` variant): the Jacobian's μ row and column
/// are those of a constant μ.
pub fn solve_cell(
    c: &CellParams,
    h: f64,
    pn: f64,
    pt: [f64; 2],
    mu_prev: f64,
    frozen: bool,
) -> Result<Cell> {
    let r = pt[0].hypot(pt[1]);
    let (mu0, _, th0) = step_mu(c, h, 0.0, mu_prev);
    if r <= mu0 * pn || pn <= 0.0 {
        let dmu = if frozen { 0.0 } else { th0 };
        return Ok(Cell {
            p: if pn > 0.0 { pt } else { [0.0; 2] },
            mu: mu0,
            sigma: 0.0,
            slip: false,
            jac: if pn > 0.0 {
                [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, dmu]]
            } else {
                [[0.0; 3]; 3]
            },
        });
    }
    let n = [pt[0] / r, pt[1] / r];
    let [l1, l2] = c.flex;
    let cl = (l1 * l1 * n[0] * n[0] + l2 * l2 * n[1] * n[1]).sqrt();
    let k = h / cl; // the cell's elastic stiffness per unit slip (Pa)
    // R(σ) = μ(σ) p_n − r + σ k = 0; R(0) < 0 and R → +∞: bracket and Newton.
    let res = |s: f64| {
        let (m, dm, _) = step_mu(c, h, s, mu_prev);
        (m * pn - r + s * k, dm * pn + k)
    };
    let (mut lo, mut hi) = (0.0, r / k);
    let mut s = (r - mu0 * pn) / k;
    let mut ok = false;
    for _ in 0..100 {
        let (f, df) = res(s);
        if f < 0.0 {
            lo = s;
        } else {
            hi = s;
        }
        let next = if df > 0.0 { s - f / df } else { f64::NAN };
        let next = if next > lo && next < hi {
            next
        } else {
            0.5 * (lo + hi)
        };
        if (next - s).abs() <= 1e-14 * s.abs().max(1e-12) {
            s = next;
            ok = true;
            break;
        }
        s = next;
    }
    if !ok {
        // Newton kept landing near one end of the bracket (a residual that bends, far from the
        // steady state): bisect what is left. Only reached where the loop above failed, so a
        // solve that converged there is unchanged.
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if res(mid).0 < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
            if hi - lo <= 1e-15 * hi.abs().max(1e-12) {
                s = 0.5 * (lo + hi);
                ok = true;
                break;
            }
        }
    }
    let (mu, dmu_ds, dmu_dprev) = step_mu(c, h, s, mu_prev);
    let rs = dmu_ds * pn + k;
    if !ok {
        return Err(Error::Convergence {
            what: "non-steady contact cell".into(),
            iterations: 300,
            residual: res(s).0,
            detail: format!(
                "the slip of a cell did not converge (slip {s:.3e}, trial |p| {r:.3e} Pa)"
            ),
        });
    }
    if rs <= 0.0 {
        // The cell's traction equation has lost uniqueness: the falling slope outweighs the
        // cell's stiffness. Friction memory (or a longer d_c, or a coarser cell) is needed.
        return Err(Error::input(
            "friction",
            format!(
                "the local falling law is ill-posed on this grid (dR/dσ = {rs:.3e} Pa at slip {s:.3e}): \
                 use friction memory or a longer memory distance"
            ),
        ));
    }
    let g = mu * pn;
    // Perturbations: dr = n·dp_t, dn = (I − nnᵀ) dp_t / r, dc_L from dn.
    // dσ = −(R_r dr + R_μp dμ_p + R_cl dc_L)/R_σ with R_r = −1, R_μp = θ p_n, R_cl = −σ h/c_L².
    let (dmu_ds, dmu_dprev) = if frozen {
        (0.0, 0.0)
    } else {
        (dmu_ds, dmu_dprev)
    };
    let rs = dmu_ds * pn + k;
    let mut jac = [[0.0; 3]; 3];
    for j in 0..3 {
        // unit perturbation of input j: (dp_t,x, dp_t,y, dμ_prev)
        let dpt = match j {
            0 => [1.0, 0.0],
            1 => [0.0, 1.0],
            _ => [0.0, 0.0],
        };
        let dmp = if j == 2 { 1.0 } else { 0.0 };
        let dr = n[0] * dpt[0] + n[1] * dpt[1];
        let dn = [(dpt[0] - n[0] * dr) / r, (dpt[1] - n[1] * dr) / r];
        let dcl = (l1 * l1 * n[0] * dn[0] + l2 * l2 * n[1] * dn[1]) / cl;
        let r_cl = -s * h / (cl * cl);
        let ds = -(-dr + dmu_dprev * pn * dmp + r_cl * dcl) / rs;
        let dmu = dmu_ds * ds + dmu_dprev * dmp;
        let dg = pn * dmu;
        jac[0][j] = n[0] * dg + g * dn[0];
        jac[1][j] = n[1] * dg + g * dn[1];
        jac[2][j] = dmu;
    }
    Ok(Cell {
        p: [g * n[0], g * n[1]],
        mu,
        sigma: s,
        slip: true,
        jac,
    })
}
