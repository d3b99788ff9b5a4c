//! Strip-wise wheel/rail contact, the default with real profiles: forces continuous in
//! the wheelset pose, whatever the shape of the gap (issue 17).
//!
//! Each wheel's lateral direction is cut into strips fixed in the wheel profile
//! (`contact::geometry::strips`, 0.25 mm); each overlapping strip carries the
//! Hertz-calibrated line load of `contact::mechanics::strips` along its own normal. A
//! *patch* is a connected region of loaded strips; its creep forces come from the creep
//! law (SHE by default) on the Hertz ellipse equivalent to the region (its load, the
//! load-weighted rolling curvature, and the lateral curvature `(16/9) d³/(∫d)²` that is
//! exact for a parabolic gap), with the region's load-weighted creepages and friction.
//! The creep force is shared out over the strips in proportion to their load and acts in
//! each strip's own tangent plane; the spin moment acts about the region's mean normal.
//! A region with two lobes blends "one patch" and "each lobe its own patch" by the depth
//! of the saddle between them (`StripContact::tangential`), so regions split and merge
//! without a jump in the creep forces.
//!
//! Why: the multi-Hertzian law ([`crate::laws::MultiHertz`] on [`crate::profile_geometry`])
//! places one Hertz zone at each gap minimum with the minimum's own normal and curvature.
//! Where the S1002 throat is nearly conformal with the 60E1 gauge corner the minimum runs
//! along a flat valley of the gap (mm per µm of shift) and the zone's force jumps; minima
//! born inside an overlap appear late. Those jumps stalled 15 of 504 envelope points
//! (docs/curving.md). Strips track no feature of the gap, so nothing jumps; for a parabolic
//! gap they give Hertz's force exactly.

use crate::profile_geometry::ProfileGeometry;
use crate::track::Track;
use crate::wheelrail::{
    CreepInput, CreepLaw, Curvatures, GeometryPoint, Kinematics, Patch, Slip, WheelRailContact,
    WheelsetContact, WheelsetPose, cross, dot,
};
use contact::Result;
use contact::geometry::strips::StripNode;
use contact::geometry::{GapScratch, Pose, Side};
use contact::mechanics::strips::{
    MIN_CURVATURE_SUM, StripLaw, cell_loads, equivalent_lateral_curvature,
};
use std::cell::RefCell;
use std::sync::Arc;

/// Largest lateral curvature sum of an equivalent ellipse (1/m): a region just born
/// (one strip barely overlapping) has `d³/(∫d)²` without bound; its load is then ~0.
const MAX_CURVATURE_SUM: f64 = 1e5;

/// Strip-wise contact of one wheelset on its rails.
#[derive(Clone)]
pub struct StripContact {
    pub geometry: Arc<ProfileGeometry>,
    pub law: StripLaw,
    pub creep: Arc<dyn CreepLaw>,
}

/// Per node of a run: what the loads and forces need.
#[derive(Debug, Clone, Copy, Default)]
struct Node {
    index: usize,
    /// Penetration along the node's normal (m; negative: open).
    depth: f64,
    stiffness: f64,
    /// Lateral surface length to the next node (m).
    cell: f64,
    /// Rolling-direction curvature sum `A` (1/m).
    long: f64,
    point: GeometryPoint,
    rel: [f64; 3],
    creep: [f64; 3],
    frame: [[f64; 3]; 3],
    friction: f64,
}

/// Scan scratch, the nodes of one wheel, the loaded cells of one region.
type Scratch = (GapScratch, Vec<StripNode>, Vec<Node>, Vec<Cell>);

thread_local! {
    /// Per thread: scratch of the strip scan, the nodes of one wheel, the loaded cells of
    /// one region.
    static SCRATCH: RefCell<Scratch> =
        RefCell::new(Default::default());
}

/// Running sums of one region (load-weighted).
#[derive(Default)]
struct Region {
    load: f64,
    area: f64,
    depth: f64,
    long: f64,
    normal: [f64; 3],
    position: [f64; 3],
    creep: [f64; 3],
    friction: f64,
    radius: f64,
    /// Signed angle of the steepest loaded node.
    flank: f64,
    wheel_y: f64,
    rail_y: f64,
    curv: [f64; 2],
    /// Rigid-overlap width, half-length and area (see `Patch::overlap`).
    overlap: [f64; 3],
}

