//! Quality triangulation of a polygon: Bowyer–Watson insertion with Ruppert's refinement
//! (J. Ruppert, "A Delaunay refinement algorithm for quality 2-dimensional mesh
//! generation", J. Algorithms 18, 1995; J. R. Shewchuk, "Delaunay refinement algorithms
//! for triangular mesh generation", Comput. Geom. 22, 2002).
//!
//! Boundary segments are split until no vertex encroaches on them (then each is a Delaunay
//! edge); triangles with a minimum angle below [`MIN_ANGLE_DEG`] or a circumradius above the
//! size limit get their circumcentre inserted. Outline corners below [`MIN_CORNER_DEG`]
//! are rejected (the refinement would not end there), and a vertex budget turns any other
//! runaway into an input error.

use crate::outline::Outline;
use crate::{Error, Result};
use std::collections::HashMap;

/// Ruppert's guaranteed bound is 20.7°; 20° leaves a margin for rounding.
pub const MIN_ANGLE_DEG: f64 = 20.0;

/// Smallest interior corner of an outline the mesher accepts.
pub const MIN_CORNER_DEG: f64 = 20.0;

#[derive(Clone, Copy)]
struct Tri {
    v: [usize; 3],
    c: [f64; 2],
    r2: f64,
    alive: bool,
}

struct Triangulation {
    pts: Vec<[f64; 2]>,
    tris: Vec<Tri>,
}

fn circumcircle(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> ([f64; 2], f64) {
    let (bx, by) = (b[0] - a[0], b[1] - a[1]);
    let (cx, cy) = (c[0] - a[0], c[1] - a[1]);
    let d = 2.0 * (bx * cy - by * cx);
    let (b2, c2) = (bx * bx + by * by, cx * cx + cy * cy);
    let ux = (cy * b2 - by * c2) / d;
    let uy = (bx * c2 - cx * b2) / d;
    ([a[0] + ux, a[1] + uy], ux * ux + uy * uy)
}

fn orient(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

impl Triangulation {
    fn new(lo: [f64; 2], hi: [f64; 2]) -> Self {
        let span = (hi[0] - lo[0]).max(hi[1] - lo[1]);
        let c = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])];
        let s = 20.0 * span;
        let pts = vec![[c[0] - s, c[1] - s], [c[0] + s, c[1] - s], [c[0], c[1] + s]];
        let mut t = Triangulation {
            pts,
            tris: Vec::new(),
        };
        t.push([0, 1, 2]);
        t
    }

    fn push(&mut self, v: [usize; 3]) {
        let (c, r2) = circumcircle(self.pts[v[0]], self.pts[v[1]], self.pts[v[2]]);
        self.tris.push(Tri {
            v,
            c,
            r2,
            alive: true,
        });
    }

    fn inside_circle(&self, t: &Tri, p: [f64; 2]) -> bool {
        let d2 = (p[0] - t.c[0]).powi(2) + (p[1] - t.c[1]).powi(2);
        d2 < t.r2 * (1.0 - 1e-12)
    }

    /// Insert `p` (Bowyer–Watson); the cavity is grown from the triangle holding `p`
    /// through shared edges, so that it stays connected under rounding.
    fn insert(&mut self, p: [f64; 2]) -> usize {
        let id = self.pts.len();
        self.pts.push(p);
        let cand: Vec<usize> = (0..self.tris.len())
            .filter(|&i| self.tris[i].alive && self.inside_circle(&self.tris[i], p))
            .collect();
        let holds = |t: &Tri| {
            let [a, b, c] = t.v.map(|i| self.pts[i]);
            let tol = -1e-12 * (orient(a, b, c)).abs();
            orient(a, b, p) >= tol && orient(b, c, p) >= tol && orient(c, a, p) >= tol
        };
        let seed = cand
            .iter()
            .copied()
            .find(|&i| holds(&self.tris[i]))
            .or_else(|| cand.first().copied());
        let mut in_cavity = vec![false; cand.len()];
        let mut stack: Vec<usize> = Vec::new();
        if let Some(s) = seed {
            let k = cand.iter().position(|&i| i == s).unwrap_or(0);
            in_cavity[k] = true;
            stack.push(k);
        }
        let shares_edge =
            |a: &[usize; 3], b: &[usize; 3]| a.iter().filter(|x| b.contains(x)).count() == 2;
        while let Some(k) = stack.pop() {
            for j in 0..cand.len() {
                if !in_cavity[j] && shares_edge(&self.tris[cand[k]].v, &self.tris[cand[j]].v) {
                    in_cavity[j] = true;
                    stack.push(j);
                }
            }
        }
        let mut edges: Vec<(usize, usize)> = Vec::new();
        for (k, &i) in cand.iter().enumerate() {
            if !in_cavity[k] {
                continue;
            }
            self.tris[i].alive = false;
            let v = self.tris[i].v;
            for e in [(v[0], v[1]), (v[1], v[2]), (v[2], v[0])] {
                if let Some(pos) = edges.iter().position(|&(a, b)| a == e.1 && b == e.0) {
                    edges.swap_remove(pos);
                } else {
                    edges.push(e);
                }
            }
        }
        for (a, b) in edges {
            self.push([a, b, id]);
        }
        id
    }

    /// Drop dead triangles (invalidates triangle indices, so only between passes).
    fn compact(&mut self) {
        self.tris.retain(|t| t.alive);
    }
}

