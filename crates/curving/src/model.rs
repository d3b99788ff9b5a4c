//! Equilibrium equations of the train in the curve-following frame.
//!
//! Unknowns: per body the displacements listed in its `dofs` (see [`crate::pose`]) and per
//! wheelset the spin excess `β` (`ω = (1 + β) V / r0`). Equations: per body the resultant
//! force and moment about its centre of gravity, in its nominal local track frame, of
//! * gravity and the centrifugal pseudo-force `m Ω²ρ` of steady rotation at `Ω = κV` about
//!   the curve's vertical axis, and for wheelsets the gyroscopic pseudo-moment `-Ω × I_yy ω â`;
//! * the suspension elements (linear springs in the track axes of the element's nominal arc
//!   position, bump stops, rotational springs on the relative rotation);
//! * the wheel/rail contact;
//!
//! and per wheelset the moment about the axle (contact + applied torque). A body without
//! the `x` unknown is towed: its longitudinal balance is the traction reaction.
//!
//! The Jacobian is assembled term by term by forward differences over the (at most two)
//! bodies each term couples, so its cost is linear in the size of the train.

use crate::pose::{Curve, Pose, State, pose};
use crate::track::Track;
use crate::vehicle::{Body, Dof, Element, Vehicle};
use crate::wheelrail::{Kinematics, WheelRailContact, WheelsetContact, WheelsetPose};
use contact::Result;
use contact::frames::GRAVITY;
use faer::Mat;
use nalgebra::Vector3;
use std::sync::Arc;

/// Component of the generalised force equation of each [`Dof`].
pub fn component(d: Dof) -> usize {
    match d {
        Dof::X => 0,
        Dof::Y => 1,
        Dof::Z => 2,
        Dof::Roll => 3,
        Dof::Pitch => 4,
        Dof::Yaw => 5,
        Dof::Spin => 6,
    }
}

/// Forward-difference steps per component (m, rad, -).
const STEP: [f64; 7] = [1e-8, 1e-8, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9];

#[derive(Debug, Clone, Copy)]
enum Term {
    Inertial(usize),
    Element(usize),
    Contact(usize),
}

/// Half-width of the rounding of bump-stop contact (m).
pub const BUMP_ROUNDING: f64 = 0.5e-3;

/// `max(x, 0)` rounded to C¹ over `|x| < BUMP_ROUNDING` (quadratic blend): a sharp kink
/// at the contact of a bump stop makes Newton's method cycle across it. The force differs
/// from the piecewise-linear law by at most `k · BUMP_ROUNDING / 4` (0.125 mm of deflection).
pub fn rounded_ramp(x: f64) -> f64 {
    let w = BUMP_ROUNDING;
    if x <= -w {
        0.0
    } else if x >= w {
        x
    } else {
        (x + w) * (x + w) / (4.0 * w)
    }
}

/// Reusable buffers of one solve.
#[derive(Default)]
pub struct Scratch {
    pub states: Vec<State>,
    pub poses: Vec<Pose>,
    pub contact: WheelsetContact,
    /// Per wheelset, at the last [`Model::residual`]: the contact term's generalised force
    /// on its wheelset (the base of the Jacobian's differences and of the secant updates).
    pub contact_terms: Vec<ContactTerm>,
    /// Per wheelset, `∂(contact term)/∂(state)` (row: equation component, column: state
    /// component), kept between Newton iterations by [`crate::secant`].
    pub blocks: Vec<Block>,
}

/// The contact term of one wheelset at one state.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ContactTerm {
    /// Generalised force, [`component`] order.
    pub force: [f64; 7],
    /// Resultant in the wheelset's local track frame: force, moment, axle moment.
    pub raw: [f64; 7],
}

/// Derivatives of a 7-component term by a 7-component state.
pub type Block = [[f64; 7]; 7];

/// The assembled equations of a vehicle on a track.
pub struct Model<'a> {
    pub vehicle: &'a Vehicle,
    pub track: &'a Track,
    /// Per wheelset (in order), its contact model.
    pub contacts: Vec<Arc<dyn WheelRailContact>>,
    /// Per body, the unknown index of each component.
    pub index: Vec<[Option<usize>; 7]>,
    /// Per unknown, `(body, dof)`.
    pub unknowns: Vec<(usize, Dof)>,
    /// Reference wheel load used to scale the equations (N).
    pub wheel_load: f64,
    terms: Vec<Term>,
    /// Per element, the attachment point in the body axes of `a` and `b` (m).
    attach: Vec<[Vector3<f64>; 2]>,
}