impl Region {
    fn add(&mut self, n: &Node, w: f64) {
        self.load += w;
        if w > 0.0 && n.point.contact_angle.abs() > self.flank.abs() {
            self.flank = n.point.contact_angle;
        }
        self.long += w * n.long;
        self.friction += w * n.friction;
        self.radius += w * n.point.rolling_radius;
        self.wheel_y += w * n.point.wheel_y;
        self.rail_y += w * n.point.rail_y;
        self.curv[0] += w * n.point.curvatures.wheel_lat;
        self.curv[1] += w * n.point.curvatures.rail_lat;
        for i in 0..3 {
            self.normal[i] += w * n.frame[2][i];
            self.position[i] += w * n.point.position[i];
            self.creep[i] += w * n.creep[i];
        }
    }
}

/// One loaded cell of a region: its first node and the load shares of its two nodes.
#[derive(Debug, Clone, Copy)]
struct Cell {
    node: usize,
    load: [f64; 2],
    /// `∫ d⁺` over the cell (m²).
    area: f64,
}

/// Load-weighted sums of the nodes of `cells`.
fn sums(cells: &[Cell], nodes: &[Node]) -> Region {
    let mut r = Region::default();
    for c in cells {
        let (a, b) = (&nodes[c.node], &nodes[c.node + 1]);
        r.add(a, c.load[0]);
        r.add(b, c.load[1]);
        r.area += c.area;
        r.depth = r.depth.max(a.depth).max(b.depth);
        // The overlap: the clipped part of the cell, `2√(d⁺/A)` across it (Simpson).
        let (u0, u1) = match (a.depth > 0.0, b.depth > 0.0) {
            (true, true) => (0.0, 1.0),
            (true, false) => (0.0, a.depth / (a.depth - b.depth)),
            (false, true) => (a.depth / (a.depth - b.depth), 1.0),
            (false, false) => (0.0, 0.0),
        };
        let chord = |u: f64| {
            let d = (a.depth + u * (b.depth - a.depth)).max(0.0);
            let long = (a.long + u * (b.long - a.long)).max(MIN_CURVATURE_SUM);
            2.0 * (d / long).sqrt()
        };
        let w = a.cell * (u1 - u0);
        r.overlap[0] += w;
        r.overlap[1] = r.overlap[1].max(chord(u0)).max(chord(u1));
        r.overlap[2] += w / 6.0 * (chord(u0) + 4.0 * chord(0.5 * (u0 + u1)) + chord(u1));
    }
    r
}

/// The shallowest interior local minimum of the penetration of `cells`' nodes: the
/// boundary `k` (cells `..k` and `k..`) and the blend weight of the merged region,
/// `d_saddle / min(deepest left, deepest right)` (clamped to `[0, 1]`).
fn saddle(cells: &[Cell], nodes: &[Node]) -> Option<(usize, f64)> {
    let d = |k: usize| nodes[cells[0].node + k].depth;
    let m = cells.len();
    let k = (1..m)
        .filter(|&k| d(k) < d(k - 1) && d(k) <= d(k + 1))
        .min_by(|&a, &b| d(a).total_cmp(&d(b)))?;
    let peak = |r: std::ops::Range<usize>| r.map(d).fold(f64::NEG_INFINITY, f64::max);
    let lowest = peak(0..k).min(peak(k + 1..m + 1));
    Some((k, (d(k).max(0.0) / lowest).clamp(0.0, 1.0)))
}

impl StripContact {
    /// Creep forces `[Fx, Fy, Mz]` of the region summed in `r`, on its equivalent ellipse.
    fn creep_of(&self, r: &Region) -> Result<([f64; 3], f64, f64)> {
        let n = r.load;
        let long = r.long / n;
        let lat = equivalent_lateral_curvature(r.depth, r.area)
            .clamp(MIN_CURVATURE_SUM, MAX_CURVATURE_SUM);
        let (a, b) = self.law.ellipse(n, long.max(MIN_CURVATURE_SUM), lat);
        let creep = r.creep.map(|x| x / n);
        let f = self.creep.forces(&CreepInput {
            normal_force: n,
            a,
            b,
            friction: r.friction / n,
            xi: creep[0],
            eta: creep[1],
            phi: creep[2],
        })?;
        Ok((f, a, b))
    }

