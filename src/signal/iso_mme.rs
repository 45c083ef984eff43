//! Reading an ISO-MME test folder (ISO/TS 13499 "Multimedia exchange"), the
//! format crash-test data is exchanged in.
//!
//! Layout: `<folder>/<test>.mme` (test header), `<folder>/Channel/<test>.chn`
//! (channel index: `Number of channels :N`, `Name of channel 001 :CODE / text`)
//! and one file per channel, `<folder>/Channel/<test>.001` …, each a header of
//! `Field name :value` lines (`Channel code`, `Unit`, `Time of first sample`,
//! `Sampling interval`, `Number of samples`) followed by one value per line
//! (implicit time axis t0 + k·dt). Channels are selected by their 16-character
//! ISO code, e.g. `11HEAD0000H3ACXA`; every code of the index is checked
//! ([`IsoCode::parse`]), and so are each channel file's own code and sample
//! count.

use super::iso_code::{IsoCode, IsoPattern};
use super::{Signal, SignalError};
use std::path::{Path, PathBuf};

/// An opened ISO-MME folder: test header and channel index.
#[derive(Debug, Clone)]
pub struct IsoMmeTest {
    dir: PathBuf,
    /// `(field, value)` pairs of the `.mme` test header, in file order.
    pub info: Vec<(String, String)>,
    channels: Vec<(IsoCode, PathBuf)>,
}

impl IsoMmeTest {
    /// Opens a test: `path` is its folder (the first `.mme` file in it is
    /// the header) or its `.mme` file; reads the header and the
    /// `Channel/*.chn` index.
    pub fn open(path: &Path) -> Result<Self, SignalError> {
        let is_mme = path.is_file()
            && path
                .extension()
                .is_some_and(|x| x.eq_ignore_ascii_case("mme"));
        let (dir, mme) = match is_mme {
            true => (path.parent().unwrap_or(Path::new(".")), path.to_path_buf()),
            false => (path, find_with_extension(path, "mme")?),
        };
        let info = header_fields(&read_text(&mme)?).0;
        let channel_dir = ["Channel", "CHANNEL", "channel"]
            .iter()
            .map(|d| dir.join(d))
            .find(|d| d.is_dir())
            .ok_or_else(|| io_error(dir, "no Channel sub-folder"))?;
        let chn = find_with_extension(&channel_dir, "chn")?;
        let (index, _) = header_fields(&read_text(&chn)?);
        let count_text = field(&index, "Number of channels", &chn)?;
        let count: usize = count_text
            .parse()
            .map_err(|_| header_error(&chn, "Number of channels", count_text))?;
        let stem = chn
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        let channels = (1..=count)
            .map(|i| {
                let name = format!("Name of channel {i:03}");
                let entry = field(&index, &name, &chn)?;
                let code = entry.split('/').next().unwrap_or_default();
                let code = IsoCode::parse(code).map_err(|e| SignalError::Header {
                    path: chn.display().to_string(),
                    field: name.clone(),
                    message: e.to_string(),
                })?;
                Ok((code, channel_dir.join(format!("{stem}.{i:03}"))))
            })
            .collect::<Result<_, SignalError>>()?;
        Ok(Self {
            dir: dir.to_path_buf(),
            info,
            channels,
        })
    }

    /// The folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Channel codes in index order.
    pub fn codes(&self) -> impl Iterator<Item = &str> {
        self.channels.iter().map(|(c, _)| c.as_str())
    }

    /// The codes of the index that `pattern` matches, in index order; an
    /// error when there are none.
    pub fn select(&self, pattern: &IsoPattern) -> Result<Vec<IsoCode>, SignalError> {
        let found: Vec<IsoCode> = self
            .channels
            .iter()
            .map(|(c, _)| *c)
            .filter(|c| pattern.matches(c))
            .collect();
        if found.is_empty() {
            return Err(SignalError::NoMatch {
                path: self.dir.display().to_string(),
                pattern: pattern.to_string(),
                available: self.codes().collect::<Vec<_>>().join(", "),
            });
        }
        Ok(found)
    }

