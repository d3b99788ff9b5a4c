#!/usr/bin/env python3
"""Write crates/curving/src/vehicles/x60.toml and manchester-v1.toml (the TOML files are the
source of truth that is embedded in the crate, this script only avoids hand-typing the
repetitive elements). Every number is explained in the header of the file it goes to."""

WS_INERTIA = "[900.0, 100.0, 900.0]"


def body(name, mass, inertia, x, h):
    return f'[[bodies]]\nname = "{name}"\nmass = {mass}\ninertia = {inertia}\nx = {x:.4f}\ncog_height = {h}\n'


def wheelset(name, mass, inertia, x, r0):
    return (f'[[wheelsets]]\nname = "{name}"\nmass = {mass}\ninertia = {inertia}\nx = {x:.4f}\n'
            f'profile = "S1002"\nnominal_radius = {r0}\nback_to_back = 1.360\n')


def spring(name, a, b, at, k, rot=None, bump=None, mirror=True):
    s = (f'[[suspension]]\nname = "{name}"\nbetween = ["{a}", "{b}"]\n'
         f'at = [{at[0]:.4f}, {at[1]}, {at[2]}]\nstiffness = [{k[0]!r}, {k[1]!r}, {k[2]!r}]\n')
    if rot:
        s += f'rotational = [{float(rot[0])!r}, {float(rot[1])!r}, {float(rot[2])!r}]\n'
    if mirror:
        s += 'mirror = true\n'
    if bump:
        s += f'bump_stops = [{{ axis = "y", clearance = {bump[0]}, stiffness = {float(bump[1])!r} }}]\n'
    return s


def bogie(out, name, xc, half_wb, frame_mass, frame_inertia, primary, r0, ws_names):
    out.append(body(name, frame_mass, frame_inertia, xc, 0.6))
    for wn, sgn in zip(ws_names, (1, -1)):
        out.append(spring(f"primary {wn}", wn, name, (xc + sgn * half_wb, 1.0, r0), primary))


X60_HEADER = '''# x60: the Stockholm commuter EMU of Alfi et al. (the seed paper, section 2): 6 car
# bodies on 7 bogies, 2 end bogies (2.4 m wheelbase) and 5 Jacobs bogies (2.7 m) between
# the cars, average axle load about 150 kN, about 105.7 m over the bodies.
#
# Only those figures are from the paper. Everything else is an ASSUMPTION chosen as
# plausible for a modern articulated EMU (the X60 / Coradia Nordic data are not public):
# * car lengths: end cars 19.85 m, middle cars 16.5 m (2*19.85 + 4*16.5 = 105.7 m);
#   end bogie centres 3.5 m from the car ends; Jacobs bogies at the car joints.
# * masses: end car bodies 32 t, middle 26 t, end bogie frames 3.0 t, Jacobs frames 3.5 t,
#   wheelsets 1.6 t: 214 t in all, i.e. 150 kN per axle on average.
# * inertias: car bodies m(w^2+h^2)/12 about x with w = 3.0 m, h = 3.5 m, m L^2/12 about
#   y and z; frames 2000/1800/3500 kg m^2 (end) and 2500/2200/4500 (Jacobs); wheelsets
#   900 kg m^2 roll/yaw, 100 kg m^2 spin.
# * centre of gravity heights: bodies 1.7 m, frames 0.6 m; wheel radius 0.425 m (850 mm
#   new wheels).
# * primary suspension per axlebox, 1.0 m either side, at axle height: 20 MN/m
#   longitudinal, 5 MN/m lateral, 1.2 MN/m vertical.
# * secondary (air springs) 1.0 m either side at 1.0 m height, 0.4 MN/m vertical and
#   0.15 MN/m longitudinal/lateral per spring; a lateral bump stop after 30 mm (5 MN/m);
#   anti-roll bar 1.0 MN m/rad per bogie. On a Jacobs bogie each air spring is shared by
#   the two car ends: modelled as two half springs, one to each car; the anti-roll bar
#   likewise.
# * articulation between neighbouring cars at the Jacobs bogie centre, 1.2 m above rail:
#   stiff (100 MN/m) in x, y, z, free in rotation.
# Axles are numbered from the front: axle 3 is the leading axle of the first Jacobs
# bogie (the paper's "third axle").
name = "x60"
description = "Stockholm X60 commuter EMU (6 bodies, 7 bogies incl. 5 Jacobs), plausible assumed suspension"
'''


