//! Descriptor set layouts, pools and writes. Sets are allocated from a pool sized for the plan and
//! freed with it.

use super::device::Device;
use super::{VkResult, VkResultExt};
use ash::vk;
use std::sync::Arc;

/// Owns a `VkDescriptorSetLayout`.
pub struct DescriptorSetLayout {
    device: Arc<Device>,
    pub raw: vk::DescriptorSetLayout,
}

impl DescriptorSetLayout {
    /// Bindings numbered from 0 in order, each one descriptor, visible to `stages`.
    pub fn new(
        device: &Arc<Device>,
        types: &[vk::DescriptorType],
        stages: vk::ShaderStageFlags,
    ) -> VkResult<Self> {
        let bindings: Vec<_> = types
            .iter()
            .enumerate()
            .map(|(i, ty)| {
                vk::DescriptorSetLayoutBinding::default()
                    .binding(i as u32)
                    .descriptor_type(*ty)
                    .descriptor_count(1)
                    .stage_flags(stages)
            })
            .collect();
        let info = vk::DescriptorSetLayoutCreateInfo::default().bindings(&bindings);
        let raw = unsafe { device.raw.create_descriptor_set_layout(&info, None) }
            .call("vkCreateDescriptorSetLayout")?;
        Ok(DescriptorSetLayout {
            device: device.clone(),
            raw,
        })
    }
}

impl Drop for DescriptorSetLayout {
    fn drop(&mut self) {
        unsafe {
            self.device
                .raw
                .destroy_descriptor_set_layout(self.raw, None)
        };
    }
}

/// Owns a `VkDescriptorPool`; its sets die with it.
pub struct DescriptorPool {
    device: Arc<Device>,
    pub raw: vk::DescriptorPool,
}

impl DescriptorPool {
    pub fn new(
        device: &Arc<Device>,
        max_sets: u32,
        sizes: &[(vk::DescriptorType, u32)],
    ) -> VkResult<Self> {
        let sizes: Vec<_> = sizes
            .iter()
            .filter(|(_, n)| *n > 0)
            .map(|(ty, n)| vk::DescriptorPoolSize {
                ty: *ty,
                descriptor_count: *n,
            })
            .collect();
        let info = vk::DescriptorPoolCreateInfo::default()
            .max_sets(max_sets.max(1))
            .pool_sizes(&sizes);
        let raw = unsafe { device.raw.create_descriptor_pool(&info, None) }
            .call("vkCreateDescriptorPool")?;
        Ok(DescriptorPool {
            device: device.clone(),
            raw,
        })
    }

    pub fn allocate(&self, layout: &DescriptorSetLayout) -> VkResult<vk::DescriptorSet> {
        let layouts = [layout.raw];
        let info = vk::DescriptorSetAllocateInfo::default()
            .descriptor_pool(self.raw)
            .set_layouts(&layouts);
        let sets = unsafe { self.device.raw.allocate_descriptor_sets(&info) }
            .call("vkAllocateDescriptorSets")?;
        Ok(sets[0])
    }
}

impl Drop for DescriptorPool {
    fn drop(&mut self) {
        unsafe { self.device.raw.destroy_descriptor_pool(self.raw, None) };
    }
}

/// What one binding of a set points at.
pub enum Binding {
    Uniform(vk::Buffer, u64),
    Texture(vk::ImageView, vk::Sampler),
}

/// Writes bindings 0.. of `set` in order.
pub fn write_set(device: &Device, set: vk::DescriptorSet, bindings: &[Binding]) {
    let buffers: Vec<_> = bindings
        .iter()
        .map(|b| match b {
            Binding::Uniform(buffer, range) => [vk::DescriptorBufferInfo {
                buffer: *buffer,
                offset: 0,
                range: *range,
            }],
            Binding::Texture(..) => [vk::DescriptorBufferInfo::default()],
        })
        .collect();
    let images: Vec<_> = bindings
        .iter()
        .map(|b| match b {
            Binding::Texture(view, sampler) => [vk::DescriptorImageInfo {
                sampler: *sampler,
                image_view: *view,
                image_layout: vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL,
            }],
            Binding::Uniform(..) => [vk::DescriptorImageInfo::default()],
        })
        .collect();
    let writes: Vec<_> = bindings
        .iter()
        .enumerate()
        .map(|(i, b)| {
            let write = vk::WriteDescriptorSet::default()
                .dst_set(set)
                .dst_binding(i as u32);
            match b {
                Binding::Uniform(..) => write
                    .descriptor_type(vk::DescriptorType::UNIFORM_BUFFER)
                    .buffer_info(&buffers[i]),
                Binding::Texture(..) => write
                    .descriptor_type(vk::DescriptorType::COMBINED_IMAGE_SAMPLER)
                    .image_info(&images[i]),
            }
        })
        .collect();
    // SAFETY: the set is not in use by a pending command buffer (sets are written at creation).
    unsafe { device.raw.update_descriptor_sets(&writes, &[]) };
}
