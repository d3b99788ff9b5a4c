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
use contact::mechanics::hertz;
use contact::mechanics::strips::{MIN_CURVATURE_SUM, StripLaw, cell_loads, equivalent_lateral_curvature};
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

thread_local! {
    /// Per thread: scratch of the strip scan, the nodes of one wheel, the (node, load)
    /// shares of one region.
    static SCRATCH: RefCell<(GapScratch, Vec<StripNode>, Vec<Node>, Vec<(usize, f64)>)> =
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

impl StripContact {
    /// The region ending at the current node: its patch, forces on the wheelset.
    fn close(
        &self,
        side: Side,
        r: &Region,
        shares: &[(usize, f64)],
        nodes: &[Node],
        slip: &Slip,
        out: &mut WheelsetContact,
    ) -> Result<()> {
        let n = r.load;
        if !(n > 0.0) {
            return Ok(());
        }
        let avg = |x: f64| x / n;
        let long = avg(r.long);
        let lat = equivalent_lateral_curvature(r.depth, r.area).clamp(MIN_CURVATURE_SUM, MAX_CURVATURE_SUM);
        let ellipse = hertz(n, long.max(MIN_CURVATURE_SUM), lat, self.law.e_star)?;
        let creep = r.creep.map(avg);
        let friction = avg(r.friction);
        let [fx, fy, mz] = self.creep.forces(&CreepInput {
            normal_force: n,
            a: ellipse.a,
            b: ellipse.b,
            friction,
            xi: creep[0],
            eta: creep[1],
            phi: creep[2],
        })?;
        let norm = r.normal.iter().map(|x| x * x).sum::<f64>().sqrt();
        let en = r.normal.map(|x| x / norm);
        for &(j, w) in shares {
            let nd = &nodes[j];
            let [ex, ey, enj] = nd.frame;
            let s = w / n;
            let f: [f64; 3] = std::array::from_fn(|i| w * enj[i] + s * (fx * ex[i] + fy * ey[i]));
            let m = cross(nd.rel, f);
            for i in 0..3 {
                out.force[i] += f[i];
                out.moment[i] += m[i];
            }
            out.axle_moment += dot(m, slip.axle);
        }
        for i in 0..3 {
            out.moment[i] += mz * en[i];
        }
        out.axle_moment += mz * dot(en, slip.axle);
        // The contact angle of the mean normal `(0, -sin δ, cos δ)`.
        let delta = (-en[1]).atan2(en[2]);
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
                    wheel_long: 2.0 * long,
                    wheel_lat: avg(r.curv[0]),
                    rail_long: 0.0,
                    rail_lat: avg(r.curv[1]),
                },
            },
            normal_force: n,
            a: ellipse.a,
            b: ellipse.b,
            friction,
            xi: creep[0],
            eta: creep[1],
            phi: creep[2],
            fx,
            fy,
            mz,
            flank_angle: r.flank,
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
        out.patches.clear();
        out.scratch.clear();
        out.force = [0.0; 3];
        out.moment = [0.0; 3];
        out.axle_moment = 0.0;
        let geometry = self.geometry.inner();
        let gpose = Pose {
            lateral: pose.y,
            vertical: pose.z,
            roll: pose.roll,
            yaw: pose.yaw,
        };
        let slip = Slip::new(pose, kin, geometry.wheelset.wheel_radius);
        SCRATCH.with(|s| {
            let (scratch, strips, nodes, shares) = &mut *s.borrow_mut();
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
                    let cell = strips.get(k + 1).filter(|n| n.index == sn.index + 1).map_or(0.0, |n| {
                        h.hypot(n.point.rolling_radius - m.rolling_radius)
                    });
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
                    Some((-m.normal_gap, h.hypot(m.rolling_radius - n.point.rolling_radius)))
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
                let mut region = Region::default();
                shares.clear();
                for j in 0..nodes.len() {
                    let (a, b) = (&nodes[j], nodes.get(j + 1));
                    let loaded = b.filter(|b| b.index == a.index + 1 && a.cell > 0.0).map(|b| {
                        cell_loads(a.cell, a.depth, b.depth, a.stiffness, b.stiffness)
                    });
                    match loaded {
                        Some((w, area)) if w[0] + w[1] > 0.0 => {
                            region.add(a, w[0]);
                            region.add(&nodes[j + 1], w[1]);
                            region.area += area;
                            region.depth = region.depth.max(a.depth).max(nodes[j + 1].depth);
                            shares.push((j, w[0]));
                            shares.push((j + 1, w[1]));
                        }
                        _ => {
                            self.close(side, &region, shares, nodes, &slip, out)?;
                            region = Region::default();
                            shares.clear();
                        }
                    }
                }
                self.close(side, &region, shares, nodes, &slip, out)?;
                out.patches[first..].reverse();
            }
            Ok(())
        })
    }
}
