#!/usr/bin/env python3
"""Retrofit seat belts for the three-wheeler's four seats, in the belt schema
of the team (lap: 2-point; lap_shoulder: 3-point with a retractor).

Writes <seat>_lap.toml and <seat>_lap_shoulder.toml next to this script for
seat in driver, passenger_left, passenger_centre, passenger_right. The
webbing characteristic is in webbing.toml (each belt file includes it, so a
case takes one belt file). Run it again after changing a number:

    python3 make_belts.py

THE VEHICLE HAS NO BELT ANCHORAGES TODAY (Mukherjee, Mohan & Gawade 2007: a lap and
shoulder belt "needs anchorage structure the vehicle lacks"). The anchor
points below are where a retrofit would put them [E]:
- lap anchors on the seat frames: the driver's on the side rails of his seat
  frame, the passengers' on the bench frame at the cushion-backrest junction,
  0.10 m below the cushion top;
- upper (D-ring) anchors on added steel: for the driver a post bolted to the
  partition frame behind his right shoulder; for the passengers a cross tube
  behind the bench backrest top, bolted to the rear roof hoop's legs. Neither
  exists, and neither is a contact surface in interior.toml: the partition
  post and the cross tube would stand in the passengers' and the driver's
  head paths and need padding of their own.

Geometry rules (UN R14 anchorage geometry):
- lap angle: the side-view line from the seating reference point (the
  H-point; the seats do not adjust) to each lap anchor at LAP_ANGLE to the
  horizontal: FMVSS 210 30-75° [V], UN R14 benches/rear 20-80° [V], front
  seats 30-80° [R] -> 55°, mid-band of all three;
- lap anchors ±LAP_HALF_SPAN from the seat's median plane: FMVSS 210 >= 165 mm
  apart [V], UN R14 L1-L2 >= 350 mm apart and >= 120 mm from the median plane
  [V]: 0.20 m for the driver (0.40 apart), 0.175 m on the bench (0.35 apart,
  the R14 minimum: three seats 0.35 m apart share the anchor between two
  neighbours [E]);
- upper anchor UPPER_RISE above the H-point, >= the 450 mm of UN R14 point C
  [V]; UPPER_SIDE outboard of the median plane (R14 S >= 140 mm [V]); behind
  the back line. R14's FK-plane and J826-template checks (figures not read,
  UN R14 anchorage geometry) were not made.

Dummy points (Hybrid III, dummies/hybrid3_50m/torso.toml; body frames are
parallel to frame V in the seated posture):
- pelvis (origin = H-point): on the front of the buttocks ellipsoid
  (centre (-0.017, 0, 0.014), semi-axes (0.12, 0.186, 0.10)) at y ±0.15,
  z 0.02: x = 0.054, the lap belt low over the pelvis, across the hip joints;
- upper_torso (origin (0.085, 0, 0.270) of the data frame): front-top of the
  thorax ellipsoid (centre (0.033, 0, 0.145), semi-axes (0.118, 0.16, 0.15))
  at x 0.093, y ±0.10: z 0.234, the shoulder belt over the clavicle between
  neck and shoulder pivot;
- sternum (origin at the sternum front plate): (0.02, y, 0), y on the straight
  line from the shoulder point to the inboard pelvis point at the sternum's
  height (0.035 m off the midline towards the shoulder), so the belt loads
  the sternum and hence the chest deflection gauge.
"""
import math
import os

LAP_ANGLE = math.radians(55.0)
LAP_ANCHOR_Z = {"driver": 0.60, "bench": 0.60}  # seat frames 0.08-0.10 m below the cushion tops (0.683, 0.703)
UPPER_RISE = 0.54      # D-ring 0.54 m above the H-point (>= 0.45 m, R14 point C)
UPPER_SIDE = 0.22      # D-ring 0.22 m outboard of the median plane (>= 0.14 m, R14 S)
PELVIS = (0.054, 0.15, 0.02)
SHOULDER = (0.093, 0.10, 0.234)
STERNUM = (0.02, 0.035, 0.0)