    /// Tangential forces of `cells` with `weight`, added to `out` and `total`. A region
    /// with two lobes (a local minimum of the penetration between two peaks) is the blend
    /// `w · (one patch) + (1 − w) · (each lobe its own patch)`, `w` the saddle's depth over
    /// the shallower peak: the lobes split off continuously as the saddle opens (`w → 0`)
    /// and a lobe born inside a region (`w = 1` at birth) changes nothing; recursively
    /// for more lobes.
    #[allow(clippy::too_many_arguments)]
    fn tangential(
        &self,
        cells: &[Cell],
        nodes: &[Node],
        slip: &Slip,
        weight: f64,
        total: &mut [f64; 3],
        out: &mut WheelsetContact,
    ) -> Result<()> {
        let r = sums(cells, nodes);
        if r.load.is_nan() || r.load <= 0.0 {
            return Ok(());
        }
        let split = saddle(cells, nodes);
        let w = split.map_or(1.0, |(_, w)| w);
        if w > 0.0 {
            let ([fx, fy, mz], _, _) = self.creep_of(&r)?;
            let s = weight * w / r.load;
            for c in cells {
                for (k, load) in c.load.iter().enumerate() {
                    let nd = &nodes[c.node + k];
                    let [ex, ey, _] = nd.frame;
                    let f: [f64; 3] = std::array::from_fn(|i| s * load * (fx * ex[i] + fy * ey[i]));
                    let m = cross(nd.rel, f);
                    for i in 0..3 {
                        out.force[i] += f[i];
                        out.moment[i] += m[i];
                    }
                    out.axle_moment += dot(m, slip.axle);
                }
            }
            let norm = r.normal.iter().map(|x| x * x).sum::<f64>().sqrt();
            let en = r.normal.map(|x| x / norm);
            for i in 0..3 {
                out.moment[i] += weight * w * mz * en[i];
            }
            out.axle_moment += weight * w * mz * dot(en, slip.axle);
            for (t, f) in total.iter_mut().zip([fx, fy, mz]) {
                *t += weight * w * f;
            }
        }
        if let Some((k, w)) = split.filter(|&(_, w)| w < 1.0) {
            let rest = weight * (1.0 - w);
            self.tangential(&cells[..k], nodes, slip, rest, total, out)?;
            self.tangential(&cells[k..], nodes, slip, rest, total, out)?;
        }
        Ok(())
    }

    /// The region of `cells`: its patch, its forces on the wheelset.
    fn close(
        &self,
        side: Side,
        cells: &[Cell],
        nodes: &[Node],
        slip: &Slip,
        out: &mut WheelsetContact,
    ) -> Result<()> {
        let r = sums(cells, nodes);
        let n = r.load;
        if n.is_nan() || n <= 0.0 {
            return Ok(());
        }
        // Normal loads, each strip along its own normal.
        for c in cells {
            for (k, load) in c.load.iter().enumerate() {
                let nd = &nodes[c.node + k];
                let f = nd.frame[2].map(|x| load * x);
                let m = cross(nd.rel, f);
                for i in 0..3 {
                    out.force[i] += f[i];
                    out.moment[i] += m[i];
                }
                out.axle_moment += dot(m, slip.axle);
            }
        }
        let mut total = [0.0; 3];
        self.tangential(cells, nodes, slip, 1.0, &mut total, out)?;
        let [fx, fy, mz] = total;
        let (_, a, b) = self.creep_of(&r)?;
        let avg = |x: f64| x / n;
        let norm = r.normal.iter().map(|x| x * x).sum::<f64>().sqrt();
        // The contact angle of the mean normal `(0, -sin δ, cos δ)`.
        let delta = (-r.normal[1] / norm).atan2(r.normal[2] / norm);
        let creep = r.creep.map(avg);
        out.patches.push(Patch {
            point: GeometryPoint {
                side: side.index(),
                gap: -r.depth,
                contact_angle: delta,
                rolling_radius: avg(r.radius),
                position: r.position.map(avg),
                wheel_y: avg(r.wheel_y),
                rail_y: avg(r.rail_y),
                curvatures: Curvatures {
                    wheel_long: 2.0 * avg(r.long),
                    wheel_lat: avg(r.curv[0]),
                    rail_long: 0.0,
                    rail_lat: avg(r.curv[1]),
                },
            },
            normal_force: n,
            a,
            b,
            friction: avg(r.friction),
            xi: creep[0],
            eta: creep[1],
            phi: creep[2],
            fx,
            fy,
            mz,
            flank_angle: r.flank,
            overlap: r.overlap,
        });
        Ok(())
    }
}

impl WheelRailContact for StripContact {
    fn flange(&self) -> Option<contact::geometry::FlangeFlank> {
        use crate::wheelrail::ContactGeometry;
        self.geometry.flange()
    }

