//! The validated vehicle model built from a [`VehicleSpec`].

use crate::spec::{SuspensionSpec, VehicleSpec};
use contact::error::{finite, non_negative, positive};
use contact::{Error, Result};
use serde::Deserialize as _;
use std::path::PathBuf;

/// One unknown of a body.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dof {
    X,
    Y,
    Z,
    Roll,
    Pitch,
    Yaw,
    /// Wheelset spin speed, as the relative excess `β` of `ω = (1 + β) V / r0`.
    Spin,
}

impl Dof {
    fn parse(s: &str, wheelset: bool) -> Option<Dof> {
        Some(match s {
            "x" => Dof::X,
            "y" => Dof::Y,
            "z" => Dof::Z,
            "roll" => Dof::Roll,
            "pitch" if !wheelset => Dof::Pitch,
            "yaw" => Dof::Yaw,
            "spin" if wheelset => Dof::Spin,
            _ => return None,
        })
    }

    pub fn name(self) -> &'static str {
        match self {
            Dof::X => "x",
            Dof::Y => "y",
            Dof::Z => "z",
            Dof::Roll => "roll",
            Dof::Pitch => "pitch",
            Dof::Yaw => "yaw",
            Dof::Spin => "spin",
        }
    }
}

/// Wheelset data beyond the rigid body.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelsetData {
    pub profile: String,
    pub nominal_radius: f64,
    pub back_to_back: f64,
    pub torque: f64,
}

/// A rigid body (car body, bogie frame or wheelset).
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    pub name: String,
    pub mass: f64,
    pub inertia: [f64; 3],
    /// Nominal longitudinal position (m).
    pub x: f64,
    /// Nominal centre of gravity height above the rail plane (m); the axle height for a
    /// wheelset.
    pub height: f64,
    pub dofs: Vec<Dof>,
    pub wheelset: Option<WheelsetData>,
}

/// Piecewise-linear bump stop on a translational axis (0 = x, 1 = y, 2 = z), its corner
/// rounded over ±0.5 mm ([`crate::model::rounded_ramp`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BumpStop {
    pub axis: usize,
    pub clearance: f64,
    pub stiffness: f64,
}

/// A spring element between bodies `a` and `b` (indices into [`Vehicle::bodies`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Element {
    pub name: String,
    pub a: usize,
    pub b: usize,
    pub at: [f64; 3],
    pub stiffness: [f64; 3],
    pub rotational: [f64; 3],
    pub bump_stops: Vec<BumpStop>,
}

/// A vehicle ready for the solver. Bodies come first, then the wheelsets in file order.
#[derive(Debug, Clone, PartialEq)]
pub struct Vehicle {
    pub name: String,
    pub description: String,
    pub bodies: Vec<Body>,
    /// Index of the first wheelset in `bodies`.
    pub first_wheelset: usize,
    pub elements: Vec<Element>,
}

