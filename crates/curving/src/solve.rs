//! The public steady-curving solve and its results.

use crate::cone::{TwoCone, TwoConeParams};
use crate::laws::{FixedLinear, Material, MechanicsCreep, MultiHertz};
use crate::model::{Model, Scratch};
use crate::newton::{NewtonOptions, Stats, continuation, newton, stopped};
use crate::pose::{Curve, State};
use crate::profile_geometry::ProfileProvider;
use crate::strips::StripContact;
use crate::track::Track;
use crate::vehicle::{Vehicle, WheelsetData};
use crate::wheelrail::{
    ContactGeometry, CreepLaw, NormalLaw, Patch, ProfileContact, WheelRailContact, WheelsetContact,
    WheelsetPose,
};
use contact::error::positive;
use contact::mechanics as mech;
use contact::mechanics::strips::StripLaw;
use contact::{Error, Result};
use std::sync::Arc;

/// Tangential contact model.
#[derive(Clone)]
pub enum CreepModel {
    /// A creep-force model of `contact::mechanics` (linear, SHE, FASTSIM, Polach), Kalker's
    /// coefficients from each patch.
    Mechanics(mech::CreepModel),
    /// Kalker's linear law with fixed `[f11, f22, f23, f33]`.
    Fixed([f64; 4]),
    /// Any creep law.
    Custom(Arc<dyn CreepLaw>),
}

/// FASTSIM grid of `CreepModel::parse("fastsim")`: cells per strip × strips. 20 × 20 keeps
/// FASTSIM's discretisation error of the linear regime below 1 % (mechanics docs) at a
/// tenth of the cost of 50 × 50.
pub const FASTSIM_GRID: (usize, usize) = (20, 20);

impl CreepModel {
    /// Kalker's linear theory.
    pub const LINEAR: CreepModel = CreepModel::Mechanics(mech::CreepModel::Linear);
    /// Shen–Hedrick–Elkins (the default).
    pub const SHE: CreepModel = CreepModel::Mechanics(mech::CreepModel::ShenHedrickElkins);

    /// `"she"`, `"linear"` (or `"kalker"`), `"fastsim"` (parabolic bound, [`FASTSIM_GRID`]),
    /// `"polach"` (Polach 1999).
    pub fn parse(name: &str) -> Result<CreepModel> {
        match name {
            "linear" | "kalker" => Ok(Self::LINEAR),
            "she" => Ok(Self::SHE),
            "fastsim" => Ok(CreepModel::Mechanics(mech::CreepModel::Fastsim(
                mech::Fastsim::new(FASTSIM_GRID.0, FASTSIM_GRID.1, mech::Bound::Parabolic)?,
            ))),
            "polach" => Ok(CreepModel::Mechanics(mech::CreepModel::polach_1999())),
            other => Err(Error::input(
                "creep_model",
                format!(
                    "unknown creep model {other:?} (known: \"she\", \"linear\", \"fastsim\", \"polach\")"
                ),
            )),
        }
    }

    fn law(&self, material: &Material) -> Result<Arc<dyn CreepLaw>> {
        Ok(match self {
            CreepModel::Mechanics(model) => {
                model.validate()?;
                Arc::new(MechanicsCreep {
                    model: model.clone(),
                    shear_modulus: material.shear_modulus(),
                    poisson: material.poisson,
                })
            }
            CreepModel::Fixed(f) => Arc::new(FixedLinear(*f)),
            CreepModel::Custom(law) => law.clone(),
        })
    }
}

pub use crate::wheelrail::GeometryProvider;

/// Which contact geometry to use.
#[derive(Clone)]
pub enum GeometryModel {
    /// The wheelsets' profiles (`S1002`) on the track's rails (`60E1`/`UIC60`) at its
    /// gauge and inclination ([`ProfileProvider`]); the default.
    Profiles,
    /// Two-cone wheels on knife-edge rails for every wheelset, whatever its profile name.
    TwoCone(TwoConeParams),
    /// A provider resolving the profile names (the S1002/60E1 adapter goes here).
    Provider(Arc<dyn GeometryProvider>),
}

