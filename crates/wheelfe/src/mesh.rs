//! 6-node triangle meshes of a cross-section, and their quality check.

use crate::delaunay::triangulate;
use crate::outline::Outline;
use crate::{Error, Result};
use std::collections::HashMap;

/// A mesh of quadratic triangles in the `(r, z)` plane.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// Node coordinates `(r, z)` (m).
    pub nodes: Vec<[f64; 2]>,
    /// Elements: corners 0, 1, 2 counter-clockwise, then the mid-edge nodes of 0-1, 1-2, 2-0.
    pub elements: Vec<[usize; 6]>,
}

/// Shape measures of a mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshQuality {
    /// Smallest interior angle of any element (degrees).
    pub min_angle_deg: f64,
    /// Largest ratio longest edge / shortest altitude... expressed as longest edge over
    /// twice the inradius-based equilateral measure (1 for equilateral).
    pub max_aspect: f64,
    /// Smallest element area over the mean element area.
    pub min_area_ratio: f64,
}

/// Elements worse than this are rejected: quadratic triangles lose accuracy fast below it.
pub const REJECT_ANGLE_DEG: f64 = 5.0;

impl Mesh {
    /// Mesh `outline` with element edges of about `h` (m).
    pub fn new(outline: &Outline, h: f64) -> Result<Self> {
        contact::error::positive("mesh_size", h)?;
        let (lo, hi) = outline.bounds();
        let span = (hi[0] - lo[0]).max(hi[1] - lo[1]);
        if h > span {
            return Err(Error::input(
                "mesh_size",
                format!("{h} m is larger than the cross-section ({span} m)"),
            ));
        }
        let (pts, tris) = triangulate(outline, h)?;
        let mut nodes = pts;
        let mut mids: HashMap<(usize, usize), usize> = HashMap::new();
        let mut elements = Vec::with_capacity(tris.len());
        for t in tris {
            let mut mid = |a: usize, b: usize, nodes: &mut Vec<[f64; 2]>| {
                *mids.entry((a.min(b), a.max(b))).or_insert_with(|| {
                    let (p, q) = (nodes[a], nodes[b]);
                    nodes.push([0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])]);
                    nodes.len() - 1
                })
            };
            let m01 = mid(t[0], t[1], &mut nodes);
            let m12 = mid(t[1], t[2], &mut nodes);
            let m20 = mid(t[2], t[0], &mut nodes);
            elements.push([t[0], t[1], t[2], m01, m12, m20]);
        }
        let mesh = Mesh { nodes, elements };
        let q = mesh.quality();
        if q.min_angle_deg.is_nan() || q.min_angle_deg < REJECT_ANGLE_DEG {
            return Err(Error::input(
                "outline",
                format!(
                    "mesh quality check failed: smallest element angle {:.2}° < {REJECT_ANGLE_DEG}°",
                    q.min_angle_deg
                ),
            ));
        }
        Ok(mesh)
    }

    /// Corner coordinates of element `e` plus its mid-edge nodes.
    pub fn element_coords(&self, e: usize) -> [[f64; 2]; 6] {
        self.elements[e].map(|i| self.nodes[i])
    }

    /// Minimum angle, aspect and area spread of the elements.
    pub fn quality(&self) -> MeshQuality {
        let mut min_angle = f64::INFINITY;
        let mut max_aspect: f64 = 0.0;
        let mut areas = Vec::with_capacity(self.elements.len());
        for e in &self.elements {
            let [a, b, c] = [e[0], e[1], e[2]].map(|i| self.nodes[i]);
            let l = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).hypot(p[1] - q[1]);
            let (la, lb, lc) = (l(b, c), l(c, a), l(a, b));
            let area = 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]));
            areas.push(area);
            for (opp, s1, s2) in [(la, lb, lc), (lb, lc, la), (lc, la, lb)] {
                let cosv = ((s1 * s1 + s2 * s2 - opp * opp) / (2.0 * s1 * s2)).clamp(-1.0, 1.0);
                min_angle = min_angle.min(cosv.acos().to_degrees());
            }
            // Longest edge over the altitude onto it, scaled to 1 for an equilateral triangle.
            let longest = la.max(lb).max(lc);
            let altitude = 2.0 * area / longest;
            max_aspect = max_aspect.max(longest / altitude * (3f64.sqrt() / 2.0));
            if area <= 0.0 {
                min_angle = 0.0;
            }
        }
        let mean = areas.iter().sum::<f64>() / areas.len().max(1) as f64;
        let min_area = areas.iter().copied().fold(f64::INFINITY, f64::min);
        MeshQuality {
            min_angle_deg: if self.elements.is_empty() {
                0.0
            } else {
                min_angle
            },
            max_aspect,
            min_area_ratio: min_area / mean,
        }
    }

    /// Total area of the elements (m²).
    pub fn area(&self) -> f64 {
        self.elements
            .iter()
            .map(|e| {
                let [a, b, c] = [e[0], e[1], e[2]].map(|i| self.nodes[i]);
                0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]))
            })
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn closed(p: &[[f64; 2]]) -> Vec<[f64; 2]> {
        let mut v = p.to_vec();
        v.push(p[0]);
        v
    }

    #[test]
    fn l_shape_is_meshed_with_quality() {
        let o = Outline::new(&closed(&[
            [0.1, 0.0],
            [0.3, 0.0],
            [0.3, 0.02],
            [0.13, 0.02],
            [0.13, 0.1],
            [0.1, 0.1],
        ]))
        .unwrap();
        let m = Mesh::new(&o, 0.01).unwrap();
        assert!(
            (m.area() - o.area()).abs() < 1e-12,
            "{} vs {}",
            m.area(),
            o.area()
        );
        let q = m.quality();
        assert!(
            q.min_angle_deg >= crate::delaunay::MIN_ANGLE_DEG - 0.5,
            "{q:?}"
        );
        for e in 0..m.elements.len() {
            let x = m.element_coords(e);
            for p in x {
                assert!(p[0] >= 0.1 - 1e-12 && p[0] <= 0.3 + 1e-12);
            }
        }
    }

    /// A 20° corner is meshed; sharper ones are rejected at once, naming the outline.
    #[test]
    fn sharp_corners_are_meshed_or_rejected() {
        for deg in [45.0f64, 30.0, 25.0, 22.0, 20.5, 15.0, 3.0] {
            let t = deg.to_radians();
            let o = Outline::new(&[
                [0.2, 0.0],
                [0.3, 0.0],
                [0.2 + 0.1 * t.cos(), 0.1 * t.sin()],
                [0.2, 0.0],
            ])
            .unwrap();
            match Mesh::new(&o, 0.005) {
                Ok(m) => {
                    assert!(deg >= crate::delaunay::MIN_CORNER_DEG);
                    assert!((m.area() - o.area()).abs() < 1e-12);
                    println!("{deg} ok {}", m.elements.len());
                }
                Err(Error::Input { name, reason }) => {
                    assert!(
                        deg < crate::delaunay::MIN_CORNER_DEG && name == "outline",
                        "{deg}: {reason}"
                    )
                }
                Err(e) => panic!("{e}"),
            }
        }
        let o = Outline::new(&[[0.1, 0.0], [0.3, 0.0], [0.3, 0.1], [0.1, 0.0]]).unwrap();
        assert!(
            matches!(Mesh::new(&o, 1e-7), Err(Error::Input { name, .. }) if name == "mesh_size")
        );
    }

    #[test]
    fn circle_is_meshed() {
        let pts: Vec<[f64; 2]> = (0..=48)
            .map(|i| {
                let t = 2.0 * std::f64::consts::PI * (i % 48) as f64 / 48.0;
                [1.0 + 0.05 * t.cos(), 0.05 * t.sin()]
            })
            .collect();
        let o = Outline::new(&pts).unwrap();
        let m = Mesh::new(&o, 0.02).unwrap();
        assert!((m.area() - o.area()).abs() < 1e-12);
        assert!(m.quality().min_angle_deg > 19.0);
    }
}
