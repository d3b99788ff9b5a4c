//! Closed polygonal cross-sections `(r, z)` and their checks.
//!
//! `r` is the radius from the wheel axis, `z` the axial coordinate, positive towards the
//! field side (away from the flange), zero at the tread datum for a wheel, so that the
//! profile coordinate is `y = z` (see `squeal_core::modal`).

use crate::{Error, Result};

/// A validated simple polygon, counter-clockwise in the `(r, z)` plane, without the
/// repeated closing vertex.
#[derive(Debug, Clone, PartialEq)]
pub struct Outline {
    vertices: Vec<[f64; 2]>,
}

fn cross(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// Do the closed segments `p1 p2` and `q1 q2` touch?
fn segments_touch(p1: [f64; 2], p2: [f64; 2], q1: [f64; 2], q2: [f64; 2]) -> bool {
    let d1 = cross(q1, q2, p1);
    let d2 = cross(q1, q2, p2);
    let d3 = cross(p1, p2, q1);
    let d4 = cross(p1, p2, q2);
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    let on = |a: [f64; 2], b: [f64; 2], p: [f64; 2], d: f64| {
        d == 0.0
            && p[0] >= a[0].min(b[0])
            && p[0] <= a[0].max(b[0])
            && p[1] >= a[1].min(b[1])
            && p[1] <= a[1].max(b[1])
    };
    on(q1, q2, p1, d1) || on(q1, q2, p2, d2) || on(p1, p2, q1, d3) || on(p1, p2, q2, d4)
}

impl Outline {
    /// Check a closed polygon: at least 3 distinct vertices, the last point repeating the
    /// first (an open outline is rejected), finite, `r ≥ 0`, no zero-length edge, no
    /// self-intersection, non-zero area. Orientation is normalised to counter-clockwise.
    pub fn new(points: &[[f64; 2]]) -> Result<Self> {
        let bad = |reason: String| Error::input("outline", reason);
        if points.len() < 4 {
            return Err(bad(format!(
                "needs at least 3 vertices plus the closing point, got {} points",
                points.len()
            )));
        }
        for (i, p) in points.iter().enumerate() {
            if !(p[0].is_finite() && p[1].is_finite()) {
                return Err(bad(format!("point {i} is not finite: {p:?}")));
            }
            if p[0] < 0.0 {
                return Err(bad(format!("point {i} has r = {} < 0", p[0])));
            }
        }
        let (first, last) = (points[0], points[points.len() - 1]);
        let scale = points
            .iter()
            .fold(0.0f64, |s, p| s.max(p[0].abs()).max(p[1].abs()))
            .max(f64::MIN_POSITIVE);
        let tol = 1e-9 * scale;
        if (first[0] - last[0]).hypot(first[1] - last[1]) > tol {
            return Err(bad(format!(
                "is open: the last point {last:?} must repeat the first {first:?}"
            )));
        }
        let mut v: Vec<[f64; 2]> = points[..points.len() - 1].to_vec();
        for i in 0..v.len() {
            let (a, b) = (v[i], v[(i + 1) % v.len()]);
            if (a[0] - b[0]).hypot(a[1] - b[1]) <= tol {
                return Err(bad(format!("edge {i} has zero length")));
            }
        }
        let n = v.len();
        for i in 0..n {
            for j in i + 1..n {
                let adjacent = j == i + 1 || (i == 0 && j == n - 1);
                let (p1, p2) = (v[i], v[(i + 1) % n]);
                let (q1, q2) = (v[j], v[(j + 1) % n]);
                if adjacent {
                    // Adjacent edges share one vertex; they must not fold back onto each other.
                    let shared = if j == i + 1 { p2 } else { p1 };
                    let (a, b) = if j == i + 1 { (p1, q2) } else { (p2, q1) };
                    let c = cross(shared, a, b);
                    let dot = (a[0] - shared[0]) * (b[0] - shared[0])
                        + (a[1] - shared[1]) * (b[1] - shared[1]);
                    if c == 0.0 && dot > 0.0 {
                        return Err(bad(format!("edges {i} and {j} overlap")));
                    }
                } else if segments_touch(p1, p2, q1, q2) {
                    return Err(bad(format!(
                        "is self-intersecting: edges {i} and {j} cross"
                    )));
                }
            }
        }
        let area = signed_area(&v);
        if area.abs() <= 1e-12 * scale * scale {
            return Err(bad("has zero area".into()));
        }
        if area < 0.0 {
            v.reverse();
        }
        Ok(Outline { vertices: v })
    }

    /// Vertices, counter-clockwise, the closing vertex not repeated.
    pub fn vertices(&self) -> &[[f64; 2]] {
        &self.vertices
    }

    /// Enclosed area (m²).
    pub fn area(&self) -> f64 {
        signed_area(&self.vertices)
    }

    /// Is `p` strictly inside (even-odd rule)?
    pub fn contains(&self, p: [f64; 2]) -> bool {
        let v = &self.vertices;
        let mut inside = false;
        let mut j = v.len() - 1;
        for i in 0..v.len() {
            let (a, b) = (v[i], v[j]);
            if (a[1] > p[1]) != (b[1] > p[1]) {
                let r = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
                if p[0] < r {
                    inside = !inside;
                }
            }
            j = i;
        }
        inside
    }

    /// Largest radius of the outline on the axial line `z` (the running surface of a
    /// wheel at profile coordinate `y = z`), or `None` if the line misses the outline.
    pub fn outer_radius_at(&self, z: f64) -> Option<f64> {
        let v = &self.vertices;
        let mut best: Option<f64> = None;
        for i in 0..v.len() {
            let (a, b) = (v[i], v[(i + 1) % v.len()]);
            let (lo, hi) = (a[1].min(b[1]), a[1].max(b[1]));
            if z < lo || z > hi {
                continue;
            }
            let r = if hi - lo > 0.0 {
                a[0] + (z - a[1]) / (b[1] - a[1]) * (b[0] - a[0])
            } else {
                a[0].max(b[0])
            };
            best = Some(best.map_or(r, |s: f64| s.max(r)));
        }
        best
    }

    /// Bounding box `([r_min, z_min], [r_max, z_max])`.
    pub fn bounds(&self) -> ([f64; 2], [f64; 2]) {
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for p in &self.vertices {
            for d in 0..2 {
                lo[d] = lo[d].min(p[d]);
                hi[d] = hi[d].max(p[d]);
            }
        }
        (lo, hi)
    }
}

fn signed_area(v: &[[f64; 2]]) -> f64 {
    let mut s = 0.0;
    for i in 0..v.len() {
        let (a, b) = (v[i], v[(i + 1) % v.len()]);
        s += a[0] * b[1] - b[0] * a[1];
    }
    0.5 * s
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
    fn square_is_accepted_and_oriented() {
        let o = Outline::new(&closed(&[[1.0, 0.0], [1.0, 1.0], [2.0, 1.0], [2.0, 0.0]])).unwrap();
        assert!((o.area() - 1.0).abs() < 1e-12);
        assert!(o.contains([1.5, 0.5]));
        assert!(!o.contains([2.5, 0.5]));
        assert_eq!(o.outer_radius_at(0.5), Some(2.0));
    }

    #[test]
    fn bad_outlines_are_input_errors() {
        let open = [[1.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0]];
        let bowtie = closed(&[[1.0, 0.0], [2.0, 1.0], [2.0, 0.0], [1.0, 1.0]]);
        let negative = closed(&[[-1.0, 0.0], [2.0, 0.0], [2.0, 1.0]]);
        let flat = closed(&[[1.0, 0.0], [2.0, 0.0], [3.0, 0.0]]);
        for p in [&open[..], &bowtie, &negative, &flat] {
            match Outline::new(p) {
                Err(Error::Input { name, .. }) => assert_eq!(name, "outline"),
                other => panic!("expected an input error, got {other:?}"),
            }
        }
    }
}