/// Normal contact on the real profiles ([`GeometryModel::Profiles`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ContactModel {
    /// Strip-wise, Hertz-calibrated ([`crate::strips`]): continuous in the pose; the default.
    #[default]
    Strips,
    /// One Hertz zone per gap minimum ([`MultiHertz`] on the merge-tree depths of
    /// [`crate::profile_geometry`]), as before issue 17.
    MultiHertz,
}

impl ContactModel {
    /// `"strips"` or `"multi-hertz"`.
    pub fn parse(name: &str) -> Result<ContactModel> {
        match name {
            "strips" => Ok(ContactModel::Strips),
            "multi-hertz" => Ok(ContactModel::MultiHertz),
            other => Err(Error::input(
                "contact",
                format!("unknown contact model {other:?} (known: \"strips\", \"multi-hertz\")"),
            )),
        }
    }
}

/// Whether `options` select the strip-wise contact: real profiles, no custom normal law.
fn strips(options: &SolveOptions) -> bool {
    matches!(options.geometry, GeometryModel::Profiles)
        && options.normal.is_none()
        && options.contact == ContactModel::Strips
}

/// Options of [`solve`].
#[derive(Clone)]
pub struct SolveOptions {
    pub creep: CreepModel,
    pub geometry: GeometryModel,
    /// Elastic constants of wheel and rail.
    pub material: Material,
    /// Normal contact on the real profiles (default: strips).
    pub contact: ContactModel,
    /// Replace the normal law of the point-contact path (default: [`MultiHertz`] with
    /// `material`); setting it selects that path whatever `contact` says.
    pub normal: Option<Arc<dyn NormalLaw>>,
    pub newton: NewtonOptions,
    /// Level the bodies at the tangent-track equilibrium (springs preloaded so that every
    /// centre of gravity sits at its nominal height; displacements from there). Default on.
    pub level: bool,
}

impl Default for SolveOptions {
    fn default() -> Self {
        SolveOptions {
            creep: CreepModel::SHE,
            geometry: GeometryModel::Profiles,
            material: Material::default(),
            contact: ContactModel::default(),
            normal: None,
            newton: NewtonOptions::default(),
            level: true,
        }
    }
}

/// Per wheelset.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelsetResult {
    /// 1-based from the front.
    pub axle: usize,
    pub name: String,
    /// Lateral shift from the track centreline (m, + left).
    pub lateral: f64,
    pub vertical: f64,
    pub roll: f64,
    /// Yaw relative to the local track tangent (rad, + nose left).
    pub yaw: f64,
    /// Yaw towards the outer rail (rad): `-yaw` in a left-hand curve.
    pub angle_of_attack: f64,
    /// Rotation speed (rad/s).
    pub spin: f64,
}

/// Per contact patch.
#[derive(Debug, Clone, PartialEq)]
pub struct PatchResult {
    pub axle: usize,
    /// 0 left, 1 right.
    pub side: usize,
    /// On the inner rail of the curve.
    pub inner: bool,
    /// Index of the patch on its wheel (0 = first in geometry order, tread before flange).
    pub contact: usize,
    pub angle_of_attack: f64,
    pub patch: Patch,
    /// Frictional work per distance `-(Fx ξ + Fy η)` (N).
    pub t_gamma: f64,
}

/// Per wheel.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelResult {
    pub axle: usize,
    pub side: usize,
    pub inner: bool,
    /// Lateral force of the rail on the wheel, track axes (N, + left).
    pub y_force: f64,
    /// Vertical force of the rail on the wheel (N).
    pub q_force: f64,
    /// `Y/Q` with `Y` positive when the rail pushes the wheel towards the track centre
    /// (flange loading).
    pub y_over_q: f64,
    /// Nadal's flange-climbing limit of `Y/Q` at the steepest flange angle and the flange
    /// contact's μ; NaN without flange contact (see [`crate::diagnose`]).
    pub nadal_limit: f64,
}

/// Per body: `[x, y, z, roll, pitch, yaw]` displacements in its local track frame.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyResult {
    pub name: String,
    pub wheelset: bool,
    pub displacement: [f64; 6],
}

/// Per suspension element (mirrored elements separately), in its track axes.
#[derive(Debug, Clone, PartialEq)]
pub struct ElementResult {
    pub name: String,
    /// The two bodies (`a`, `b`).
    pub between: [String; 2],
    /// Deflection of `b` relative to `a` (m), static deflection included.
    pub deflection: [f64; 3],
    /// Force on `a` (N), bump stops included; `b` carries the opposite.
    pub force: [f64; 3],
}