# Seats: H-point in frame V (estimate from photographs, Bajaj RE class-4.2, cases/common/seat_*.toml), lap
# half-span, D-ring x (driver: a post in the partition, x 0.84, behind his
# back line 0.863; bench: cross tube at x 0.05, behind the backrest face
# 0.113) [E], and the outboard
# side (+1 left, -1 right): the driver's D-ring on his right as in right-hand
# drive cars [E], the centre passenger's on the left [E].
SEATS = {
    "driver": dict(h=(1.00, 0.0, 0.74), half=0.20, z=LAP_ANCHOR_Z["driver"], ring_x=0.84, side=-1),
    "passenger_left": dict(h=(0.25, 0.35, 0.76), half=0.175, z=LAP_ANCHOR_Z["bench"], ring_x=0.05, side=1),
    "passenger_centre": dict(h=(0.25, 0.0, 0.76), half=0.175, z=LAP_ANCHOR_Z["bench"], ring_x=0.05, side=1),
    "passenger_right": dict(h=(0.25, -0.35, 0.76), half=0.175, z=LAP_ANCHOR_Z["bench"], ring_x=0.05, side=-1),
}

RETRACTOR = ("retractor = { end = \"last\", spring = 5.0, lock_acceleration = 4.41, film_spool = 0.02 }\n"
             "# Emergency-locking retractor at the D-ring end (the webbing from the D-ring\n"
             "# down to the reel is left out [E]): rewind spring 5 N [E]; vehicle-sensitive\n"
             "# lock at 0.45 g = 4.41 m/s² (UN R16, FMVSS 209 / FMVSS 210 / UN R16 [R]); 20 mm film spool after\n"
             "# locking (webbing data (OpenRadioss Hybrid III models; FMVSS 209): 10-40 mm [R]); no load limiter, no pretensioner (a\n"
             "# retrofit basic belt).\n")


def fmt(v):
    return "[" + ", ".join(f"{x:.3f}" for x in v) + "]"


def anchors(seat):
    s = SEATS[seat]
    hx, hy, hz = s["h"]
    x = hx - (hz - s["z"]) / math.tan(LAP_ANGLE)
    out = (x, hy + s["side"] * s["half"], s["z"])
    inb = (x, hy - s["side"] * s["half"], s["z"])
    ring = (s["ring_x"], hy + s["side"] * UPPER_SIDE, hz + UPPER_RISE)
    return out, inb, ring


def header(seat, kind):
    s = SEATS[seat]
    out, inb, ring = anchors(seat)
    side = "left" if s["side"] > 0 else "right"
    lines = [
        f"# Retrofit {kind} belt for the three-wheeler's {seat.replace('_', ' ')} seat (generated by",
        "# make_belts.py, which gives the rules and sources). THE VEHICLE HAS NO BELT",
        "# ANCHORAGES TODAY: these points are where a retrofit would put them [E].",
        f"# H-point {fmt(s['h'])}; lap anchors on the seat frame at x {out[0]:.3f}, z {out[2]:.2f}",
        f"# ({math.degrees(LAP_ANGLE):.0f}° from the H-point, {2 * s['half']:.2f} m apart), outboard on the {side}.",
    ]
    if kind == "lap and shoulder":
        lines.append(f"# D-ring (retrofit upper anchorage) {fmt(ring)}: {UPPER_RISE:.2f} m above the H-point,")
        lines.append(f"# {UPPER_SIDE:.2f} m outboard (UN R14: >= 0.45, >= 0.14 m).")
    lines.append("# One belt per case: webbing.toml would be included twice otherwise.")
    return "\n".join(lines) + "\n\ninclude = [\"webbing.toml\"]\n"


def pelvis_points(seat):
    s = SEATS[seat]
    x, y, z = PELVIS
    return ([x, s["side"] * y, z], [x, -s["side"] * y, z])


def lap(seat):
    out, inb, _ = anchors(seat)
    po, pi = pelvis_points(seat)
    name = f"{seat}_lap"
    return header(seat, "lap") + f"""
[[belt]]
name = "{name}"
characteristic = "webbing"
friction = 0.2                 # dummy - belt (friction of public human-model decks (OpenRadioss Hybrid III models) [V] OR-SLED)
slack = 0.0
points = [
  {{ on = "world", point = {fmt(out)} }},     # outboard anchor, seat frame (frame V)
  {{ on = "pelvis", point = {fmt(po)} }},     # front of the pelvis, outboard (pelvis frame)
  {{ on = "pelvis", point = {fmt(pi)} }},     # front of the pelvis, inboard
  {{ on = "world", point = {fmt(inb)} }},     # buckle, seat frame
]

[[sensor]]
name = "{name}_belt"
kind = "belt"
belt = "{name}"
"""


