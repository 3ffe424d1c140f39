//! A mesh in device memory: vertex and index buffers filled through a staging copy. Each vertex
//! carries its position's displacement attributes beside its own (`geometry::weld`), so that the
//! displacement techniques move split copies of a position alike.

use crate::geometry::weld::{weld, Weld};
use crate::model::mesh::{Mesh, Vertex};
use crate::vk::pipeline::VertexLayout;
use crate::vk::{Buffer, BufferDesc, Commands, Device, VkResult};
use ash::vk;
use std::sync::Arc;

/// Owns a mesh's buffers.
pub struct GpuMesh {
    pub vertices: Buffer,
    pub indices: Buffer,
    pub index_count: u32,
}

/// One vertex as the surface pass reads it.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct GpuVertex {
    pub vertex: Vertex,
    pub weld: Weld,
}

impl GpuMesh {
    /// `welded`: find each position's displacement attributes (the scene displaces this mesh);
    /// otherwise every vertex gets its own (cheaper for meshes that are never displaced).
    pub fn upload(
        device: &Arc<Device>,
        commands: &mut Commands,
        mesh: &Mesh,
        welded: bool,
        name: &str,
    ) -> VkResult<Self> {
        let welds = match welded {
            true => weld(mesh),
            false => mesh.vertices.iter().map(Weld::own).collect(),
        };
        let gpu_vertices: Vec<GpuVertex> = mesh
            .vertices
            .iter()
            .zip(welds)
            .map(|(&vertex, weld)| GpuVertex { vertex, weld })
            .collect();
        let vertices = upload_buffer(
            device,
            commands,
            &gpu_vertices,
            vk::BufferUsageFlags::VERTEX_BUFFER,
            &format!("{name} vertices"),
        )?;
        let indices = upload_buffer(
            device,
            commands,
            &mesh.indices,
            vk::BufferUsageFlags::INDEX_BUFFER,
            &format!("{name} indices"),
        )?;
        Ok(GpuMesh {
            vertices,
            indices,
            index_count: mesh.indices.len() as u32,
        })
    }
}

fn upload_buffer<T: Copy>(
    device: &Arc<Device>,
    commands: &mut Commands,
    data: &[T],
    usage: vk::BufferUsageFlags,
    name: &str,
) -> VkResult<Buffer> {
    let size = std::mem::size_of_val(data) as u64;
    let staging = Buffer::with_data(device, &BufferDesc::staging(size, name), data)?;
    let buffer = Buffer::new(device, &BufferDesc::device_local(size, usage, name))?;
    commands.run_once(|cmd| unsafe {
        device.raw.cmd_copy_buffer(
            cmd,
            staging.raw,
            buffer.raw,
            &[vk::BufferCopy {
                src_offset: 0,
                dst_offset: 0,
                size: size.max(1),
            }],
        )
    })?;
    Ok(buffer)
}

/// The vertex input of `GpuVertex`, matching `glsl/surface.vert`'s locations.
pub fn vertex_layout() -> VertexLayout {
    let offset = |f: usize| f as u32;
    let weld = |f: usize| (std::mem::offset_of!(GpuVertex, weld) + f) as u32;
    VertexLayout {
        stride: std::mem::size_of::<GpuVertex>() as u32,
        attributes: vec![
            (
                0,
                vk::Format::R32G32B32_SFLOAT,
                offset(std::mem::offset_of!(Vertex, position)),
            ),
            (
                1,
                vk::Format::R32G32B32_SFLOAT,
                offset(std::mem::offset_of!(Vertex, normal)),
            ),
            (
                2,
                vk::Format::R32G32_SFLOAT,
                offset(std::mem::offset_of!(Vertex, uv)),
            ),
            (
                3,
                vk::Format::R32G32B32A32_SFLOAT,
                offset(std::mem::offset_of!(Vertex, tangent)),
            ),
            (
                4,
                vk::Format::R32_SFLOAT,
                offset(std::mem::offset_of!(Vertex, uv_length)),
            ),
            (
                5,
                vk::Format::R32G32B32_SFLOAT,
                weld(std::mem::offset_of!(Weld, normal)),
            ),
            (
                6,
                vk::Format::R32G32_SFLOAT,
                weld(std::mem::offset_of!(Weld, uv)),
            ),
            (
                8,
                vk::Format::R32G32B32A32_SFLOAT,
                offset(std::mem::offset_of!(Vertex, colour)),
            ),
            (
                7,
                vk::Format::R32G32_SFLOAT,
                weld(std::mem::offset_of!(Weld, uv_length)),
            ),
        ],
    }
}