/// Vertices and counter-clockwise triangles (vertex indices).
pub type Triangles = (Vec<[f64; 2]>, Vec<[usize; 3]>);

/// Triangulate `outline` with edges no longer than about `h`; returns the vertices and
/// counter-clockwise triangles.
pub fn triangulate(outline: &Outline, h: f64) -> Result<Triangles> {
    let verts = outline.vertices();
    let (lo, hi) = outline.bounds();
    let mut tr = Triangulation::new(lo, hi);
    // Boundary: the outline's edges split into equal pieces no longer than h.
    // Ruppert's refinement is only guaranteed to end for corners of 60° or more; in
    // practice it copes down to ~20° here, below which it refines without end.
    let nv = verts.len();
    for i in 0..nv {
        let (p, c, n) = (verts[(i + nv - 1) % nv], verts[i], verts[(i + 1) % nv]);
        let (u, v) = ([n[0] - c[0], n[1] - c[1]], [p[0] - c[0], p[1] - c[1]]);
        let mut interior = (u[0] * v[1] - u[1] * v[0]).atan2(u[0] * v[0] + u[1] * v[1]);
        if interior < 0.0 {
            interior += 2.0 * std::f64::consts::PI;
        }
        if interior.to_degrees() < MIN_CORNER_DEG {
            return Err(Error::input(
                "outline",
                format!(
                    "corner {i} at {c:?} has an interior angle of {:.1}°, below the mesher's \
                     {MIN_CORNER_DEG}°: round or chamfer it",
                    interior.to_degrees()
                ),
            ));
        }
    }
    let area = outline.area();
    let perimeter: f64 = (0..verts.len())
        .map(|i| {
            let (a, b) = (verts[i], verts[(i + 1) % verts.len()]);
            (b[0] - a[0]).hypot(b[1] - a[1])
        })
        .sum();
    let estimate = area / (0.3 * h * h) + perimeter / h;
    if estimate > 400_000.0 {
        return Err(Error::input(
            "mesh_size",
            format!("{h} m would need about {estimate:.0} vertices: too small for this outline"),
        ));
    }
    let mut segs: Vec<(usize, usize)> = Vec::new();
    let mut ring: Vec<usize> = Vec::new();
    for i in 0..verts.len() {
        let (a, b) = (verts[i], verts[(i + 1) % verts.len()]);
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        let k = (len / h).ceil().max(1.0) as usize;
        for j in 0..k {
            let t = j as f64 / k as f64;
            ring.push(tr.insert([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]));
        }
    }
    for i in 0..ring.len() {
        segs.push((ring[i], ring[(i + 1) % ring.len()]));
    }
    let expected = (area / (0.3 * h * h)) as usize + ring.len();
    let budget = 4 * expected + 5_000;
    let sin_min = MIN_ANGLE_DEG.to_radians().sin();
    let r_max = 0.62 * h;
    loop {
        if tr.pts.len() > budget {
            return Err(Error::input(
                "outline",
                format!(
                    "mesh refinement exceeded {budget} vertices: the outline has a corner \
                     too sharp for a quality mesh, or mesh_size is too small"
                ),
            ));
        }
        // 1. Recover and protect the boundary: split missing or encroached segments.
        let mut split_any = true;
        while split_any {
            split_any = false;
            // A present segment is encroached iff a vertex opposite it lies in its
            // diametral circle (the triangulation being Delaunay).
            let edges = edge_map(&tr);
            let mut k = 0;
            let n_before = segs.len();
            while k < n_before {
                let (a, b) = segs[k];
                let bad = match edges.get(&key(a, b)) {
                    None => true,
                    Some(opp) => opp
                        .iter()
                        .any(|&o| o != usize::MAX && in_diametral(&tr.pts, (a, b), tr.pts[o])),
                };
                if bad {
                    let m = midpoint(tr.pts[a], tr.pts[b]);
                    let id = tr.insert(m);
                    segs[k] = (a, id);
                    segs.push((id, b));
                    split_any = true;
                }
                k += 1;
            }
            if tr.pts.len() > budget {
                break;
            }
        }
        // 2. Refine bad interior triangles.
        tr.compact();
        let bad: Vec<usize> = (0..tr.tris.len())
            .filter(|&i| {
                let t = &tr.tris[i];
                t.alive
                    && t.v.iter().all(|&v| v > 2)
                    && outline.contains(centroid(&tr, t))
                    && (t.r2.sqrt() > r_max || min_sine(&tr, t) < sin_min)
            })
            .collect();
        if bad.is_empty() {
            break;
        }
        let mut inserted = 0usize;
        for i in bad {
            if !tr.tris[i].alive {
                continue;
            }
            let c = tr.tris[i].c;
            let hit: Vec<usize> = (0..segs.len())
                .filter(|&k| in_diametral(&tr.pts, segs[k], c))
                .collect();
            if !hit.is_empty() {
                for k in hit {
                    let (a, b) = segs[k];
                    let id = tr.insert(midpoint(tr.pts[a], tr.pts[b]));
                    segs[k] = (a, id);
                    segs.push((id, b));
                }
                inserted += 1;
            } else if outline.contains(c) {
                tr.insert(c);
                inserted += 1;
            }
        }
        if inserted == 0 {
            break;
        }
    }
    // Keep the interior triangles, renumber the vertices they use.
    let mut map = vec![usize::MAX; tr.pts.len()];
    let mut pts = Vec::new();
    let mut tris = Vec::new();
    for t in tr.tris.iter().filter(|t| t.alive) {
        if t.v.iter().any(|&v| v < 3) || !outline.contains(centroid(&tr, t)) {
            continue;
        }
        let v = t.v.map(|i| {
            if map[i] == usize::MAX {
                map[i] = pts.len();
                pts.push(tr.pts[i]);
            }
            map[i]
        });
        tris.push(v);
    }
    Ok((pts, tris))
}