    /// The channel with ISO code `code` and its unit (the `Unit` header field).
    pub fn channel(&self, code: &str) -> Result<(Signal, Option<String>), SignalError> {
        let path = self
            .channels
            .iter()
            .find(|(c, _)| c.as_str().eq_ignore_ascii_case(code.trim()))
            .map(|(_, p)| p)
            .ok_or_else(|| SignalError::MissingColumn {
                path: self.dir.display().to_string(),
                name: code.to_string(),
                available: self.codes().collect::<Vec<_>>().join(", "),
            })?;
        let in_channel = |message: String| SignalError::ChannelFile {
            path: path.display().to_string(),
            code: code.trim().to_ascii_uppercase(),
            message,
        };
        let text = std::fs::read(path)
            .map(|b| String::from_utf8_lossy(&b).into_owned())
            .map_err(|e| in_channel(format!("cannot read: {e}")))?;
        let (fields, data_start) = header_fields(&text);
        let number = |name: &str| -> Result<f64, SignalError> {
            let v = field(&fields, name, path)?;
            v.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| header_error(path, name, v))
        };
        let own = field(&fields, "Channel code", path)?;
        if !own.eq_ignore_ascii_case(code.trim()) {
            return Err(in_channel(format!("the file's 'Channel code' is '{own}'")));
        }
        let t0 = number("Time of first sample")?;
        let dt = number("Sampling interval")?;
        if dt <= 0.0 {
            return Err(header_error(path, "Sampling interval", &dt.to_string()));
        }
        let values = text
            .lines()
            .enumerate()
            .skip(data_start)
            .filter(|(_, l)| !l.trim().is_empty())
            .map(|(i, l)| {
                l.trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| SignalError::NotANumber {
                        path: path.display().to_string(),
                        line: i as u64 + 1,
                        column: code.to_string(),
                        value: l.trim().to_string(),
                    })
            })
            .collect::<Result<Vec<f64>, _>>()?;
        if let Some(n) = fields.iter().find(|(k, _)| k == "Number of samples") {
            if n.1.parse::<usize>().ok() != Some(values.len()) {
                return Err(in_channel(format!(
                    "'Number of samples' is '{}' but the file holds {} values",
                    n.1,
                    values.len()
                )));
            }
        }
        let unit = fields
            .iter()
            .find(|(k, _)| k == "Unit")
            .map(|(_, u)| u.clone());
        Ok((Signal::new(t0, dt, values), unit))
    }
}

/// `Field :value` lines up to the first line without a colon, and that line's index.
fn header_fields(text: &str) -> (Vec<(String, String)>, usize) {
    let mut fields = Vec::new();
    for (i, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        match line.split_once(':') {
            Some((k, v)) => fields.push((k.trim().to_string(), v.trim().to_string())),
            None => return (fields, i),
        }
    }
    let n = text.lines().count();
    (fields, n)
}

fn field<'a>(
    fields: &'a [(String, String)],
    name: &str,
    path: &Path,
) -> Result<&'a str, SignalError> {
    fields
        .iter()
        .find(|(k, _)| k.eq_ignore_ascii_case(name))
        .map(|(_, v)| v.as_str())
        .ok_or_else(|| SignalError::Header {
            path: path.display().to_string(),
            field: name.to_string(),
            message: "missing".to_string(),
        })
}

fn header_error(path: &Path, field: &str, value: &str) -> SignalError {
    SignalError::Header {
        path: path.display().to_string(),
        field: field.to_string(),
        message: format!("'{value}' is not valid"),
    }
}

fn io_error(path: &Path, message: &str) -> SignalError {
    SignalError::Io {
        path: path.display().to_string(),
        message: message.to_string(),
    }
}

fn read_text(path: &Path) -> Result<String, SignalError> {
    std::fs::read(path)
        .map(|b| String::from_utf8_lossy(&b).into_owned())
        .map_err(|e| io_error(path, &e.to_string()))
}

/// The alphabetically first file in `dir` with extension `ext` (case-insensitive).
fn find_with_extension(dir: &Path, ext: &str) -> Result<PathBuf, SignalError> {
    let entries = std::fs::read_dir(dir).map_err(|e| io_error(dir, &e.to_string()))?;
    let mut found: Vec<PathBuf> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x.eq_ignore_ascii_case(ext)))
        .collect();
    found.sort();
    found
        .into_iter()
        .next()
        .ok_or_else(|| io_error(dir, &format!("no .{ext} file")))
}
