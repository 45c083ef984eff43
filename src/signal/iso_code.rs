//! ISO/TS 13499 channel codes: 16 characters naming what a channel measures
//! — test object (1), position (1), main location (4), three fine locations
//! (2 each), physical dimension (2), direction (1) and filter class (1),
//! e.g. `11HEAD0000H3ACXA` (vehicle 1, front left, head, Hybrid III 50th,
//! acceleration, x, CFC 1000).
//!
//! Parsing checks the characters and the components whose value lists are
//! short and fixed: test object, physical dimension, direction and filter
//! class. Locations are free to name any body region or part, so they are
//! only checked to be letters or digits.

use std::fmt;

/// Test objects: vehicles 0–9, fixed barrier, component, dummy, linear
/// impactor, mobile barrier, pendulum, sled, test rig.
const TEST_OBJECTS: &str = "0123456789BCDHMPST";
/// Directions: undefined, resultant, x, y, z, and the numbered local axes.
const DIRECTIONS: &str = "0RXYZ123";
/// Filter classes: unfiltered, FIR 100, combined classes, CFC 1000/600/180/60
/// (A–D, E–H), CFC 20, prefiltered, special, video, constant.
const FILTER_CLASSES: &str = "0123ABCDEFGHLPQSVX";
/// Physical dimensions (`1?` and `2?` are laboratory- and customer-specific).
const DIMENSIONS: [&str; 45] = [
    "00", "AA", "AC", "AD", "AN", "AR", "AV", "CH", "CU", "DC", "DS", "DV", "EC", "EN", "EV", "FO",
    "FR", "HU", "IL", "IM", "JE", "LE", "LF", "LI", "LU", "MA", "MF", "MO", "PO", "PR", "QU", "RE",
    "SA", "SE", "SP", "SR", "ST", "TE", "TI", "VA", "VD", "VE", "VF", "VO", "VU",
];

/// Why a text is not an ISO/TS 13499 channel code.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("'{code}' is not an ISO/TS 13499 channel code: {reason}")]
pub struct IsoCodeError {
    /// The text given.
    pub code: String,
    /// What is wrong with it.
    pub reason: String,
}

/// A checked 16-character ISO/TS 13499 channel code (upper case).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct IsoCode([u8; 16]);

impl IsoCode {
    /// Parses `text` (case-insensitive; surrounding blanks ignored).
    pub fn parse(text: &str) -> Result<Self, IsoCodeError> {
        let t = text.trim();
        let fail = |reason: String| IsoCodeError {
            code: t.to_string(),
            reason,
        };
        if t.len() != 16 || !t.bytes().all(|b| b.is_ascii_alphanumeric()) {
            return Err(fail(format!(
                "needs 16 letters or digits, has {} characters",
                t.chars().count()
            )));
        }
        let mut bytes = [0u8; 16];
        bytes.copy_from_slice(t.to_ascii_uppercase().as_bytes());
        let code = IsoCode(bytes);
        let check = |set: &str, c: char, what: &str| match set.contains(c) {
            true => Ok(()),
            false => Err(fail(format!("unknown {what} '{c}'"))),
        };
        check(TEST_OBJECTS, code.test_object(), "test object")?;
        check(DIRECTIONS, code.direction(), "direction")?;
        check(FILTER_CLASSES, code.filter_class(), "filter class")?;
        let d = code.dimension();
        if !(DIMENSIONS.contains(&d) || d.starts_with('1') || d.starts_with('2')) {
            return Err(fail(format!("unknown physical dimension '{d}'")));
        }
        Ok(code)
    }

    /// The code as text.
    pub fn as_str(&self) -> &str {
        // Only ASCII letters and digits are ever stored.
        std::str::from_utf8(&self.0).unwrap_or_default()
    }

    /// Test object (character 1).
    pub fn test_object(&self) -> char {
        self.0[0] as char
    }

    /// Physical dimension (characters 13–14), e.g. `AC`.
    pub fn dimension(&self) -> &str {
        &self.as_str()[12..14]
    }

    /// Direction (character 15).
    pub fn direction(&self) -> char {
        self.0[14] as char
    }

    /// Filter class (character 16).
    pub fn filter_class(&self) -> char {
        self.0[15] as char
    }

    /// The same code with another direction.
    pub fn with_direction(self, direction: char) -> Self {
        self.with(14, direction)
    }

    /// The same code with another filter class.
    pub fn with_filter_class(self, class: char) -> Self {
        self.with(15, class)
    }

    fn with(mut self, at: usize, c: char) -> Self {
        debug_assert!(c.is_ascii_alphanumeric());
        self.0[at] = c.to_ascii_uppercase() as u8;
        self
    }
}

impl fmt::Display for IsoCode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A channel-code pattern: 16 characters, each a letter, a digit or `?`
/// (any one character), e.g. `11HEAD0000??AC?A`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct IsoPattern([u8; 16]);

impl IsoPattern {
    /// Parses `text` (case-insensitive; surrounding blanks ignored). A
    /// pattern without `?` must also be a valid code ([`IsoCode::parse`]).
    pub fn parse(text: &str) -> Result<Self, IsoCodeError> {
        let t = text.trim();
        let ok = |b: u8| b.is_ascii_alphanumeric() || b == b'?';
        if t.len() != 16 || !t.bytes().all(ok) {
            return Err(IsoCodeError {
                code: t.to_string(),
                reason: format!(
                    "a code or pattern needs 16 letters, digits or '?', has {} characters",
                    t.chars().count()
                ),
            });
        }
        if !t.contains('?') {
            IsoCode::parse(t)?;
        }
        let mut bytes = [0u8; 16];
        bytes.copy_from_slice(t.to_ascii_uppercase().as_bytes());
        Ok(IsoPattern(bytes))
    }

    /// True when `code` has this pattern's character wherever it has no `?`.
    pub fn matches(&self, code: &IsoCode) -> bool {
        self.0.iter().zip(code.0).all(|(&p, c)| p == b'?' || p == c)
    }
}

impl fmt::Display for IsoPattern {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // Only ASCII letters, digits and '?' are ever stored.
        f.write_str(std::str::from_utf8(&self.0).unwrap_or_default())
    }
}

/// What the filter-class letter of a code says about a channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FilterState {
    /// `0` unfiltered, or `P` prefiltered above CFC 1000 (anti-aliasing
    /// only): the criterion's CFC is still to be applied.
    Raw,
    /// `A`–`D`: already filtered at CFC 1000, 600, 180 or 60.
    Filtered(crate::signal::Cfc),
    /// Any other class (FIR, combined, special, video, constant): not a
    /// class a criterion can start from.
    Other,
}

impl IsoCode {
    /// The state its filter-class letter declares (ISO/TS 13499: `A` CFC
    /// 1000, `B` 600, `C` 180, `D` 60, `0` none, `P` prefiltered).
    pub fn filter_state(&self) -> FilterState {
        use crate::signal::Cfc;
        match self.filter_class() {
            '0' | 'P' => FilterState::Raw,
            'A' => FilterState::Filtered(Cfc::C1000),
            'B' => FilterState::Filtered(Cfc::C600),
            'C' => FilterState::Filtered(Cfc::C180),
            'D' => FilterState::Filtered(Cfc::C60),
            _ => FilterState::Other,
        }
    }
}
