//! A glTF file's triangle primitives as meshes (`gltf.rs` loads the file): each primitive's
//! accessors checked to fit their buffers and to hold the types glTF allows, its vertices placed
//! in the model's space, and its tangent frames from the file or from MikkTSpace.

use crate::geometry::tangents::{generate_normals, generate_tangents};
use crate::model::mesh::{Mesh, Vertex, WHITE};
use crate::model::uv_transform::UvTransform;
use glam::{Mat3, Mat4, Vec3};
use std::time::Instant;

/// One triangle primitive as a mesh in the model's space, and the seconds its tangents took.
pub(super) fn primitive_mesh(
    primitive: &gltf::Primitive,
    buffers: &[&[u8]],
    transform: Mat4,
    uv_transform: Option<UvTransform>,
    uv_set: u32,
    at: &str,
) -> Result<(Mesh, f64), String> {
    check_primitive(primitive, buffers, at)?;
    let Attributes {
        positions,
        normals,
        uvs,
        tangents,
        colours,
        mut indices,
    } = read_attributes(primitive, buffers, uv_set, at)?;
    let count = positions.len();
    let normal_matrix = Mat3::from_mat4(transform).inverse().transpose();
    let linear = Mat3::from_mat4(transform);
    let mirrored = linear.determinant() < 0.0;
    let mut vertices: Vec<Vertex> = (0..count)
        .map(|i| {
            let p = transform.transform_point3(Vec3::from(positions[i]));
            let n = normals.as_ref().map_or(Vec3::ZERO, |n| {
                (normal_matrix * Vec3::from(n[i])).normalize_or_zero()
            });
            let uv = uvs.as_ref().map_or([0.0; 2], |t| t[i]);
            Vertex {
                position: p.into(),
                normal: n.into(),
                uv: uv_transform.map_or(uv, |t| t.apply(uv)),
                colour: colours.as_ref().map_or(WHITE, |c| c[i]),
                ..Vertex::default()
            }
        })
        .collect();
    if !vertices
        .iter()
        .all(|v| v.position.iter().chain(&v.uv).all(|x| x.is_finite()))
    {
        return Err(format!(
            "{at}: a position or texture coordinate is not a finite number"
        ));
    }
    if mirrored {
        for t in indices.chunks_exact_mut(3) {
            t.swap(1, 2);
        }
    }
    let mut mesh = Mesh {
        vertices: std::mem::take(&mut vertices),
        indices,
    };
    if normals.is_none() {
        generate_normals(&mut mesh);
    }
    let start = Instant::now();
    tangent_frames(&mut mesh, tangents.as_deref(), linear, mirrored);
    Ok((mesh, start.elapsed().as_secs_f64()))
}

/// Checks a primitive before it is read: triangles, every attribute's accessor inside its buffer
/// and of a type glTF allows, the indices' accessor too and of unsigned integers.
fn check_primitive(primitive: &gltf::Primitive, buffers: &[&[u8]], at: &str) -> Result<(), String> {
    if primitive.mode() != gltf::mesh::Mode::Triangles {
        return Err(format!(
            "{at}: mode {:?} is not supported (triangles only)",
            primitive.mode()
        ));
    }
    for (semantic, accessor) in primitive.attributes() {
        let name = format!("{at}.attributes[\"{}\"]", semantic.to_string());
        check_accessor(&accessor, buffers, &name)?;
        check_type(&semantic, &accessor, &name)?;
    }
    if let Some(indices) = primitive.indices() {
        let name = format!("{at}.indices");
        check_accessor(&indices, buffers, &name)?;
        use gltf::accessor::{DataType::*, Dimensions};
        if indices.dimensions() != Dimensions::Scalar
            || !matches!(indices.data_type(), U8 | U16 | U32)
        {
            return Err(format!(
                "{name} (accessors[{}]): indices must be SCALAR unsigned bytes, shorts or ints, not {:?} {:?}",
                indices.index(),
                indices.dimensions(),
                indices.data_type()
            ));
        }
    }
    Ok(())
}