impl Vehicle {
    /// Parse a TOML vehicle; `file` names the source in error messages.
    pub fn from_toml_str(text: &str, file: &str) -> Result<Vehicle> {
        let spec: VehicleSpec = toml::from_str(text).map_err(|e| {
            let line = e
                .span()
                .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1)
                .unwrap_or(0);
            Error::Parse {
                file: PathBuf::from(file),
                line,
                reason: e.message().to_string(),
            }
        })?;
        Vehicle::from_spec(&spec)
    }

    /// A vehicle from an already parsed TOML value (e.g. converted from a Python dict);
    /// `file` names the source in error messages.
    pub fn from_value(value: toml::Value, file: &str) -> Result<Vehicle> {
        let spec = VehicleSpec::deserialize(value).map_err(|e| Error::Parse {
            file: PathBuf::from(file),
            line: 0,
            reason: e.message().to_string(),
        })?;
        Vehicle::from_spec(&spec)
    }

    /// Read a TOML vehicle file.
    pub fn from_toml_file(path: &std::path::Path) -> Result<Vehicle> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, "read", e))?;
        Vehicle::from_toml_str(&text, &path.display().to_string())
    }

    /// Validate a spec: every number in its domain, every name resolved.
    pub fn from_spec(spec: &VehicleSpec) -> Result<Vehicle> {
        if spec.wheelsets.is_empty() {
            return Err(Error::input(
                "wheelsets",
                "a vehicle needs at least one wheelset",
            ));
        }
        let mut bodies = Vec::with_capacity(spec.bodies.len() + spec.wheelsets.len());
        for (i, b) in spec.bodies.iter().enumerate() {
            let p = |f: &str| format!("bodies[{i}].{f}");
            positive(&p("mass"), b.mass)?;
            for &v in &b.inertia {
                positive(&p("inertia"), v)?;
            }
            finite(&p("x"), b.x)?;
            finite(&p("cog_height"), b.cog_height)?;
            let default = [Dof::Y, Dof::Z, Dof::Roll, Dof::Pitch, Dof::Yaw];
            let dofs = parse_dofs(&b.dofs, &default, false, &p("dofs"))?;
            bodies.push(Body {
                name: b.name.clone(),
                mass: b.mass,
                inertia: b.inertia,
                x: b.x,
                height: b.cog_height,
                dofs,
                wheelset: None,
            });
        }
        let first_wheelset = bodies.len();
        for (i, w) in spec.wheelsets.iter().enumerate() {
            let p = |f: &str| format!("wheelsets[{i}].{f}");
            positive(&p("mass"), w.mass)?;
            for &v in &w.inertia {
                positive(&p("inertia"), v)?;
            }
            finite(&p("x"), w.x)?;
            positive(&p("nominal_radius"), w.nominal_radius)?;
            positive(&p("back_to_back"), w.back_to_back)?;
            finite(&p("torque"), w.torque)?;
            if w.profile.trim().is_empty() {
                return Err(Error::input(p("profile"), "must name a wheel profile"));
            }
            let default = [Dof::X, Dof::Y, Dof::Z, Dof::Roll, Dof::Yaw, Dof::Spin];
            let dofs = parse_dofs(&w.dofs, &default, true, &p("dofs"))?;
            for needed in [Dof::Z, Dof::Roll, Dof::Spin] {
                if !dofs.contains(&needed) {
                    return Err(Error::input(
                        p("dofs"),
                        format!(
                            "a wheelset must keep `{}` (set by the contact)",
                            needed.name()
                        ),
                    ));
                }
            }
            bodies.push(Body {
                name: w.name.clone(),
                mass: w.mass,
                inertia: w.inertia,
                x: w.x,
                height: w.nominal_radius,
                dofs,
                wheelset: Some(WheelsetData {
                    profile: w.profile.clone(),
                    nominal_radius: w.nominal_radius,
                    back_to_back: w.back_to_back,
                    torque: w.torque,
                }),
            });
        }
        for (i, b) in bodies.iter().enumerate() {
            if b.name.trim().is_empty() {
                return Err(Error::input("name", format!("body {i} has an empty name")));
            }
            if bodies[..i].iter().any(|o| o.name == b.name) {
                return Err(Error::input(
                    "name",
                    format!("body name `{}` is used twice", b.name),
                ));
            }
        }
        let mut elements = Vec::new();
        for (i, s) in spec.suspension.iter().enumerate() {
            let e = element(i, s, &bodies)?;
            if s.mirror {
                let mut m = e.clone();
                m.at[1] = -m.at[1];
                m.name = format!("{} (mirror)", e.name);
                elements.push(e);
                elements.push(m);
            } else {
                elements.push(e);
            }
        }
        Ok(Vehicle {
            name: spec.name.clone(),
            description: spec.description.clone(),
            bodies,
            first_wheelset,
            elements,
        })
    }

    /// Number of wheelsets.
    pub fn wheelset_count(&self) -> usize {
        self.bodies.len() - self.first_wheelset
    }

    /// Total mass (kg).
    pub fn mass(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass).sum()
    }
}

fn parse_dofs(
    given: &Option<Vec<String>>,
    default: &[Dof],
    ws: bool,
    name: &str,
) -> Result<Vec<Dof>> {
    let Some(list) = given else {
        return Ok(default.to_vec());
    };
    let mut out = Vec::with_capacity(list.len());
    for s in list {
        let d = Dof::parse(s, ws)
            .ok_or_else(|| Error::input(name, format!("unknown degree of freedom `{s}`")))?;
        if out.contains(&d) {
            return Err(Error::input(name, format!("`{s}` listed twice")));
        }
        out.push(d);
    }
    Ok(out)
}

fn element(i: usize, s: &SuspensionSpec, bodies: &[Body]) -> Result<Element> {
    let p = |f: &str| format!("suspension[{i}].{f}");
    let find = |n: &str| {
        bodies
            .iter()
            .position(|b| b.name == n)
            .ok_or_else(|| Error::input(p("between"), format!("no body or wheelset named `{n}`")))
    };
    let a = find(&s.between[0])?;
    let b = find(&s.between[1])?;
    if a == b {
        return Err(Error::input(
            p("between"),
            "an element needs two different bodies",
        ));
    }
    for &v in &s.at {
        finite(&p("at"), v)?;
    }
    for &v in &s.stiffness {
        non_negative(&p("stiffness"), v)?;
    }
    for &v in &s.rotational {
        non_negative(&p("rotational"), v)?;
    }
    let mut bump_stops = Vec::new();
    for (j, bs) in s.bump_stops.iter().enumerate() {
        let q = |f: &str| format!("suspension[{i}].bump_stops[{j}].{f}");
        let axis = match bs.axis.as_str() {
            "x" => 0,
            "y" => 1,
            "z" => 2,
            other => {
                return Err(Error::input(
                    q("axis"),
                    format!("must be x, y or z, got `{other}`"),
                ));
            }
        };
        non_negative(&q("clearance"), bs.clearance)?;
        positive(&q("stiffness"), bs.stiffness)?;
        bump_stops.push(BumpStop {
            axis,
            clearance: bs.clearance,
            stiffness: bs.stiffness,
        });
    }
    Ok(Element {
        name: if s.name.is_empty() {
            format!("suspension[{i}]")
        } else {
            s.name.clone()
        },
        a,
        b,
        at: s.at,
        stiffness: s.stiffness,
        rotational: s.rotational,
        bump_stops,
    })
}