type Contribution = [(usize, [f64; 7]); 2];

/// State of one suspension element at the current poses.
struct ElementState {
    /// Attachment points on bodies A and B (level frame).
    xa: Vector3<f64>,
    xb: Vector3<f64>,
    /// Element axes in the level frame.
    frame: nalgebra::Matrix3<f64>,
    /// Deflection of B relative to A (element axes).
    deflection: Vector3<f64>,
    /// Spring force on A (element axes; B gets the opposite), bump stops included.
    force: Vector3<f64>,
}

impl<'a> Model<'a> {
    pub fn new(
        vehicle: &'a Vehicle,
        track: &'a Track,
        contacts: Vec<Arc<dyn WheelRailContact>>,
    ) -> Model<'a> {
        let mut index = vec![[None; 7]; vehicle.bodies.len()];
        let mut unknowns = Vec::new();
        for (b, body) in vehicle.bodies.iter().enumerate() {
            for &d in &body.dofs {
                index[b][component(d)] = Some(unknowns.len());
                unknowns.push((b, d));
            }
        }
        let mut terms: Vec<Term> = (0..vehicle.bodies.len()).map(Term::Inertial).collect();
        terms.extend((0..vehicle.elements.len()).map(Term::Element));
        terms.extend((vehicle.first_wheelset..vehicle.bodies.len()).map(Term::Contact));
        let wheel_load = vehicle.mass() * GRAVITY / (2.0 * vehicle.wheelset_count() as f64);
        let attach = vehicle
            .elements
            .iter()
            .map(|e| {
                let at = Vector3::from(e.at);
                let local = |b: &Body| at - Vector3::new(b.x, 0.0, b.height);
                [local(&vehicle.bodies[e.a]), local(&vehicle.bodies[e.b])]
            })
            .collect();
        Model {
            vehicle,
            track,
            contacts,
            index,
            unknowns,
            wheel_load,
            terms,
            attach,
        }
    }

    /// Level the vehicle at the static equilibrium `q` on tangent track (as air-spring
    /// levelling valves or shimming do): every attachment point of a body other than a
    /// wheelset moves, in the body axes, to where it sits in that equilibrium, and the
    /// body unknowns are reset to zero. The equilibrium is unchanged (same spring
    /// deflections, same forces), but the bodies now sit at their nominal heights and
    /// attitudes, and their displacements are counted from there.
    pub fn level(&mut self, curve: &Curve, q: &mut [f64], s: &mut Scratch) {
        self.fill_states(q, curve, s);
        let bodies = &self.vehicle.bodies;
        for (e, el) in self.vehicle.elements.iter().enumerate() {
            for (k, b) in [el.a, el.b].into_iter().enumerate() {
                if bodies[b].wheelset.is_some() {
                    continue;
                }
                let p = &s.poses[b];
                let nominal = pose(curve, bodies[b].x, bodies[b].height, &[0.0; 7]);
                let world = p.position + p.rotation * self.attach[e][k];
                self.attach[e][k] = nominal.rotation.transpose() * (world - nominal.position);
            }
        }
        for (i, &(b, _)) in self.unknowns.iter().enumerate() {
            if bodies[b].wheelset.is_none() {
                q[i] = 0.0;
            }
        }
    }

    /// The attachment points of the elements in the body axes (m), levelled or not.
    pub fn attachments(&self) -> Vec<[[f64; 3]; 2]> {
        self.attach
            .iter()
            .map(|[a, b]| [(*a).into(), (*b).into()])
            .collect()
    }

    /// Restore attachment points saved by [`Self::attachments`] (same vehicle).
    pub fn set_attachments(&mut self, a: &[[[f64; 3]; 2]]) {
        for (mine, [x, y]) in self.attach.iter_mut().zip(a) {
            *mine = [Vector3::from(*x), Vector3::from(*y)];
        }
    }

    pub fn size(&self) -> usize {
        self.unknowns.len()
    }

    /// Body states from the unknowns.
    pub fn fill_states(&self, q: &[f64], curve: &Curve, s: &mut Scratch) {
        let bodies = &self.vehicle.bodies;
        s.states.clear();
        s.states.resize(bodies.len(), [0.0; 7]);
        for (i, &(b, d)) in self.unknowns.iter().enumerate() {
            s.states[b][component(d)] = q[i];
        }
        s.poses.clear();
        for (b, body) in bodies.iter().enumerate() {
            s.poses.push(pose(curve, body.x, body.height, &s.states[b]));
        }
    }

    /// Contact of wheelset body `b` at its current state (fills `s.contact`).
    pub fn evaluate_contact(
        &self,
        b: usize,
        curve: &Curve,
        state: &State,
        out: &mut WheelsetContact,
    ) -> Result<()> {
        let body = &self.vehicle.bodies[b];
        let ws = body.wheelset.as_ref().expect("contact term on a wheelset");
        let pose = WheelsetPose {
            y: state[1],
            z: state[2],
            roll: state[3],
            yaw: state[5],
        };
        let kin = Kinematics {
            speed: curve.speed,
            curvature: curve.curvature,
            cant_angle: curve.cant_angle,
            spin: (1.0 + state[6]) * curve.speed / ws.nominal_radius,
        };
        let track = self.track;
        self.contacts[b - self.vehicle.first_wheelset].evaluate(&pose, &kin, track, out)
    }

    fn project(
        curve: &Curve,
        body: &Body,
        f: Vector3<f64>,
        m: Vector3<f64>,
        spin: f64,
    ) -> [f64; 7] {
        let fr = curve.frame(body.x).transpose();
        let fl = fr * f;
        let ml = fr * m;
        [fl.x, fl.y, fl.z, ml.x, ml.y, ml.z, spin]
    }

    /// Generalised forces of one term on the bodies it touches; returns how many.
    fn term(
        &self,
        t: Term,
        curve: &Curve,
        s: &mut Scratch,
        out: &mut Contribution,
    ) -> Result<usize> {
        let bodies = &self.vehicle.bodies;
        match t {
            Term::Inertial(b) => {
                let body = &bodies[b];
                let p = s.poses[b].position;
                let k = curve.curvature;
                let v2 = curve.speed * curve.speed;
                let f =
                    body.mass * Vector3::new(k * k * v2 * p.x, k * k * v2 * p.y - k * v2, -GRAVITY);
                let mut m = Vector3::zeros();
                let mut spin = 0.0;
                if let Some(ws) = &body.wheelset {
                    let omega = (1.0 + s.states[b][6]) * curve.speed / ws.nominal_radius;
                    let axle = s.poses[b].rotation.column(1).into_owned();
                    let h = body.inertia[1] * omega * axle;
                    m = -Vector3::new(0.0, 0.0, k * curve.speed).cross(&h);
                    spin = ws.torque;
                }
                out[0] = (b, Self::project(curve, body, f, m, spin));
                Ok(1)
            }
            Term::Element(e) => {
                let el: &Element = &self.vehicle.elements[e];
                let (pa, pb) = (&s.poses[el.a], &s.poses[el.b]);
                let (ba, bb) = (&bodies[el.a], &bodies[el.b]);
                let ElementState {
                    xa,
                    xb,
                    frame: fe,
                    force: fl,
                    ..
                } = self.element_state(e, curve, s);
                let f_b = -(fe * fl);
                let w = pa.rotation.transpose() * pb.rotation;
                let theta = 0.5
                    * Vector3::new(
                        w[(2, 1)] - w[(1, 2)],
                        w[(0, 2)] - w[(2, 0)],
                        w[(1, 0)] - w[(0, 1)],
                    );
                let kr = Vector3::new(
                    el.rotational[0] * theta.x,
                    el.rotational[1] * theta.y,
                    el.rotational[2] * theta.z,
                );
                let m_b = -(pa.rotation * kr);
                let mb = m_b + (xb - pb.position).cross(&f_b);
                let ma = -m_b + (xa - pa.position).cross(&(-f_b));
                out[0] = (el.a, Self::project(curve, ba, -f_b, ma, 0.0));
                out[1] = (el.b, Self::project(curve, bb, f_b, mb, 0.0));
                Ok(2)
            }
            Term::Contact(b) => {
                let state = s.states[b];
                let mut c = std::mem::take(&mut s.contact);
                let r = self.evaluate_contact(b, curve, &state, &mut c);
                let fr = s.poses[b].frame;
                let f = fr * Vector3::from(c.force);
                let m = fr * Vector3::from(c.moment);
                let spin = c.axle_moment;
                s.contact = c;
                r?;
                out[0] = (b, Self::project(curve, &bodies[b], f, m, spin));
                Ok(1)
            }
        }
    }

    /// Attachment points, element frame, deflection and spring force of element `e`.
    fn element_state(&self, e: usize, curve: &Curve, s: &Scratch) -> ElementState {
        let el: &Element = &self.vehicle.elements[e];
        let (pa, pb) = (&s.poses[el.a], &s.poses[el.b]);
        let [la, lb] = self.attach[e];
        let xa = pa.position + pa.rotation * la;
        let xb = pb.position + pb.rotation * lb;
        let fe = curve.frame(el.at[0]);
        let d = fe.transpose() * (xb - xa);
        let mut fl = Vector3::new(
            el.stiffness[0] * d.x,
            el.stiffness[1] * d.y,
            el.stiffness[2] * d.z,
        );
        for stop in &el.bump_stops {
            let x = d[stop.axis];
            fl[stop.axis] += stop.stiffness * rounded_ramp(x.abs() - stop.clearance) * x.signum();
        }
        ElementState {
            xa,
            xb,
            frame: fe,
            deflection: d,
            force: fl,
        }
    }

    /// Deflection (m) and force (N) of element `e` in its track axes at the states in `s`:
    /// deflection of body `b` relative to body `a`, force exerted on `a` (incl. bump stops).
    pub fn element_force(&self, e: usize, curve: &Curve, s: &Scratch) -> ([f64; 3], [f64; 3]) {
        let st = self.element_state(e, curve, s);
        (st.deflection.into(), st.force.into())
    }

    fn bodies_of(&self, t: Term) -> ([usize; 2], usize) {
        match t {
            Term::Inertial(b) | Term::Contact(b) => ([b, b], 1),
            Term::Element(e) => {
                let el = &self.vehicle.elements[e];
                ([el.a, el.b], 2)
            }
        }
    }

    /// Residual `r(q)` (N, N m). `s` must hold the states of `q` ([`Self::fill_states`]);
    /// fills `s.contact_terms`.
    pub fn residual(&self, curve: &Curve, s: &mut Scratch, r: &mut [f64]) -> Result<()> {
        r.iter_mut().for_each(|x| *x = 0.0);
        let first = self.vehicle.first_wheelset;
        s.contact_terms
            .resize(self.vehicle.bodies.len() - first, ContactTerm::default());
        let mut out: Contribution = [(0, [0.0; 7]); 2];
        for &t in &self.terms {
            let n = self.term(t, curve, s, &mut out)?;
            if let Term::Contact(b) = t {
                let c = &s.contact;
                let mut raw = [0.0; 7];
                raw[..3].copy_from_slice(&c.force);
                raw[3..6].copy_from_slice(&c.moment);
                raw[6] = c.axle_moment;
                s.contact_terms[b - first] = ContactTerm {
                    force: out[0].1,
                    raw,
                };
            }
            self.add(&out[..n], r);
        }
        Ok(())
    }

    fn add(&self, contributions: &[(usize, [f64; 7])], r: &mut [f64]) {
        for &(b, g) in contributions {
            for c in 0..7 {
                if let Some(i) = self.index[b][c] {
                    r[i] += g[c];
                }
            }
        }
    }

    /// Jacobian `∂r/∂q` by term-local forward differences. `s` holds the states of `q`.
    pub fn jacobian(&self, curve: &Curve, s: &mut Scratch, jac: &mut Mat<f64>) -> Result<()> {
        let mut r = vec![0.0; self.size()];
        self.residual(curve, s, &mut r)?;
        self.contact_blocks(curve, s)?;
        self.suspension_jacobian(curve, s, jac)?;
        self.add_contact_blocks(&s.blocks, jac);
        Ok(())
    }

    /// The Jacobian of the inertial and suspension terms (cheap: no contact evaluation)
    /// into `jac`, by the same differences as [`Self::contact_blocks`].
    pub fn suspension_jacobian(
        &self,
        curve: &Curve,
        s: &mut Scratch,
        jac: &mut Mat<f64>,
    ) -> Result<()> {
        jac.fill(0.0);
        let bodies = &self.vehicle.bodies;
        let mut base: Contribution = [(0, [0.0; 7]); 2];
        let mut pert: Contribution = [(0, [0.0; 7]); 2];
        for &t in &self.terms {
            if let Term::Contact(_) = t {
                continue;
            }
            let n = self.term(t, curve, s, &mut base)?;
            let (involved, m) = self.bodies_of(t);
            for &b in &involved[..m] {
                let saved_state = s.states[b];
                let saved_pose = s.poses[b];
                for c in 0..7 {
                    let Some(col) = self.index[b][c] else {
                        continue;
                    };
                    let h = STEP[c];
                    s.states[b][c] += h;
                    s.poses[b] = pose(curve, bodies[b].x, bodies[b].height, &s.states[b]);
                    let res = self.term(t, curve, s, &mut pert);
                    s.states[b] = saved_state;
                    s.poses[b] = saved_pose;
                    res?;
                    for k in 0..n {
                        let (bb, g1) = pert[k];
                        let g0 = base[k].1;
                        for rc in 0..7 {
                            if let Some(row) = self.index[bb][rc] {
                                jac[(row, col)] += (g1[rc] - g0[rc]) / h;
                            }
                        }
                    }
                }
            }
        }
        Ok(())
    }

    /// Every wheelset's contact block by forward differences into `s.blocks`, from the
    /// states and `s.contact_terms` of the last [`Self::residual`].
    pub fn contact_blocks(&self, curve: &Curve, s: &mut Scratch) -> Result<()> {
        let count = self.vehicle.bodies.len() - self.vehicle.first_wheelset;
        s.blocks.resize(count, [[0.0; 7]; 7]);
        for w in 0..count {
            self.contact_block(w, curve, s)?;
        }
        Ok(())
    }

    /// The contact block of wheelset `w` (0-based) into `s.blocks[w]`, as
    /// [`Self::contact_blocks`].
    pub fn contact_block(&self, w: usize, curve: &Curve, s: &mut Scratch) -> Result<()> {
        let b = self.vehicle.first_wheelset + w;
        let body = &self.vehicle.bodies[b];
        let base = s.contact_terms[w];
        let saved_state = s.states[b];
        let saved_pose = s.poses[b];
        let mut pert: Contribution = [(0, [0.0; 7]); 2];
        for c in 0..7 {
            if self.index[b][c].is_none() {
                continue;
            }
            let h = STEP[c];
            s.states[b][c] += h;
            s.poses[b] = pose(curve, body.x, body.height, &s.states[b]);
            let g1 = if c == 0 {
                // The contact sees no longitudinal position: only the projection moves.
                let fr = s.poses[b].frame;
                let raw = &base.raw;
                let f = fr * Vector3::new(raw[0], raw[1], raw[2]);
                let m = fr * Vector3::new(raw[3], raw[4], raw[5]);
                Ok(Self::project(curve, body, f, m, raw[6]))
            } else {
                self.term(Term::Contact(b), curve, s, &mut pert)
                    .map(|_| pert[0].1)
            };
            s.states[b] = saved_state;
            s.poses[b] = saved_pose;
            let g1 = g1?;
            for rc in 0..7 {
                s.blocks[w][rc][c] = (g1[rc] - base.force[rc]) / h;
            }
        }
        Ok(())
    }

    /// Add the contact blocks to `jac`.
    pub fn add_contact_blocks(&self, blocks: &[Block], jac: &mut Mat<f64>) {
        for (w, block) in blocks.iter().enumerate() {
            let ix = &self.index[self.vehicle.first_wheelset + w];
            for c in 0..7 {
                let Some(col) = ix[c] else { continue };
                for rc in 0..7 {
                    if let Some(row) = ix[rc] {
                        jac[(row, col)] += block[rc][c];
                    }
                }
            }
        }
    }

    /// Scale of equation `i` for the convergence test (the reference wheel load; moments
    /// per metre; the axle moment per nominal radius).
    pub fn scale(&self, i: usize) -> f64 {
        let (b, d) = self.unknowns[i];
        match d {
            Dof::Spin => self.wheel_load * self.vehicle.bodies[b].height,
            _ => self.wheel_load,
        }
    }

    /// Human-readable name of equation `i`.
    pub fn equation_name(&self, i: usize) -> String {
        let (b, d) = self.unknowns[i];
        let what = match d {
            Dof::X => "longitudinal force",
            Dof::Y => "lateral force",
            Dof::Z => "vertical force",
            Dof::Roll => "roll moment",
            Dof::Pitch => "pitch moment",
            Dof::Yaw => "yaw moment",
            Dof::Spin => "axle moment",
        };
        format!("{} of `{}`", what, self.vehicle.bodies[b].name)
    }
}