/// The steady state.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    pub wheelsets: Vec<WheelsetResult>,
    pub patches: Vec<PatchResult>,
    pub wheels: Vec<WheelResult>,
    pub bodies: Vec<BodyResult>,
    pub elements: Vec<ElementResult>,
    pub iterations: usize,
    pub continuation_steps: usize,
    /// Largest equation residual, relative to the mean wheel load (per metre for moments).
    pub residual: f64,
    pub unknowns: usize,
    /// Sum over bodies of gravity + centrifugal force along each body's local `y` (N).
    pub lateral_inertial_force: f64,
    /// Sum over wheelsets of the contact force along the local `y` (N).
    pub lateral_contact_force: f64,
    /// What [`solve_from`] needs to start a neighbouring solve from this one.
    pub warm: Arc<WarmStart>,
}

/// The state of a solution, to warm-start a neighbouring solve ([`solve_from`]).
#[derive(Debug, Clone, PartialEq)]
pub struct WarmStart {
    /// The unknowns at the solution.
    pub q: Vec<f64>,
    /// The curve solved.
    pub curve: Curve,
    /// The unknowns of the levelled tangent-track equilibrium.
    pub tangent: Vec<f64>,
    /// Attachment points of the elements after levelling.
    attach: Vec<[[f64; 3]; 2]>,
    key: StartKey,
}

