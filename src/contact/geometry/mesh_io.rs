//! Reading triangle meshes from OBJ (via `tobj`) and STL (via `stl_io`).

use super::mesh::validate;
use nalgebra::Point3;
use std::path::{Path, PathBuf};

/// What is wrong with a mesh's data, independent of where it came from.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum MeshDataError {
    /// No vertices or no triangles.
    #[error("mesh has no triangles")]
    Empty,
    /// A coordinate is NaN or infinite.
    #[error("vertex {vertex} has a non-finite coordinate")]
    NonFinite {
        /// Zero-based vertex index.
        vertex: usize,
    },
    /// A triangle names a vertex that does not exist.
    #[error("triangle {triangle} uses vertex index {index}, but there are only {count} vertices")]
    IndexOutOfRange {
        /// Zero-based triangle index.
        triangle: usize,
        /// The offending (zero-based) vertex index.
        index: u32,
        /// Number of vertices.
        count: usize,
    },
    /// A triangle has (nearly) zero area.
    #[error("triangle {triangle} is degenerate (zero area or repeated vertex)")]
    Degenerate {
        /// Zero-based triangle index.
        triangle: usize,
    },
    /// A triangle's edges or area overflow (coordinates scaled too far).
    #[error("triangle {triangle}: its size is not finite (coordinates or scale too large)")]
    TooLarge {
        /// Zero-based triangle index.
        triangle: usize,
    },
    /// A triangle repeats another's vertices (it would double the stiffness).
    #[error("triangle {triangle} repeats triangle {first}")]
    Duplicate {
        /// Zero-based index of the repeat.
        triangle: usize,
        /// Zero-based index of the first.
        first: usize,
    },
    /// An edge is shared by more than two triangles.
    #[error(
        "triangle {triangle}: edge {a}-{b} is shared by more than two triangles (non-manifold)"
    )]
    NonManifold {
        /// Zero-based triangle index.
        triangle: usize,
        /// Zero-based vertex indices of the edge.
        a: u32,
        b: u32,
    },
    /// Two neighbours run along their shared edge the same way: one is
    /// wound the other way round, its normal pointing to the other side.
    #[error("triangle {triangle} is wound against its neighbour {other} (their normals point to opposite sides)")]
    Winding {
        /// Zero-based triangle index.
        triangle: usize,
        /// The neighbour it disagrees with.
        other: usize,
    },
}

/// A mesh file that could not be used; the message names the file.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    /// The file could not be opened or read.
    #[error("{}: cannot read mesh file: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The file is not a valid OBJ or STL file.
    #[error("{}: malformed {format} file: {message}", path.display())]
    Malformed {
        /// The file.
        path: PathBuf,
        /// "OBJ" or "STL".
        format: &'static str,
        /// What the parser reported.
        message: String,
    },
    /// The extension is neither `.obj` nor `.stl`.
    #[error("{}: unknown mesh format (expected .obj or .stl)", path.display())]
    UnknownFormat {
        /// The file.
        path: PathBuf,
    },
    /// The file parsed but its mesh is unusable.
    #[error("{}: {source}", path.display())]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        source: MeshDataError,
    },
}

/// Vertices and triangles of a mesh.
type MeshData = (Vec<Point3<f64>>, Vec<[u32; 3]>);

/// Reads an OBJ or STL mesh (chosen by extension, case-insensitive) and
/// validates it as [`super::TriMeshSurface::new`] would. OBJ files are
/// triangulated and all their objects merged; OBJ indices are read as written.
pub fn read_mesh(path: &Path) -> Result<MeshData, MeshError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let (vertices, triangles) = match ext.as_deref() {
        Some("obj") => read_obj(path)?,
        Some("stl") => read_stl(path)?,
        _ => return Err(MeshError::UnknownFormat { path: path.into() }),
    };
    validate(&vertices, &triangles).map_err(|source| MeshError::Invalid {
        path: path.into(),
        source,
    })?;
    Ok((vertices, triangles))
}

fn read_obj(path: &Path) -> Result<MeshData, MeshError> {
    if let Err(source) = std::fs::metadata(path) {
        return Err(MeshError::Io {
            path: path.into(),
            source,
        });
    }
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ..Default::default()
    };
    let (models, _materials) =
        tobj::load_obj(path, &options).map_err(|e| MeshError::Malformed {
            path: path.into(),
            format: "OBJ",
            message: e.to_string(),
        })?;
    let mut vertices = Vec::new();
    let mut triangles = Vec::new();
    for model in models {
        let base = vertices.len() as u32;
        let m = model.mesh;
        vertices.extend(
            m.positions
                .chunks_exact(3)
                .map(|p| Point3::new(p[0], p[1], p[2])),
        );
        triangles.extend(
            m.indices
                .chunks_exact(3)
                .map(|t| [t[0] + base, t[1] + base, t[2] + base]),
        );
    }
    Ok((vertices, triangles))
}

fn read_stl(path: &Path) -> Result<MeshData, MeshError> {
    let mut file = std::fs::File::open(path).map_err(|source| MeshError::Io {
        path: path.into(),
        source,
    })?;
    let mesh = stl_io::read_stl(&mut file).map_err(|e| MeshError::Malformed {
        path: path.into(),
        format: "STL",
        message: e.to_string(),
    })?;
    let vertices = mesh
        .vertices
        .iter()
        .map(|v| Point3::new(f64::from(v[0]), f64::from(v[1]), f64::from(v[2])))
        .collect();
    let triangles = mesh
        .faces
        .iter()
        .map(|f| f.vertices.map(|i| i as u32))
        .collect();
    Ok((vertices, triangles))
}
