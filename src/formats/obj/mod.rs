//! Wavefront OBJ models with their MTL materials, loaded into the meshes the renderer draws.
//!
//! tobj does the parsing (triangulated, one index per vertex so that each vertex has one position,
//! normal and uv); this module owns what the project adds on top: one [`Mesh`] per (object,
//! material) group with the tangent frames of docs/architecture.md (section 5), errors that name
//! the file and line, and leniency where real files are sloppy. A missing MTL file or texture is a
//! warning, not an error, because the geometry is still worth drawing with a neutral material; a
//! file that cannot be read as OBJ is an error. Nothing here panics on malformed input (see `scan`
//! for the one tobj panic we guard against, and the catch-all below for any other).
//!
//! Conventions: OBJ texture coordinates are OpenGL's (v = 0 at the bottom row of the image); ours
//! are Vulkan's (v = 0 at the top row), so every `vt` is flipped `v -> 1 - v` on load. Faces keep
//! the file's winding (OBJ faces are counter-clockwise seen from the front, as ours are).

mod mtl;
mod scan;
#[cfg(test)]
mod tests;

use crate::geometry::tangents::{generate_normals, generate_tangents};
use crate::model::imported::LoadStats;
use crate::model::imported::ObjMaterial;
use crate::model::imported::ObjMesh;
use crate::model::imported::ObjScene;
use crate::model::mesh::{Mesh, Vertex};
use std::cell::RefCell;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Why an OBJ file could not be loaded. Every message names the file, and the line where it is known.
#[derive(Debug, thiserror::Error)]
pub enum ObjError {
    #[error("{}: cannot read: {error}", path.display())]
    Read {
        path: PathBuf,
        error: std::io::Error,
    },
    #[error("{}:{line}: not UTF-8 text", path.display())]
    NotText { path: PathBuf, line: usize },
    /// tobj's own message (e.g. "position parse error").
    #[error("{}: {message}", located(path, *line))]
    Parse {
        path: PathBuf,
        line: Option<usize>,
        message: String,
    },
    #[error("{}:{line}: {kind} index {index} is out of range ({count} defined above this line)", path.display())]
    IndexOutOfRange {
        path: PathBuf,
        line: usize,
        kind: &'static str,
        index: i64,
        count: usize,
    },
    #[error("{}: a coordinate is not a finite number", located(path, *line))]
    NotFinite { path: PathBuf, line: Option<usize> },
    #[error("{}: no faces", path.display())]
    NoFaces { path: PathBuf },
}

/// `path:line`, or `path` alone.
fn located(path: &Path, line: Option<usize>) -> String {
    match line {
        Some(line) => format!("{}:{line}", path.display()),
        None => path.display().to_string(),
    }
}

/// tobj's settings: triangles only (quads and polygons are fanned from their first corner, which
/// keeps their winding), one index per vertex, no points or lines (they are not surfaces). Spelled
/// out, though tobj's `GPU_LOAD_OPTIONS` are the same, because the rest of this module relies on them.
/// The update fills the fields of tobj's optional features, which another crate may switch on.
#[allow(clippy::needless_update)]
const OPTIONS: tobj::LoadOptions = tobj::LoadOptions {
    triangulate: true,
    single_index: true,
    ignore_points: true,
    ignore_lines: true,
    ..tobj::GPU_LOAD_OPTIONS
};