fn key(a: usize, b: usize) -> (usize, usize) {
    (a.min(b), a.max(b))
}

/// Every edge of the triangulation with the vertices opposite it (one or two).
fn edge_map(tr: &Triangulation) -> HashMap<(usize, usize), [usize; 2]> {
    let mut m: HashMap<(usize, usize), [usize; 2]> = HashMap::new();
    for t in tr.tris.iter().filter(|t| t.alive) {
        let v = t.v;
        for (e, o) in [
            ((v[0], v[1]), v[2]),
            ((v[1], v[2]), v[0]),
            ((v[2], v[0]), v[1]),
        ] {
            m.entry(key(e.0, e.1))
                .and_modify(|x| x[1] = o)
                .or_insert([o, usize::MAX]);
        }
    }
    m
}

fn midpoint(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])]
}

fn in_diametral(pts: &[[f64; 2]], (a, b): (usize, usize), p: [f64; 2]) -> bool {
    let (pa, pb) = (pts[a], pts[b]);
    let dot = (pa[0] - p[0]) * (pb[0] - p[0]) + (pa[1] - p[1]) * (pb[1] - p[1]);
    let len2 = (pa[0] - pb[0]).powi(2) + (pa[1] - pb[1]).powi(2);
    dot < -1e-10 * len2
}

fn centroid(tr: &Triangulation, t: &Tri) -> [f64; 2] {
    let [a, b, c] = t.v.map(|i| tr.pts[i]);
    [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0]
}

/// Sine of the smallest angle: shortest edge / (2 R) by the law of sines.
fn min_sine(tr: &Triangulation, t: &Tri) -> f64 {
    let [a, b, c] = t.v.map(|i| tr.pts[i]);
    let l = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).hypot(p[1] - q[1]);
    let shortest = l(a, b).min(l(b, c)).min(l(c, a));
    shortest / (2.0 * t.r2.sqrt())
}