/// A primitive's vertex attributes as the file holds them (the UV set its material's textures
/// name) and its triangles' indices (the vertices in order where it has none).
struct Attributes {
    positions: Vec<[f32; 3]>,
    normals: Option<Vec<[f32; 3]>>,
    uvs: Option<Vec<[f32; 2]>>,
    tangents: Option<Vec<[f32; 4]>>,
    /// `COLOR_0` as linear RGBA (RGB files get alpha 1).
    colours: Option<Vec<[f32; 4]>>,
    indices: Vec<u32>,
}

/// Reads a checked primitive's attributes and indices, and checks that every attribute has one
/// element per position, the indices make whole triangles, and each names a vertex.
fn read_attributes(
    primitive: &gltf::Primitive,
    buffers: &[&[u8]],
    uv_set: u32,
    at: &str,
) -> Result<Attributes, String> {
    let reader = primitive.reader(|b| buffers.get(b.index()).copied());
    let positions: Vec<[f32; 3]> = reader
        .read_positions()
        .ok_or_else(|| format!("{at}: no POSITION attribute"))?
        .collect();
    let count = positions.len();
    let normals: Option<Vec<[f32; 3]>> = reader.read_normals().map(|n| n.collect());
    let uvs: Option<Vec<[f32; 2]>> = reader
        .read_tex_coords(uv_set)
        .map(|t| t.into_f32().collect());
    let uv_name = format!("TEXCOORD_{uv_set}");
    let tangents: Option<Vec<[f32; 4]>> = reader.read_tangents().map(|t| t.collect());
    let colours: Option<Vec<[f32; 4]>> = reader.read_colors(0).map(|c| c.into_rgba_f32().collect());
    for (what, n) in [
        ("NORMAL", normals.as_ref().map(Vec::len)),
        (uv_name.as_str(), uvs.as_ref().map(Vec::len)),
        ("TANGENT", tangents.as_ref().map(Vec::len)),
        ("COLOR_0", colours.as_ref().map(Vec::len)),
    ] {
        if n.is_some_and(|n| n != count) {
            return Err(format!(
                "{at}: {what} has {} elements, POSITION {count}",
                n.unwrap_or(0)
            ));
        }
    }
    let indices: Vec<u32> = match reader.read_indices() {
        Some(i) => i.into_u32().collect(),
        None => (0..count as u32).collect(),
    };
    if !indices.len().is_multiple_of(3) {
        return Err(format!(
            "{at}: {} indices is not a whole number of triangles",
            indices.len()
        ));
    }
    if let Some(bad) = indices.iter().find(|&&i| i as usize >= count) {
        return Err(format!(
            "{at}.indices: index {bad} is out of range ({count} vertices)"
        ));
    }
    Ok(Attributes {
        positions,
        normals,
        uvs,
        tangents,
        colours,
        indices,
    })
}

/// The mesh's tangent frames: Gram-Schmidt's, then the directions of the file's tangents (`file`,
/// in the model's space under `linear`, their sign flipped under a mirroring transform) or of
/// MikkTSpace where the file has none.
fn tangent_frames(mesh: &mut Mesh, file: Option<&[[f32; 4]]>, linear: Mat3, mirrored: bool) {
    // Gram-Schmidt first: it fills `uv_length` and the fallbacks for degenerate UVs; the file's or
    // MikkTSpace's tangents then replace the directions where they are usable.
    generate_tangents(mesh);
    match file {
        Some(file) => {
            for (v, t) in mesh.vertices.iter_mut().zip(file) {
                let n = Vec3::from(v.normal);
                let d = (linear * Vec3::new(t[0], t[1], t[2])).reject_from_normalized(n);
                if d.length() > 1e-6 && d.is_finite() {
                    // Negated: glTF's bitangent points up the image, ours down (see gltf.rs).
                    let w = if (t[3] < 0.0) != mirrored { 1.0 } else { -1.0 };
                    let d = d.normalize();
                    v.tangent = [d.x, d.y, d.z, w];
                }
            }
        }
        None => mikktspace(mesh),
    }
}

