#!/usr/bin/env python3
"""Force-deflection rows of the interior foams in interior.toml, and the
static cushion sag that places the seated Hybrid III (cases/common/seat_*.toml).

Column model of the column model after Gibson & Ashby 1997 [D]: a rigid ellipsoid
pressed a depth d into a foam layer of thickness t on a rigid backing carries
F(d) = sigma(d / (2 t)) * A(d): the stress at the mean strain of the crushed
cap (mean crush depth d/2) times the cap's section area. Run it to print the
rows:  python3 derive_interior_characteristics.py
"""
import math


def interp(table, x):
    """Linear interpolation in rows [x, y] (held flat outside)."""
    if x <= table[0][0]:
        return table[0][1]
    for (x0, y0), (x1, y1) in zip(table, table[1:]):
        if x <= x1:
            return y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    return table[-1][1]


def ellipsoid_cap_area(a, b, c, d):
    """Section of an ellipsoid (a, b in the surface plane, c normal to it) at depth d."""
    s = 2.0 * d / c - (d / c) ** 2
    return math.pi * a * b * max(0.0, s)


def sphere_cap_area(r, d):
    """column model after Gibson & Ashby 1997: patch area of a sphere of radius r at depth d."""
    return math.pi * (2.0 * r * d - d * d)


def column_rows(sigma, area, t, depths):
    return [(d, interp(sigma, d / (2.0 * t)) * area(d)) for d in depths]


# Seat-cushion foam of the open sled model: 17 ... 95 kPa at 10 ... 70 %
# volumetric strain, 1.1 MPa at 75 % [V] OR-SLED (foam crush data (ASTM D6817 / EN 13163; seat foam: OpenRadioss Hybrid III models)).
SEAT_FOAM = [(0.0, 0.0), (0.1, 17e3), (0.2, 30e3), (0.3, 44e3), (0.4, 59e3),
             (0.5, 70e3), (0.6, 82e3), (0.7, 95e3), (0.75, 1.1e6)]
CUSHION_T = 0.08  # cushion thickness, m [E]: thin seats of this class (60-100 mm)
BUTTOCKS = (0.12, 0.186, 0.10)  # HIII buttocks ellipsoid (dummies/hybrid3_50m/torso.toml)

# Knee padding: EPP 45 kg/m³, ≈ 0.3 MPa at 25 % strain [R] (foam crush data (ASTM D6817 / EN 13163; seat foam: OpenRadioss Hybrid III models)); shape of
# the generic bead-foam curve of column model after Gibson & Ashby 1997 (sigma/sigma10 against strain), so
# sigma10 = 0.3 MPa / 1.12 (the shape at 25 %) [D].
BEAD_SHAPE = [(0.0, 0.0), (0.02, 0.75), (0.05, 0.92), (0.1, 1.0), (0.2, 1.08), (0.3, 1.16),
              (0.4, 1.27), (0.5, 1.42), (0.6, 1.68), (0.65, 1.95), (0.7, 2.4), (0.75, 3.3),
              (0.8, 5.0)]
EPP_SIGMA10 = 0.3e6 / interp(BEAD_SHAPE, 0.25)
EPP = [(e, s * EPP_SIGMA10) for e, s in BEAD_SHAPE]
PAD_T = 0.05  # knee pad thickness, m: headform tests on vehicle fronts (Mizuno, Yonezawa & Kajzer 2001; Kahane & Tarbet 2006) knee bolster 50-100 mm of crush (the low end)
# HIII knee ellipsoid (0.06, 0.06, 0.05) m, pole along the femur
# (dummies/hybrid3_50m/legs.toml): pole radius of curvature 0.06²/0.05 (column model after Gibson & Ashby 1997);
# a sphere cap of that radius, since the thigh behind the 0.05 m deep knee
# ellipsoid keeps the patch growing.
KNEE_R = 0.06 ** 2 / 0.05

# Pelvis flesh of the dummy (dummies/hybrid3_50m/torso.toml), in series with the cushion.
PELVIS_FLESH = [(0.0, 0.0), (0.01, 800.0), (0.03, 5000.0), (0.06, 30000.0)]
# Seat-borne weight [D]: pelvis 21.1 + lumbar 2.0 + upper torso 16.7 + sternum 0.5
# + neck 1.54 + head 4.54 + arms 8.6 + half the 12 kg of thighs (the knees carry
# the other half to the feet) = 61.0 kg (masses: dummies/hybrid3_50m/*.toml).
SEATED_KG = 21.1 + 2.0 + 16.7 + 0.5 + 1.54 + 4.54 + 8.6 + 6.0


def inverse(rows, f):
    """Deflection at force f on a monotone force-deflection table."""
    return interp([(y, x) for x, y in rows], f)


def main():
    cushion = column_rows(SEAT_FOAM, lambda d: ellipsoid_cap_area(*BUTTOCKS, d), CUSHION_T, [0.005, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07])
    print("seat_foam (buttocks on a", CUSHION_T, "m cushion):")
    print("  " + ", ".join(f"[{d:.3f}, {f:.0f}]" for d, f in cushion))
    r = KNEE_R
    pad = column_rows(EPP, lambda d: sphere_cap_area(KNEE_R, d), PAD_T, [0.005, 0.01, 0.02, 0.03, 0.04, 0.045])
    print(f"interior_padding (knee, pole radius {r:.3f} m, EPP sigma10 {EPP_SIGMA10/1e6:.3f} MPa, t {PAD_T} m):")
    print("  " + ", ".join(f"[{d:.3f}, {f:.0f}]" for d, f in pad))
    w = SEATED_KG * 9.81
    table = [(0.0, 0.0)] + [(round(d, 3), round(f)) for d, f in cushion]
    for k in (0.7, 1.0, 1.3):
        s = inverse(table, k * w) + inverse(PELVIS_FLESH, k * w)
        print(f"sag at {k:.1f} x {w:.0f} N: cushion {inverse(table, k*w)*1000:.1f} mm + flesh {inverse(PELVIS_FLESH, k*w)*1000:.1f} mm = {s*1000:.1f} mm")


if __name__ == "__main__":
    main()