    fn evaluate(
        &self,
        pose: &WheelsetPose,
        kin: &Kinematics,
        track: &Track,
        out: &mut WheelsetContact,
    ) -> Result<()> {
        out.reset();
        let geometry = self.geometry.inner();
        let gpose = Pose {
            lateral: pose.y,
            vertical: pose.z,
            roll: pose.roll,
            yaw: pose.yaw,
        };
        let slip = Slip::new(pose, kin, geometry.wheelset.wheel_radius);
        SCRATCH.with(|s| {
            let (scratch, strips, nodes, cells) = &mut *s.borrow_mut();
            for side in Side::BOTH {
                geometry.strips(&gpose, side, scratch, strips)?;
                let h = geometry.strip_step(side);
                nodes.clear();
                for (k, sn) in strips.iter().enumerate() {
                    let m = &sn.point;
                    let delta = side.sign() * m.contact_angle;
                    let curvatures = Curvatures {
                        wheel_long: m.contact_angle.cos() / m.rolling_radius,
                        wheel_lat: m.wheel_curvature,
                        rail_long: 0.0,
                        rail_lat: m.rail_curvature,
                    };
                    let long = 0.5 * curvatures.wheel_long;
                    let (rel, creep, frame) = slip.at(m.wheel_point, delta);
                    // Chord on the wheel profile to the next node (the radius is r0 + z).
                    let cell = strips
                        .get(k + 1)
                        .filter(|n| n.index == sn.index + 1)
                        .map_or(0.0, |n| h.hypot(n.point.rolling_radius - m.rolling_radius));
                    nodes.push(Node {
                        index: sn.index,
                        depth: -m.normal_gap,
                        stiffness: 0.0,
                        cell,
                        long,
                        point: GeometryPoint {
                            side: side.index(),
                            gap: m.normal_gap,
                            contact_angle: delta,
                            rolling_radius: m.rolling_radius,
                            position: m.wheel_point,
                            wheel_y: m.wheel_y,
                            rail_y: m.rail_y,
                            curvatures,
                        },
                        rel,
                        creep,
                        frame,
                        friction: track.friction_at(side.index(), delta),
                    });
                }
                // Stiffness from the lateral curvature of the penetration itself (second
                // difference over the node's neighbours): the rail profile's own curvature
                // jumps at its arc junctions, which the rail point under a node crosses as
                // the pose changes; the gap is C¹ there, so its difference quotient is
                // continuous. A run's end nodes take their outer neighbour from the geometry.
                // (Depth, chord) of the neighbour at `dy`, from the geometry.
                let outer = |n: &Node, dy: f64| {
                    let m = geometry.gap_at(&gpose, side, n.point.wheel_y + dy)?;
                    Some((
                        -m.normal_gap,
                        h.hypot(m.rolling_radius - n.point.rolling_radius),
                    ))
                };
                for j in 0..nodes.len() {
                    let n = nodes[j];
                    let prev = (j > 0 && nodes[j - 1].index + 1 == n.index)
                        .then(|| (nodes[j - 1].depth, nodes[j - 1].cell))
                        .or_else(|| outer(&n, -h));
                    let next = (n.cell > 0.0)
                        .then(|| (nodes[j + 1].depth, n.cell))
                        .or_else(|| outer(&n, h));
                    let lat = match (prev, next) {
                        (Some((dp, lp)), Some((dn, ln))) => {
                            -((dn - n.depth) / ln - (n.depth - dp) / lp) / (ln + lp)
                        }
                        _ => MIN_CURVATURE_SUM,
                    };
                    nodes[j].stiffness = self.law.stiffness(n.long, lat);
                }
                // Regions: maximal chains of loaded cells. Patches of a wheel are listed
                // tread first (decreasing wheel y), as the geometry's contact order.
                let first = out.patches.len();
                cells.clear();
                for j in 0..nodes.len() {
                    let (a, b) = (&nodes[j], nodes.get(j + 1));
                    let loaded = b
                        .filter(|b| b.index == a.index + 1 && a.cell > 0.0)
                        .map(|b| cell_loads(a.cell, a.depth, b.depth, a.stiffness, b.stiffness));
                    match loaded {
                        Some((load, area)) if load[0] + load[1] > 0.0 => {
                            cells.push(Cell {
                                node: j,
                                load,
                                area,
                            });
                        }
                        _ => {
                            self.close(side, cells, nodes, &slip, out)?;
                            cells.clear();
                        }
                    }
                }
                self.close(side, cells, nodes, &slip, out)?;
                out.patches[first..].reverse();
            }
            Ok(())
        })
    }
}
