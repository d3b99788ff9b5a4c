use stability::modal::{ModeFamily, ModeType};
use wheelfe::analysis::wheel_modes;
use wheelfe::element::Material;
use wheelfe::table::Damping;
use wheelfe::wheel::WheelGeometry;
fn env(name: &str, default: f64) -> f64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}
#[test]
fn probe() {
    let mut g = WheelGeometry::x60();
    g.rim_thickness = env("RT", g.rim_thickness);
    g.web_thickness_rim = env("WTR", g.web_thickness_rim);
    g.web_thickness_hub = env("WTH", g.web_thickness_hub);
    g.nominal_diameter = env("D", g.nominal_diameter);
    g.web_offset_rim = env("WOR", g.web_offset_rim);
    g.web_offset_hub = env("WOH", g.web_offset_hub);
    g.hub_radius = env("HR", g.hub_radius);
    let a = wheel_modes(
        &g,
        &Material::STEEL,
        (5..=9).collect(),
        8000.0,
        None,
        Damping::default(),
    )
    .unwrap();
    let t = &a.table;
    let mut line = String::new();
    for (i, m) in t.modes.iter().enumerate() {
        if m.family != ModeFamily::Cos {
            continue;
        }
        let s = t.shapes[i][8];
        let k = match m.kind {
            ModeType::Axial => format!("{}", m.nodal_circles),
            ModeType::Radial => "R".into(),
            _ => "C".into(),
        };
        line += &format!(
            "({},{k}){:.0}[uy{:+.2} uz{:+.2} rx{:+.1}] ",
            m.nodal_diameters,
            m.frequency,
            s[1] * 10.0,
            s[2] * 10.0,
            s[3]
        );
    }
    println!("{line}");
}
