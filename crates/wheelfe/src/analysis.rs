//! One-call analyses: outline or wheel geometry in, modal table out.

use crate::Result;
use crate::assembly::Boundary;
use crate::element::Material;
use crate::mesh::Mesh;
use crate::modes::{Options, Solution, solve};
use crate::outline::Outline;
use crate::table::{Damping, modal_table, surface_points};
use crate::wheel::WheelGeometry;
use squeal_core::modal::ModalTable;

/// The FE solution and the modal table sampled from it (with the rotating terms of every
/// harmonic, [`crate::rotating`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    pub solution: Solution,
    pub table: ModalTable,
}

/// Default element size of a generic cross-section: about 400 elements.
pub fn default_mesh_size(outline: &Outline) -> f64 {
    (outline.area() / 400.0).sqrt()
}

/// Default element size of a wheel: 8 mm (within 0.1 % of a 5.5 mm mesh for the Table 1
/// modes, see the mesh-convergence test in tests/x60.rs).
pub const WHEEL_MESH_SIZE: f64 = 0.008;

/// Modes of a closed cross-section. `points`: profile positions `y` (= the outline's `z`)
/// for the shapes, on the outer surface; `None`: the vertex of largest radius.
pub fn axisymmetric_modes(
    outline: &Outline,
    material: &Material,
    options: &Options,
    mesh_size: Option<f64>,
    points: Option<&[f64]>,
    damping: Damping,
) -> Result<Analysis> {
    let h = mesh_size.unwrap_or_else(|| default_mesh_size(outline));
    let mesh = Mesh::new(outline, h)?;
    let solution = solve(&mesh, material, options)?;
    let rotation = crate::rotating::project(&solution, &options.boundary)?;
    let ys: Vec<f64> = match points {
        Some(p) => p.to_vec(),
        None => {
            let top = outline
                .vertices()
                .iter()
                .copied()
                .fold(
                    [f64::NEG_INFINITY, 0.0],
                    |a, p| if p[0] > a[0] { p } else { a },
                );
            vec![top[1]]
        }
    };
    let pts = surface_points(outline, &ys)?;
    let table = modal_table(&solution, &pts, damping, Some(&rotation))?;
    Ok(Analysis { solution, table })
}

/// Modes of a parametric wheel, hub bore fixed (axle fit), shapes at
/// [`WheelGeometry::tread_positions`], rim type from the rim below the tread.
pub fn wheel_modes(
    geometry: &WheelGeometry,
    material: &Material,
    harmonics: Vec<u32>,
    f_max: f64,
    mesh_size: Option<f64>,
    damping: Damping,
) -> Result<Analysis> {
    wheel_modes_interruptible(
        geometry,
        material,
        harmonics,
        f_max,
        mesh_size,
        damping,
        squeal_core::Interrupt::default(),
    )
}

/// [`wheel_modes`] that stops between harmonics once `interrupt` is set.
pub fn wheel_modes_interruptible(
    geometry: &WheelGeometry,
    material: &Material,
    harmonics: Vec<u32>,
    f_max: f64,
    mesh_size: Option<f64>,
    damping: Damping,
    interrupt: squeal_core::Interrupt,
) -> Result<Analysis> {
    let outline = geometry.outline()?;
    let options = Options {
        harmonics,
        f_max,
        boundary: Boundary::fixed_radius(geometry.bore_radius),
        rim_radius: Some(geometry.rim_inner_radius()),
        interrupt,
        ..Options::default()
    };
    axisymmetric_modes(
        &outline,
        material,
        &options,
        Some(mesh_size.unwrap_or(WHEEL_MESH_SIZE)),
        Some(&WheelGeometry::tread_positions()),
        damping,
    )
}

/// Campbell diagram of a closed cross-section (see [`crate::campbell`]): modes of
/// `options`, rotating terms projected on them, waves at each spin of `speeds` (rad/s).
pub fn campbell_diagram(
    outline: &Outline,
    material: &Material,
    options: &Options,
    mesh_size: Option<f64>,
    speeds: &[f64],
    centrifugal: bool,
) -> Result<Vec<crate::campbell::CampbellPoint>> {
    let h = mesh_size.unwrap_or_else(|| default_mesh_size(outline));
    let mesh = Mesh::new(outline, h)?;
    let solution = solve(&mesh, material, options)?;
    let rotation = crate::rotating::project(&solution, &options.boundary)?;
    options.interrupt.check("Campbell diagram")?;
    crate::campbell::campbell(&solution, &rotation, speeds, centrifugal)
}