def lap_shoulder(seat):
    s = SEATS[seat]
    out, inb, ring = anchors(seat)
    po, pi = pelvis_points(seat)
    sh = [SHOULDER[0], s["side"] * SHOULDER[1], SHOULDER[2]]
    st = [STERNUM[0], s["side"] * STERNUM[1], STERNUM[2]]
    name = f"{seat}_lap_shoulder"
    return header(seat, "lap and shoulder") + f"""
[[belt]]
name = "{name}"
characteristic = "webbing"
friction = 0.2                 # dummy - belt and slip ring (friction of public human-model decks (OpenRadioss Hybrid III models) [V] OR-SLED)
slack = 0.0
# One continuous webbing: lap part, through the buckle tongue (it slides),
# then the diagonal up to the D-ring and the retractor.
points = [
  {{ on = "world", point = {fmt(out)} }},        # outboard lap anchor, seat frame (frame V)
  {{ on = "pelvis", point = {fmt(po)} }},        # front of the pelvis, outboard (pelvis frame)
  {{ on = "pelvis", point = {fmt(pi)} }},        # front of the pelvis, inboard
  {{ on = "world", point = {fmt(inb)} }},        # buckle, seat frame
  {{ on = "sternum", point = {fmt(st)} }},       # across the sternum (sternum frame)
  {{ on = "upper_torso", point = {fmt(sh)} }},   # over the outboard clavicle (upper_torso frame)
  {{ on = "world", point = {fmt(ring)} }},       # D-ring, retrofit upper anchorage
]
{RETRACTOR}
[[sensor]]
name = "{name}_belt"
kind = "belt"
belt = "{name}"
"""


WEBBING = """# Seat-belt webbing for the three-wheeler retrofit belts (make_belts.py).
# Sources by the names of docs/references.md.
#
# Loading [D]: the open sled model's webbing shape, F/F(12 %) = 0.15, 0.43,
# 0.62, 0.75, 0.87, 1.0 at 2, 4, 6, 8, 10, 12 % strain (webbing data (OpenRadioss Hybrid III models; FMVSS 209) [V] OR-SLED),
# scaled so that 10 kN falls at 7 % strain, the middle of modern webbing's
# 6-8 % at 10 kN (webbing data (OpenRadioss Hybrid III models; FMVSS 209) [R]): F(12 %) = 10 kN / 0.685 = 14.60 kN, secant
# 143 kN per unit strain at 7 % (webbing data: EA 125-170 kN). Beyond 12 % at the last
# slope to 26.9 kN at 25 %, ≈ the 26.7 kN Type 1 breaking strength (FMVSS 209 / FMVSS 210 / UN R16
# [V] FMVSS-209). Unloading [D]: from 12 % the force reaches zero at 6 % and
# 66 % of the loading energy is lost (webbing data (OpenRadioss Hybrid III models; FMVSS 209) [V] OR-SLED / [D]): the curve
# F(12 %)·((ε - 0.06)/0.06)^1.65 (returns 0.34 of the 969 J/m loading work).
# Rows are [strain (-), force (N)].

[[characteristic]]
name = "webbing"
loading = [[0.0, 0.0], [0.02, 2190.0], [0.04, 6277.0], [0.06, 9051.0], [0.08, 10949.0], [0.10, 12701.0], [0.12, 14599.0], [0.25, 26934.0]]
unloading = [[0.0, 0.0], [0.06, 0.0], [0.07, 759.0], [0.08, 2383.0], [0.09, 4652.0], [0.10, 7478.0], [0.11, 10806.0], [0.12, 14599.0], [0.25, 26934.0]]
damping = 0.0
"""


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "webbing.toml"), "w") as f:
        f.write(WEBBING)
    for seat in SEATS:
        for suffix, text in (("lap", lap(seat)), ("lap_shoulder", lap_shoulder(seat))):
            with open(os.path.join(here, f"{seat}_{suffix}.toml"), "w") as f:
                f.write(text)


if __name__ == "__main__":
    main()