/// Loads `path` and the MTL files it names (relative to its folder).
pub fn load_obj(path: &Path) -> Result<ObjScene, ObjError> {
    let start = Instant::now();
    let owned = || path.to_path_buf();
    let bytes = std::fs::read(path).map_err(|error| ObjError::Read {
        path: owned(),
        error,
    })?;
    let text = std::str::from_utf8(&bytes).map_err(|e| ObjError::NotText {
        path: owned(),
        line: scan::line_of(&bytes, e.valid_up_to()),
    })?;
    let Parsed {
        models,
        materials,
        mut warnings,
    } = parse(path, text)?;
    let groups = group(&models, materials.len(), path, &mut warnings);
    if groups
        .iter()
        .all(|g| g.parts.iter().all(|p| p.mesh.indices.is_empty()))
    {
        return Err(ObjError::NoFaces { path: owned() });
    }
    if !groups.iter().all(Group::is_finite) {
        return Err(ObjError::NotFinite {
            path: owned(),
            line: scan::first_not_finite(text),
        });
    }
    let parse_seconds = start.elapsed().as_secs_f64();

    let start = Instant::now();
    let meshes: Vec<ObjMesh> = groups.into_iter().filter_map(Group::finish).collect();
    let tangent_seconds = start.elapsed().as_secs_f64();

    let mut seen = std::collections::HashSet::new();
    warnings.retain(|w| seen.insert(w.clone()));
    let stats = LoadStats {
        parse_seconds,
        tangent_seconds,
        triangles: meshes.iter().map(|m| m.mesh.triangle_count()).sum(),
        vertices: meshes.iter().map(|m| m.mesh.vertices.len()).sum(),
    };
    Ok(ObjScene {
        bounds: bounds(&meshes),
        meshes,
        materials,
        warnings,
        stats,
    })
}

/// What [`parse`] reads: tobj's models, the materials of the libraries the file names, and the
/// warnings so far.
struct Parsed {
    models: Vec<tobj::Model>,
    materials: Vec<ObjMaterial>,
    warnings: Vec<String>,
}

/// Reads `text`, the contents of `path`, with tobj.
fn parse(path: &Path, text: &str) -> Result<Parsed, ObjError> {
    let scanned = scan::scan(text).map_err(|bad| {
        // Report the earlier error if tobj cannot read the lines above the bad index (a malformed
        // `v` line, which tobj does not count, is often why the index is out of range).
        syntax_error(path, &text[..bad.offset]).unwrap_or(ObjError::IndexOutOfRange {
            path: path.to_path_buf(),
            line: bad.line,
            kind: bad.kind,
            index: bad.index,
            count: bad.count,
        })
    })?;

    let libraries = RefCell::new(mtl::Libraries::default());
    // The scan removed the one panic we know of in tobj; this catches any we do not.
    let parsed = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        tobj::load_obj_buf(&mut text.as_bytes(), &OPTIONS, |name| {
            libraries.borrow_mut().load(path, name)
        })
    }));
    let (models, tobj_materials) = match parsed {
        Ok(Ok(parsed)) => parsed,
        Ok(Err(e)) => {
            return Err(syntax_error(path, text).unwrap_or(ObjError::Parse {
                path: path.to_path_buf(),
                line: None,
                message: e.to_string(),
            }))
        }
        Err(_) => {
            return Err(ObjError::Parse {
                path: path.to_path_buf(),
                line: None,
                message: "the OBJ parser failed on a malformed line".into(),
            })
        }
    };
    let mut libraries = libraries.into_inner();
    // Our library loader never fails, so tobj has no MTL error to report here.
    let materials = libraries.convert(&tobj_materials.unwrap_or_default());
    let mut warnings = libraries.warnings;
    for (name, line) in &scanned.materials_used {
        if !materials.iter().any(|m| &m.name == name) {
            warnings.push(format!(
                "{}:{line}: usemtl `{name}`: no loaded MTL file defines it; its faces use the model's material (neutral unless the scene names one)",
                path.display()
            ));
        }
    }
    Ok(Parsed {
        models,
        materials,
        warnings,
    })
}

/// tobj's error on `text`, read without material libraries, at the line where it starts; `None` if
/// tobj reads it. Only for text whose face indices [`scan::scan`] has checked.
fn syntax_error(path: &Path, text: &str) -> Option<ObjError> {
    let parse =
        |text: &str| tobj::load_obj_buf(&mut text.as_bytes(), &OPTIONS, |_| Ok(Default::default()));
    let error = parse(text).err()?;
    Some(ObjError::Parse {
        path: path.to_path_buf(),
        line: scan::first_failing_line(text, |prefix| parse(prefix).is_err()),
        message: error.to_string(),
    })
}

/// One (object, material) group: the tobj models that make it, before normals and tangents.
struct Group {
    name: String,
    material: Option<usize>,
    parts: Vec<Part>,
}