/// What the levelled equilibrium depends on: vehicle (name, unknowns, mass), rails
/// (name, gauge, inclination), geometry model, levelling.
type StartKey = (String, usize, u64, String, u64, u64, &'static str, bool);

fn start_key(vehicle: &Vehicle, n: usize, track: &Track, options: &SolveOptions) -> StartKey {
    let geometry = match options.geometry {
        GeometryModel::Profiles if strips(options) => "profiles, strips",
        GeometryModel::Profiles => "profiles",
        GeometryModel::TwoCone(_) => "two-cone",
        GeometryModel::Provider(_) => "provider",
    };
    (
        vehicle.name.clone(),
        n,
        vehicle.mass().to_bits(),
        track.rail.to_ascii_uppercase(),
        track.gauge.to_bits(),
        track.inclination.to_bits(),
        geometry,
        options.level,
    )
}

struct TwoConeProvider(TwoConeParams);

impl GeometryProvider for TwoConeProvider {
    fn geometry(&self, ws: &WheelsetData, _track: &Track) -> Result<Arc<dyn ContactGeometry>> {
        Ok(Arc::new(TwoCone::new(self.0, ws.nominal_radius)?))
    }
}

/// Solve the steady curving of `vehicle` on `track` at `speed` (m/s), from tangent
/// track: static equilibrium there, levelling, continuation to the curve.
pub fn solve(
    vehicle: &Vehicle,
    track: &Track,
    speed: f64,
    options: &SolveOptions,
) -> Result<Solution> {
    run(vehicle, track, speed, options, None)
}

/// As [`solve`], warm-started from a neighbouring solution `previous` of the same vehicle
/// on the same rails (another radius, cant, speed or friction): continuation along the
/// straight path from `previous`'s curve, falling back to the path from its levelled
/// tangent-track equilibrium if that fails. The result is the same steady state as
/// [`solve`]'s when the branch is the same (test `warm_start_matches_cold`).
pub fn solve_from(
    vehicle: &Vehicle,
    track: &Track,
    speed: f64,
    options: &SolveOptions,
    previous: &Solution,
) -> Result<Solution> {
    run(vehicle, track, speed, options, Some(&previous.warm))
}

fn run(
    vehicle: &Vehicle,
    track: &Track,
    speed: f64,
    options: &SolveOptions,
    warm: Option<&WarmStart>,
) -> Result<Solution> {
    positive("speed", speed)?;
    track.validate()?;
    let provider: Arc<dyn GeometryProvider> = match &options.geometry {
        GeometryModel::Profiles => Arc::new(ProfileProvider::default()),
        GeometryModel::TwoCone(p) => Arc::new(TwoConeProvider(*p)),
        GeometryModel::Provider(p) => p.clone(),
    };
    let normal: Arc<dyn NormalLaw> = match &options.normal {
        Some(n) => n.clone(),
        None => Arc::new(MultiHertz::new(&options.material)?),
    };
    let creep = options.creep.law(&options.material)?;
    let mut contacts: Vec<Arc<dyn WheelRailContact>> = Vec::new();
    let mut geometries = Vec::new();
    let profiles = ProfileProvider::default();
    let law = StripLaw::new(options.material.contact_modulus()?)?;
    for body in &vehicle.bodies[vehicle.first_wheelset..] {
        let ws = body.wheelset.as_ref().expect("wheelset");
        if strips(options) {
            let geometry = profiles.profile_geometry(ws, track)?;
            geometries.push(geometry.clone() as Arc<dyn ContactGeometry>);
            let creep = creep.clone();
            contacts.push(Arc::new(StripContact {
                geometry,
                law,
                creep,
            }));
            continue;
        }
        let geometry = provider.geometry(ws, track)?;
        geometries.push(geometry.clone());
        contacts.push(Arc::new(ProfileContact {
            geometry,
            normal: normal.clone(),
            creep: creep.clone(),
        }));
    }
    let mut model = Model::new(vehicle, track, contacts);
    let key = start_key(vehicle, model.size(), track, options);
    let target = Curve {
        curvature: track.curvature(),
        cant_angle: track.cant_angle(),
        speed,
    };
    let tangent = Curve {
        curvature: 0.0,
        cant_angle: 0.0,
        speed,
    };
    let envelope = crate::diagnose::envelope(track, speed);
    let mut scratch = Scratch::default();
    let mut stats = Stats::default();
    let (mut q, level_q, from) = match warm {
        Some(w) => {
            if w.key != key {
                return Err(Error::input(
                    "previous",
                    "a solution of another vehicle, rail, gauge, inclination, geometry model \
                     or levelling",
                ));
            }
            model.set_attachments(&w.attach);
            (w.q.clone(), w.tangent.clone(), w.curve)
        }
        None => {
            let mut q = initial_guess(&model, normal.as_ref(), &geometries)?;
            let o = &options.newton;
            let r = newton(&model, &tangent, &mut q, o, &mut scratch, &mut stats);
            r.map_err(|e| stopped(&model, e, 0.0, &q, envelope.clone()))?;
            if options.level {
                model.level(&tangent, &mut q, &mut scratch);
                let r = newton(&model, &tangent, &mut q, o, &mut scratch, &mut stats);
                r.map_err(|e| stopped(&model, e, 0.0, &q, envelope.clone()))?;
            }
            (q.clone(), q, tangent)
        }
    };
    stats.continuation_steps = 1;
    let o = &options.newton;
    let first = continuation(
        &model,
        &from,
        &target,
        &mut q,
        o,
        &mut scratch,
        &mut stats,
        &envelope,
    );
    if let Err(e) = first {
        if warm.is_none() {
            return Err(e);
        }
        // A neighbour on another branch (or direction): from the tangent track instead.
        q.copy_from_slice(&level_q);
        continuation(
            &model,
            &tangent,
            &target,
            &mut q,
            o,
            &mut scratch,
            &mut stats,
            &envelope,
        )?;
    }
    let warm = WarmStart {
        q: q.clone(),
        curve: target,
        tangent: level_q,
        attach: model.attachments(),
        key,
    };
    Ok(collect(&model, &target, &q, &mut scratch, &stats, warm))
}

/// Wheelsets pressed in by the static penetration of the mean wheel load.
pub fn initial_guess(
    model: &Model,
    normal: &dyn NormalLaw,
    geometries: &[Arc<dyn ContactGeometry>],
) -> Result<Vec<f64>> {
    let v = model.vehicle;
    let mut q = vec![0.0; model.size()];
    let w = model.wheel_load;
    let mut pts = Vec::new();
    for b in v.first_wheelset..v.bodies.len() {
        let g = &geometries[b - v.first_wheelset];
        pts.clear();
        g.points(&WheelsetPose::default(), &mut pts)?;
        let p = pts
            .iter()
            .min_by(|a, b| a.gap.total_cmp(&b.gap))
            .ok_or_else(|| Error::input("geometry", "no contact point on the wheelset"))?;
        let mut pen = 1e-4;
        for _ in 0..8 {
            let n = normal.patch(pen, &p.curvatures)?.force;
            pen *= (w / n).powf(2.0 / 3.0);
        }
        if let Some(i) = model.index[b][2] {
            // Lower by the gap at the nominal pose, then by the static penetration.
            q[i] = -(pen + p.gap) / p.contact_angle.cos();
        }
    }
    Ok(q)
}

fn collect(
    model: &Model,
    curve: &Curve,
    q: &[f64],
    s: &mut Scratch,
    stats: &Stats,
    warm: WarmStart,
) -> Solution {
    let v = model.vehicle;
    model.fill_states(q, curve, s);
    let sign = model.track.direction.sign();
    let inner_side = if sign > 0.0 { 0 } else { 1 };
    let mut wheelsets = Vec::new();
    let mut patches = Vec::new();
    let mut wheels = Vec::new();
    let mut lateral_contact = 0.0;
    let mut contact = WheelsetContact::default();
    for b in v.first_wheelset..v.bodies.len() {
        let axle = b - v.first_wheelset + 1;
        let st: State = s.states[b];
        let ws = v.bodies[b].wheelset.as_ref().expect("wheelset");
        let aoa = -sign * st[5];
        wheelsets.push(WheelsetResult {
            axle,
            name: v.bodies[b].name.clone(),
            lateral: st[1],
            vertical: st[2],
            roll: st[3],
            yaw: st[5],
            angle_of_attack: aoa,
            spin: (1.0 + st[6]) * curve.speed / ws.nominal_radius,
        });
        // Converged states: the contact evaluates without error.
        if model.evaluate_contact(b, curve, &st, &mut contact).is_err() {
            continue;
        }
        lateral_contact += contact.force[1];
        let mut count = [0usize; 2];
        for p in &contact.patches {
            let side = p.point.side;
            patches.push(PatchResult {
                axle,
                side,
                inner: side == inner_side,
                contact: count[side],
                angle_of_attack: aoa,
                patch: *p,
                t_gamma: -(p.fx * p.xi + p.fy * p.eta),
            });
            count[side] += 1;
        }
        let flank = model.contacts[axle - 1].flange();
        for side in 0..2 {
            let (y, qf) = crate::diagnose::wheel_forces(side, contact.patches.iter());
            let toward_centre = if side == 0 { -1.0 } else { 1.0 };
            wheels.push(WheelResult {
                axle,
                side,
                inner: side == inner_side,
                y_force: toward_centre * y,
                q_force: qf,
                y_over_q: if qf > 0.0 { y / qf } else { f64::NAN },
                nadal_limit: crate::diagnose::wheel_nadal(side, contact.patches.iter(), flank),
            });
        }
    }
    let mut lateral_inertial = 0.0;
    let k = curve.curvature;
    let v2 = curve.speed * curve.speed;
    let mut bodies = Vec::new();
    for (b, body) in v.bodies.iter().enumerate() {
        let p = s.poses[b].position;
        let f = body.mass
            * nalgebra::Vector3::new(
                k * k * v2 * p.x,
                k * k * v2 * p.y - k * v2,
                -contact::frames::GRAVITY,
            );
        lateral_inertial += (curve.frame(body.x).transpose() * f).y;
        let st = s.states[b];
        bodies.push(BodyResult {
            name: body.name.clone(),
            wheelset: body.wheelset.is_some(),
            displacement: [st[0], st[1], st[2], st[3], st[4], st[5]],
        });
    }
    let elements = v
        .elements
        .iter()
        .enumerate()
        .map(|(e, el)| {
            let (deflection, force) = model.element_force(e, curve, s);
            ElementResult {
                name: el.name.clone(),
                between: [v.bodies[el.a].name.clone(), v.bodies[el.b].name.clone()],
                deflection,
                force,
            }
        })
        .collect();
    Solution {
        elements,
        wheelsets,
        patches,
        wheels,
        bodies,
        iterations: stats.iterations,
        continuation_steps: stats.continuation_steps,
        residual: stats.residual,
        unknowns: model.size(),
        lateral_inertial_force: lateral_inertial,
        lateral_contact_force: lateral_contact,
        warm: Arc::new(warm),
    }
}
