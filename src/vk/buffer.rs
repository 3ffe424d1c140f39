//! Buffers with their memory. Host-visible buffers stay mapped for their whole life.

use super::device::Device;
use super::{VkResult, VkResultExt};
use ash::vk;
use gpu_allocator::vulkan::{Allocation, AllocationCreateDesc, AllocationScheme};
use gpu_allocator::MemoryLocation;
use std::sync::Arc;

/// How to create a buffer.
#[derive(Clone, Debug)]
pub struct BufferDesc {
    pub size: u64,
    pub usage: vk::BufferUsageFlags,
    pub location: MemoryLocation,
    /// Shown in allocation errors and leak reports.
    pub name: String,
}

impl BufferDesc {
    /// A host-visible uniform buffer, written every frame.
    pub fn uniform(size: u64, name: &str) -> Self {
        BufferDesc {
            size,
            usage: vk::BufferUsageFlags::UNIFORM_BUFFER,
            location: MemoryLocation::CpuToGpu,
            name: name.into(),
        }
    }

    /// A host-visible source of an upload.
    pub fn staging(size: u64, name: &str) -> Self {
        BufferDesc {
            size,
            usage: vk::BufferUsageFlags::TRANSFER_SRC,
            location: MemoryLocation::CpuToGpu,
            name: name.into(),
        }
    }

    /// A host-visible destination of a readback.
    pub fn readback(size: u64, name: &str) -> Self {
        BufferDesc {
            size,
            usage: vk::BufferUsageFlags::TRANSFER_DST,
            location: MemoryLocation::GpuToCpu,
            name: name.into(),
        }
    }

    /// A device-local buffer filled once through a staging copy (vertices, indices).
    pub fn device_local(size: u64, usage: vk::BufferUsageFlags, name: &str) -> Self {
        BufferDesc {
            size,
            usage: usage | vk::BufferUsageFlags::TRANSFER_DST,
            location: MemoryLocation::GpuOnly,
            name: name.into(),
        }
    }
}

/// Owns a `VkBuffer` and its allocation.
pub struct Buffer {
    device: Arc<Device>,
    pub raw: vk::Buffer,
    pub size: u64,
    allocation: Option<Allocation>,
}

impl Buffer {
    pub fn new(device: &Arc<Device>, desc: &BufferDesc) -> VkResult<Self> {
        let info = vk::BufferCreateInfo::default()
            .size(desc.size.max(1))
            .usage(desc.usage)
            .sharing_mode(vk::SharingMode::EXCLUSIVE);
        let raw = unsafe { device.raw.create_buffer(&info, None) }.call("vkCreateBuffer")?;
        let requirements = unsafe { device.raw.get_buffer_memory_requirements(raw) };
        let allocation = match device.allocate(&AllocationCreateDesc {
            name: &desc.name,
            requirements,
            location: desc.location,
            linear: true,
            allocation_scheme: AllocationScheme::GpuAllocatorManaged,
        }) {
            Ok(a) => a,
            Err(e) => {
                unsafe { device.raw.destroy_buffer(raw, None) };
                return Err(e);
            }
        };
        // SAFETY: the allocation satisfies the buffer's requirements and is not bound elsewhere.
        let bound = unsafe {
            device
                .raw
                .bind_buffer_memory(raw, allocation.memory(), allocation.offset())
        }
        .call("vkBindBufferMemory");
        if let Err(e) = bound {
            device.free(allocation);
            unsafe { device.raw.destroy_buffer(raw, None) };
            return Err(e);
        }
        Ok(Buffer {
            device: device.clone(),
            raw,
            size: desc.size,
            allocation: Some(allocation),
        })
    }

    /// A host-visible buffer holding `data`.
    /// Bytes of device memory the buffer occupies (its allocation).
    pub fn memory_bytes(&self) -> u64 {
        self.allocation.as_ref().map_or(0, |a| a.size())
    }

    pub fn with_data<T: Copy>(
        device: &Arc<Device>,
        desc: &BufferDesc,
        data: &[T],
    ) -> VkResult<Self> {
        let mut buffer = Buffer::new(device, desc)?;
        buffer.write(0, data);
        Ok(buffer)
    }

    /// Copies `data` into a mapped buffer at byte `offset`. Panics if the buffer is not host-visible
    /// or too small: both are programming errors.
    pub fn write<T: Copy>(&mut self, offset: usize, data: &[T]) {
        let bytes = as_bytes(data);
        let mapped = self
            .allocation
            .as_mut()
            .and_then(|a| a.mapped_slice_mut())
            .expect("Buffer::write on a buffer that is not host-visible");
        mapped[offset..offset + bytes.len()].copy_from_slice(bytes);
    }

    /// The mapped contents of a host-visible buffer.
    pub fn mapped(&self) -> &[u8] {
        let slice = self
            .allocation
            .as_ref()
            .and_then(|a| a.mapped_slice())
            .expect("Buffer::mapped on a buffer that is not host-visible");
        &slice[..self.size as usize]
    }
}

impl Drop for Buffer {
    fn drop(&mut self) {
        // SAFETY: the owner guarantees the GPU is done with the buffer (it waits on the fences of
        // every submission that used it before dropping).
        unsafe { self.device.raw.destroy_buffer(self.raw, None) };
        if let Some(a) = self.allocation.take() {
            self.device.free(a);
        }
    }
}

/// The bytes of a slice of plain data.
pub fn as_bytes<T: Copy>(data: &[T]) -> &[u8] {
    // SAFETY: T is Copy (plain data in our uses: #[repr(C)] structs of f32/u32); the slice is valid
    // for its full length in bytes.
    unsafe { std::slice::from_raw_parts(data.as_ptr() as *const u8, std::mem::size_of_val(data)) }
}
