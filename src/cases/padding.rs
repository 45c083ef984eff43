//! A padding layer a case command adds to a named vehicle surface, as given
//! on the command line (`--padding SURFACE=SCALE[@THICKNESS_MM]`) or varied by
//! a study. The layer goes in series with the surface's structure; its
//! characteristic's table describes one thickness and scales to others by the
//! column model (Gibson & Ashby 1997 [D], `Characteristic::thickness`).

use std::fmt::Write as _;

/// Largest accepted force scale.
pub const MAX_SCALE: f64 = 10.0;
/// Largest accepted thickness, m: more than any trim package (20–100 mm,
/// ASTM D6817 / EN 13163; NHTSA DOT HS-806 537; Mizuno, Yonezawa & Kajzer 2001).
pub const MAX_THICKNESS_M: f64 = 0.2;

/// A padding layer on one surface.
#[derive(Debug, Clone, PartialEq)]
pub struct Padding {
    pub surface: String,
    /// Factor on the padding characteristic's forces (a stiffer or softer foam).
    pub scale: f64,
    /// Layer thickness, m.
    pub thickness_m: f64,
}

impl Padding {
    /// Layer thickness in mm, to the micrometre (0.07 m is 70 mm, not
    /// 70.00000000000001).
    pub fn thickness_mm(&self) -> f64 {
        (self.thickness_m * 1e6).round() / 1e3
    }

    /// Parses `SURFACE=SCALE` or `SURFACE=SCALE@THICKNESS_MM`; without a
    /// thickness the layer is `default_thickness_m` thick.
    pub fn parse(arg: &str, default_thickness_m: f64) -> Result<Self, String> {
        let bad = |why: String| format!("--padding {arg}: {why}");
        let (surface, value) = arg
            .split_once('=')
            .ok_or_else(|| bad("expected SURFACE=SCALE or SURFACE=SCALE@THICKNESS_MM".into()))?;
        let (scale, thickness) = match value.split_once('@') {
            Some((s, t)) => (s, Some(t)),
            None => (value, None),
        };
        let number = |v: &str| {
            v.trim()
                .parse::<f64>()
                .map_err(|_| bad(format!("'{v}' is not a number")))
        };
        Ok(Padding {
            surface: surface.trim().to_string(),
            scale: number(scale)?,
            thickness_m: match thickness {
                Some(t) => number(t)? / 1000.0,
                None => default_thickness_m,
            },
        })
    }

    /// Checks the surface name against `surfaces` and the numbers; the error
    /// is one line naming the argument.
    pub fn check(&self, surfaces: &[&str]) -> Result<(), String> {
        let arg = self.to_string();
        if !surfaces.contains(&self.surface.as_str()) {
            return Err(format!(
                "--padding {arg}: unknown surface '{}' (surfaces: {})",
                self.surface,
                surfaces.join(", ")
            ));
        }
        if !(self.scale.is_finite() && self.scale > 0.0 && self.scale <= MAX_SCALE) {
            return Err(format!(
                "--padding {arg}: the scale must be above 0 and at most {MAX_SCALE}"
            ));
        }
        let t = self.thickness_m;
        if !(t.is_finite() && t > 0.0 && t <= MAX_THICKNESS_M) {
            return Err(format!(
                "--padding {arg}: the thickness must be above 0 and at most {} mm",
                MAX_THICKNESS_M * 1000.0
            ));
        }
        Ok(())
    }

    /// The case-file override putting this layer, of `characteristic`, on its surface.
    pub fn to_override(&self, characteristic: &str) -> String {
        let mut t = String::new();
        let _ = writeln!(
            t,
            "\n[override.surface.{}]\n\
             padding = {{ characteristic = \"{characteristic}\", thickness = {:?}, scale = {:?} }}",
            self.surface, self.thickness_m, self.scale
        );
        t
    }
}

/// The part of a report folder's name that says which padding a case has:
/// `_padded_SURFACE-SCALEx-THICKNESSmm` for each layer, so runs with
/// different padding write to different folders; empty without padding.
pub fn folder_suffix(padding: &[Padding]) -> String {
    padding
        .iter()
        .map(|p| format!("_padded_{}-{}x-{}mm", p.surface, p.scale, p.thickness_mm()))
        .collect()
}

impl std::fmt::Display for Padding {
    /// The command-line form, `SURFACE=SCALE@THICKNESS_MM`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}={}@{}", self.surface, self.scale, self.thickness_mm())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_scale_and_optional_thickness_in_mm() {
        let p = Padding::parse("windshield=0.5", 0.05).unwrap();
        assert_eq!(
            (p.surface.as_str(), p.scale, p.thickness_m),
            ("windshield", 0.5, 0.05)
        );
        let p = Padding::parse("roof_rail=2@30", 0.05).unwrap();
        assert_eq!((p.scale, p.thickness_m), (2.0, 0.03));
        assert!(Padding::parse("roof_rail", 0.05)
            .unwrap_err()
            .contains("expected SURFACE=SCALE"));
        assert!(Padding::parse("roof_rail=x", 0.05)
            .unwrap_err()
            .contains("'x' is not a number"));
    }

    #[test]
    fn folder_names_tell_paddings_apart() {
        let a = Padding::parse("grab_rail=0.5@70", 0.05).unwrap();
        let b = Padding::parse("grab_rail=2", 0.05).unwrap();
        assert_eq!(folder_suffix(&[a.clone()]), "_padded_grab_rail-0.5x-70mm");
        assert_eq!(folder_suffix(&[b.clone()]), "_padded_grab_rail-2x-50mm");
        assert_eq!(
            folder_suffix(&[a, b]),
            "_padded_grab_rail-0.5x-70mm_padded_grab_rail-2x-50mm"
        );
        assert_eq!(folder_suffix(&[]), "");
    }

    #[test]
    fn check_names_the_argument() {
        let p = Padding::parse("bonnet=1", 0.05).unwrap();
        assert!(p
            .check(&["windshield"])
            .unwrap_err()
            .contains("unknown surface 'bonnet'"));
        let p = Padding::parse("windshield=1@500", 0.05).unwrap();
        assert!(p.check(&["windshield"]).unwrap_err().contains("thickness"));
    }
}