/// Checks the component type and dimensions glTF allows for the attributes read here (the
/// crate's readers would reinterpret other data silently).
fn check_type(
    semantic: &gltf::Semantic,
    accessor: &gltf::Accessor,
    name: &str,
) -> Result<(), String> {
    use gltf::accessor::{DataType::*, Dimensions::*};
    let (t, d, normalized) = (
        accessor.data_type(),
        accessor.dimensions(),
        accessor.normalized(),
    );
    let ok = match semantic {
        gltf::Semantic::Positions | gltf::Semantic::Normals => t == F32 && d == Vec3,
        gltf::Semantic::Tangents => t == F32 && d == Vec4,
        gltf::Semantic::TexCoords(_) => {
            d == Vec2 && (t == F32 || (normalized && matches!(t, U8 | U16)))
        }
        _ => true,
    };
    if ok {
        Ok(())
    } else {
        Err(format!(
            "{name} (accessors[{}]): componentType {t:?} {d:?}{} is not allowed for this attribute",
            accessor.index(),
            if normalized { " normalized" } else { "" }
        ))
    }
}

/// Checks that `accessor` lies inside its buffer view and the view inside its buffer, so the
/// crate's readers (which slice without checking) cannot go out of bounds.
fn check_accessor(accessor: &gltf::Accessor, buffers: &[&[u8]], at: &str) -> Result<(), String> {
    let name = format!("{at} (accessors[{}])", accessor.index());
    if accessor.sparse().is_some() {
        return Err(format!("{name}: sparse accessors are not supported"));
    }
    let Some(view) = accessor.view() else {
        return Err(format!("{name}: no bufferView"));
    };
    let buffer = buffers.get(view.buffer().index()).ok_or_else(|| {
        format!(
            "{name}: bufferViews[{}] names a missing buffer",
            view.index()
        )
    })?;
    let view_end = view.offset().checked_add(view.length());
    if view_end.is_none_or(|end| end > buffer.len()) {
        return Err(format!(
            "{name}: bufferViews[{}] (offset {}, length {}) ends past its buffer ({} bytes)",
            view.index(),
            view.offset(),
            view.length(),
            buffer.len()
        ));
    }
    let size = accessor.size();
    let stride = view.stride().unwrap_or(size);
    let count = accessor.count();
    let needed = count
        .checked_sub(1)
        .map(|last| {
            last.checked_mul(stride)
                .and_then(|b| b.checked_add(accessor.offset()))
                .and_then(|b| b.checked_add(size))
        })
        .unwrap_or(Some(0));
    match needed {
        Some(bytes) if bytes <= view.length() && stride >= size => Ok(()),
        _ => Err(format!(
            "{name}: {count} elements of {size} bytes (stride {stride}, offset {}) do not fit bufferViews[{}] ({} bytes)",
            accessor.offset(),
            view.index(),
            view.length()
        )),
    }
}

/// MikkTSpace tangents (what glTF requires where a file has none), written over the mesh's
/// Gram-Schmidt directions for every corner the algorithm gives a frame to.
fn mikktspace(mesh: &mut Mesh) {
    struct Geometry<'a> {
        mesh: &'a mut Mesh,
    }
    impl bevy_mikktspace::Geometry for Geometry<'_> {
        fn num_faces(&self) -> usize {
            self.mesh.indices.len() / 3
        }
        fn num_vertices_of_face(&self, _face: usize) -> usize {
            3
        }
        fn position(&self, face: usize, vert: usize) -> [f32; 3] {
            self.mesh.vertices[self.mesh.indices[face * 3 + vert] as usize].position
        }
        fn normal(&self, face: usize, vert: usize) -> [f32; 3] {
            self.mesh.vertices[self.mesh.indices[face * 3 + vert] as usize].normal
        }
        fn tex_coord(&self, face: usize, vert: usize) -> [f32; 2] {
            self.mesh.vertices[self.mesh.indices[face * 3 + vert] as usize].uv
        }
        fn set_tangent(
            &mut self,
            tangent_space: Option<bevy_mikktspace::TangentSpace>,
            face: usize,
            vert: usize,
        ) {
            let Some(t) = tangent_space else { return };
            let v = &mut self.mesh.vertices[self.mesh.indices[face * 3 + vert] as usize];
            let n = Vec3::from(v.normal);
            let [x, y, z, w] = t.tangent_encoded();
            let d = Vec3::new(x, y, z).reject_from_normalized(n);
            if d.length() > 1e-6 && d.is_finite() {
                let d = d.normalize();
                v.tangent = [d.x, d.y, d.z, if w < 0.0 { -1.0 } else { 1.0 }];
            }
        }
    }
    let _ = bevy_mikktspace::generate_tangents(&mut Geometry { mesh });
}
