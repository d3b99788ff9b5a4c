//! The potential contact area: a rectangle `[-x_half, x_half] × [-y_half, y_half]` (centred on
//! the patch centre, `x` rolling, `y` lateral) of `nx × ny` equal rectangular elements.
//! Element `(i, j)` (index `j·nx + i`) has its centre at `x_i = -x_half + (i + ½) dx`,
//! `y_j = -y_half + (j + ½) dy`; `i` grows towards the **leading** edge (`+x`).

use crate::error::{Error, Result, positive};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    pub nx: usize,
    pub ny: usize,
    /// Element sizes (m).
    pub dx: f64,
    pub dy: f64,
    /// Half-lengths of the potential contact area (m).
    pub x_half: f64,
    pub y_half: f64,
}

impl Grid {
    /// `nx × ny` elements (each 2 … 1024) on the rectangle of half-lengths `x_half`, `y_half` (m).
    pub fn new(nx: usize, ny: usize, x_half: f64, y_half: f64) -> Result<Self> {
        for (name, v) in [("nx", nx), ("ny", ny)] {
            if !(2..=1024).contains(&v) {
                return Err(Error::input(name, format!("must be in 2..=1024, got {v}")));
            }
        }
        positive("x_half", x_half)?;
        positive("y_half", y_half)?;
        Ok(Self {
            nx,
            ny,
            dx: 2.0 * x_half / nx as f64,
            dy: 2.0 * y_half / ny as f64,
            x_half,
            y_half,
        })
    }

    pub fn len(&self) -> usize {
        self.nx * self.ny
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    pub fn x(&self, i: usize) -> f64 {
        -self.x_half + (i as f64 + 0.5) * self.dx
    }

    pub fn y(&self, j: usize) -> f64 {
        -self.y_half + (j as f64 + 0.5) * self.dy
    }

    /// Element area (m²).
    pub fn area(&self) -> f64 {
        self.dx * self.dy
    }

    /// The Hertzian gap `h = A x² + B y²` at the element centres (curvature sums in 1/m).
    pub fn hertz_gap(&self, curvature_long: f64, curvature_lat: f64) -> Vec<f64> {
        let mut h = Vec::with_capacity(self.len());
        for j in 0..self.ny {
            let y = self.y(j);
            for i in 0..self.nx {
                let x = self.x(i);
                h.push(curvature_long * x * x + curvature_lat * y * y);
            }
        }
        h
    }
}