def x60():
    out = [X60_HEADER]
    le, lm, r0 = 19.85, 16.5, 0.425
    joints = [-le]
    for _ in range(4):
        joints.append(joints[-1] - lm)
    ends = [0.0] + joints + [joints[-1] - le]
    cars = []
    for i in range(6):
        front, rear = ends[i], ends[i + 1]
        length = front - rear
        m = 32000.0 if i in (0, 5) else 26000.0
        ixx = m * (3.0**2 + 3.5**2) / 12
        iyy = m * length**2 / 12
        cars.append((f"car{i + 1}", m, f"[{ixx:.4g}, {iyy:.4g}, {iyy:.4g}]", 0.5 * (front + rear)))
    for c in cars:
        out.append(body(c[0], c[1], c[2], c[3], 1.7))
    bogies = [("bogie1", -3.5, 1.2, 3000.0, "[2000.0, 1800.0, 3500.0]")]
    for j, xj in enumerate(joints):
        bogies.append((f"bogie{j + 2}", xj, 1.35, 3500.0, "[2500.0, 2200.0, 4500.0]"))
    bogies.append(("bogie7", ends[-1] + 3.5, 1.2, 3000.0, "[2000.0, 1800.0, 3500.0]"))
    wsn = 0
    ws_out = []
    for name, xc, hw, fm, fi in bogies:
        names = [f"ws{wsn + 1}", f"ws{wsn + 2}"]
        ws_out.append(wheelset(names[0], 1600.0, WS_INERTIA, xc + hw, r0))
        ws_out.append(wheelset(names[1], 1600.0, WS_INERTIA, xc - hw, r0))
        wsn += 2
        bogie(out, name, xc, hw, fm, fi, (20e6, 5e6, 1.2e6), r0, names)
    out.extend(ws_out)
    air = (0.15e6, 0.15e6, 0.4e6)
    half = tuple(k / 2 for k in air)
    out.append(spring("secondary bogie1", "bogie1", "car1", (-3.5, 1.0, 1.0), air, (0.5e6, 0, 0), (0.030, 5e6)))
    for j, xj in enumerate(joints):
        b = f"bogie{j + 2}"
        for car in (f"car{j + 1}", f"car{j + 2}"):
            out.append(spring(f"secondary {b} {car}", b, car, (xj, 1.0, 1.0), half, (0.25e6, 0, 0), (0.030, 2.5e6)))
        out.append(spring(f"articulation car{j + 1}-car{j + 2}", f"car{j + 1}", f"car{j + 2}", (xj, 0.0, 1.2),
                          (1e8, 1e8, 1e8), mirror=False))
    out.append(spring("secondary bogie7", "bogie7", "car6", (ends[-1] + 3.5, 1.0, 1.0), air, (0.5e6, 0, 0), (0.030, 5e6)))
    return "\n".join(out)


MANCHESTER_HEADER = '''# manchester-v1: passenger vehicle 1 of the Manchester benchmarks (Iwnicki, "The
# Manchester Benchmarks for Rail Vehicle Simulation", Vehicle System Dynamics 30, 1998).
# From the benchmark (as quoted in issue 4): body 32 000 kg, bogie frame 2615 kg, wheelset
# 1813 kg, wheelbase 2.56 m, bogie centres 19 m, wheel radius 0.46 m; primary per axlebox
# 31.391 MN/m longitudinal, 3.884 MN/m lateral, 1.22 MN/m vertical; secondary per side
# 430 kN/m vertical and 160 kN/m lateral/longitudinal; anti-roll bar 940 kN m/rad; lateral
# bump stop after 25 mm.
# Recalled benchmark values, not re-checked against the paper here: inertias (body
# 56.8e3 / 1970e3 / 1970e3 kg m^2, frame 1722 / 1476 / 3067, wheelset 1120 / 112 / 1120),
# centre of gravity heights (body 2.0 m, frame 0.6 m).
# ASSUMPTIONS: primary springs 1.0 m either side at axle height; secondary springs 1.0 m
# either side at 0.9 m height; bump stop stiffness 5 MN/m beyond the 25 mm clearance
# (the benchmark's bump stop is non-linear).
name = "manchester-v1"
description = "Manchester benchmark passenger vehicle 1 (Iwnicki 1998)"
'''


def manchester():
    out = [MANCHESTER_HEADER]
    out.append(body("body", 32000.0, "[56.8e3, 1970e3, 1970e3]", 0.0, 2.0))
    ws = []
    for i, xc in enumerate((9.5, -9.5)):
        b = f"bogie{i + 1}"
        names = [f"ws{2 * i + 1}", f"ws{2 * i + 2}"]
        out.append(body(b, 2615.0, "[1722.0, 1476.0, 3067.0]", xc, 0.6))
        for wn, sgn in zip(names, (1, -1)):
            ws.append(wheelset(wn, 1813.0, "[1120.0, 112.0, 1120.0]", xc + sgn * 1.28, 0.46))
            out.append(spring(f"primary {wn}", wn, b, (xc + sgn * 1.28, 1.0, 0.46), (31.391e6, 3.884e6, 1.22e6)))
        out.append(spring(f"secondary {b}", b, "body", (xc, 1.0, 0.9), (160e3, 160e3, 430e3), (470e3, 0, 0), (0.025, 5e6)))
    out.extend(ws)
    return "\n".join(out)


if __name__ == "__main__":
    from pathlib import Path

    out = Path(__file__).resolve().parents[1] / "crates" / "curving" / "src" / "vehicles"
    (out / "x60.toml").write_text(x60())
    (out / "manchester-v1.toml").write_text(manchester())
