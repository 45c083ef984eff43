//! The error type of the signal layer.

/// Everything that can go wrong while reading, resampling or filtering channels.
/// Messages are one line and name the file, line/column and offending value.
#[derive(Debug, thiserror::Error)]
pub enum SignalError {
    /// The file or folder could not be read.
    #[error("{path}: cannot read: {message}")]
    Io {
        /// File or folder.
        path: String,
        /// Operating-system message.
        message: String,
    },
    /// No header row at all.
    #[error("{path}: empty file (no header row)")]
    EmptyFile {
        /// File.
        path: String,
    },
    /// A header but no data rows (or fewer than two).
    #[error("{path}: {rows} data row(s); at least 2 are needed")]
    TooFewRows {
        /// File.
        path: String,
        /// Data rows found.
        rows: usize,
    },
    /// A field that must be a finite number is not.
    #[error("{path}: line {line}, column '{column}': '{value}' is not a finite number")]
    NotANumber {
        /// File.
        path: String,
        /// 1-based line in the file.
        line: u64,
        /// Column header (or field name).
        column: String,
        /// The text found.
        value: String,
    },
    /// The CSV itself is malformed (e.g. a row with a different number of fields).
    #[error("{path}: line {line}: {message}")]
    Malformed {
        /// File.
        path: String,
        /// 1-based line.
        line: u64,
        /// Parser message.
        message: String,
    },
    /// A requested column or channel does not exist.
    #[error("{path}: no column '{name}' (available: {available})")]
    MissingColumn {
        /// File or folder.
        path: String,
        /// Requested name.
        name: String,
        /// Comma-separated list of what exists.
        available: String,
    },
    /// Time does not increase strictly (a step back or a duplicated instant).
    #[error("{path}: line {line}, column '{column}': time {value} s is not after the previous {previous} s (time must increase strictly)")]
    NonMonotoneTime {
        /// File.
        path: String,
        /// 1-based line.
        line: u64,
        /// Time column header.
        column: String,
        /// Offending time.
        value: f64,
        /// Previous time.
        previous: f64,
    },
    /// Sampling is not uniform and no resampling was asked for.
    #[error("{path}: line {line}, column '{column}': time step {step:.4e} s differs from the median step {dt:.4e} s by more than 1 % (non-uniform sampling; resample first, e.g. --resample {dt:.4e})")]
    NonUniform {
        /// File.
        path: String,
        /// 1-based line where the step ends.
        line: u64,
        /// Time column header.
        column: String,
        /// Offending step.
        step: f64,
        /// Median step of the record.
        dt: f64,
    },
    /// A header field of an ISO-MME file is missing or wrong.
    #[error("{path}: field '{field}': {message}")]
    Header {
        /// File.
        path: String,
        /// Header field name.
        field: String,
        /// What is wrong, with the value.
        message: String,
    },
    /// A unit that cannot be converted to the quantity needed.
    #[error("{path}: column '{column}': unit '{unit}' is not a unit of {quantity}")]
    Unit {
        /// File or folder.
        path: String,
        /// Column.
        column: String,
        /// Unit text found.
        unit: String,
        /// Quantity expected.
        quantity: &'static str,
    },
    /// Times passed to resampling are not strictly increasing.
    #[error("resampling: time at sample {index} ({value} s) is not after the previous one")]
    NotIncreasing {
        /// 0-based sample index.
        index: usize,
        /// Offending time.
        value: f64,
    },
    /// A parameter (sample interval, padding, …) is out of range.
    #[error("{name} = {value} is out of range: {message}")]
    Parameter {
        /// Parameter name.
        name: &'static str,
        /// Value given.
        value: f64,
        /// Allowed range.
        message: &'static str,
    },
    /// A signal is too short for the operation.
    #[error("{samples} samples; {what} needs at least {needed}")]
    TooShort {
        /// Operation.
        what: &'static str,
        /// Samples present.
        samples: usize,
        /// Samples needed.
        needed: usize,
    },
    /// A channel of an ISO-MME test cannot be read or disagrees with its header.
    #[error("{path}: channel {code}: {message}")]
    ChannelFile {
        /// The channel's file.
        path: String,
        /// Its ISO code.
        code: String,
        /// What is wrong.
        message: String,
    },
    /// A channel code or pattern is malformed.
    #[error("{path}: {source}")]
    Code {
        /// File or folder the code was meant for.
        path: String,
        /// What is wrong with it.
        source: super::IsoCodeError,
    },
    /// No channel matches a code pattern.
    #[error("{path}: no channel matches '{pattern}' (channels: {available})")]
    NoMatch {
        /// Folder.
        path: String,
        /// The pattern.
        pattern: String,
        /// Comma-separated codes of the test.
        available: String,
    },
    /// A pattern matches several channels where one is needed.
    #[error("{path}: '{pattern}' matches {count} channels where one is needed: {matches}")]
    Ambiguous {
        /// Folder.
        path: String,
        /// The pattern.
        pattern: String,
        /// How many distinct channels matched.
        count: usize,
        /// Their codes.
        matches: String,
    },
    /// A channel's filter class is neither raw nor a CFC class.
    #[error("{path}: channel {code}: filter class '{class}' is neither raw (0, P) nor a CFC class (A-D)")]
    FilterClass {
        /// Folder.
        path: String,
        /// The channel.
        code: String,
        /// Its filter-class letter.
        class: char,
    },
    /// A unit given for a channel contradicts the unit its header states.
    #[error("{path}: channel '{column}': the unit given, '{given}', contradicts the header's unit '{header}'")]
    UnitConflict {
        /// File or folder.
        path: String,
        /// Channel or column.
        column: String,
        /// Unit given by the caller.
        given: String,
        /// Unit in the header.
        header: String,
    },
    /// A resultant of zero components was asked for.
    #[error("a resultant needs at least one component")]
    NoComponents,
    /// Components of a resultant are on different time grids.
    #[error("components of a resultant are on different time grids")]
    GridMismatch,
}