/// One tobj model's triangles, and whether the file gave their normals.
struct Part {
    mesh: Mesh,
    has_normals: bool,
}

impl Group {
    fn is_finite(&self) -> bool {
        let vertex_ok = |v: &Vertex| {
            v.position
                .iter()
                .chain(&v.normal)
                .chain(&v.uv)
                .all(|x| x.is_finite())
        };
        self.parts
            .iter()
            .all(|p| p.mesh.vertices.iter().all(vertex_ok))
    }

    /// Generates what the file left out (normals) and the tangent frames; `None` if it has no faces.
    fn finish(self) -> Option<ObjMesh> {
        let mut mesh = Mesh::default();
        for mut part in self.parts {
            if !part.has_normals {
                generate_normals(&mut part.mesh);
            }
            let base = mesh.vertices.len() as u32;
            mesh.vertices.extend(part.mesh.vertices);
            mesh.indices
                .extend(part.mesh.indices.iter().map(|i| base + i));
        }
        if mesh.indices.is_empty() {
            return None;
        }
        generate_tangents(&mut mesh);
        Some(ObjMesh {
            mesh,
            material: self.material,
            name: self.name,
        })
    }
}

/// Sorts tobj's models (it starts a new one at each `o`, `g` and material change) into one group per
/// (name, material), in first-appearance order.
fn group(
    models: &[tobj::Model],
    material_count: usize,
    path: &Path,
    warnings: &mut Vec<String>,
) -> Vec<Group> {
    let mut groups: Vec<Group> = Vec::new();
    let mut index: HashMap<(&str, Option<usize>), usize> = HashMap::new();
    for model in models {
        let material = model.mesh.material_id.filter(|&m| m < material_count);
        let at = *index.entry((&model.name, material)).or_insert_with(|| {
            groups.push(Group {
                name: model.name.clone(),
                material,
                parts: Vec::new(),
            });
            groups.len() - 1
        });
        let object = format!("{}: object `{}`", path.display(), model.name);
        groups[at].parts.push(part(&model.mesh, &object, warnings));
    }
    groups
}

/// Interleaves one tobj mesh. tobj leaves an attribute array short when only some corners name
/// that attribute; such an array does not line up with the positions and is dropped, with a warning.
fn part(m: &tobj::Mesh, object: &str, warnings: &mut Vec<String>) -> Part {
    let count = m.positions.len() / 3;
    let has_uvs = m.texcoords.len() == 2 * count;
    let has_normals = m.normals.len() == 3 * count;
    if count > 0 && !has_uvs {
        warnings.push(format!(
            "{object}: {} texture coordinates; surface detail needs them",
            if m.texcoords.is_empty() {
                "no"
            } else {
                "only some corners have"
            }
        ));
    }
    if !m.normals.is_empty() && !has_normals {
        warnings.push(format!(
            "{object}: only some corners have normals; all are generated"
        ));
    }
    let vertices = (0..count)
        .map(|i| Vertex {
            position: [
                m.positions[3 * i],
                m.positions[3 * i + 1],
                m.positions[3 * i + 2],
            ],
            normal: if has_normals {
                [m.normals[3 * i], m.normals[3 * i + 1], m.normals[3 * i + 2]]
            } else {
                [0.0; 3]
            },
            // OBJ's v grows up the image, ours down it (docs/architecture.md, section 5).
            uv: if has_uvs {
                [m.texcoords[2 * i], 1.0 - m.texcoords[2 * i + 1]]
            } else {
                [0.0; 2]
            },
            ..Vertex::default()
        })
        .collect();
    Part {
        mesh: Mesh {
            vertices,
            indices: m.indices.clone(),
        },
        has_normals,
    }
}

pub(crate) fn bounds(meshes: &[ObjMesh]) -> ([f32; 3], [f32; 3]) {
    let (min, max) = meshes.iter().map(|m| m.mesh.bounds()).fold(
        (glam::Vec3::INFINITY, glam::Vec3::NEG_INFINITY),
        |(min, max), (low, high)| (min.min(low), max.max(high)),
    );
    (min.into(), max.into())
}
