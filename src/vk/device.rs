//! Physical-device choice and the logical device, with its one graphics queue and the GPU memory
//! allocator (gpu-allocator), which lives as long as the device and is torn down just before it.

use super::instance::Instance;
use super::{VkError, VkResult, VkResultExt};
use ash::vk;
use gpu_allocator::vulkan::{Allocation, AllocationCreateDesc, Allocator, AllocatorCreateDesc};
use std::ffi::CStr;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

/// What we know about one physical device, for choosing it and for reports.
#[derive(Clone, Debug)]
pub struct PhysicalDeviceInfo {
    pub raw: vk::PhysicalDevice,
    pub name: String,
    pub device_type: vk::PhysicalDeviceType,
    /// e.g. "llvmpipe" / "NVIDIA".
    pub driver_name: String,
    /// e.g. "Mesa 22.3.6 (LLVM 15.0.6)".
    pub driver_info: String,
    pub api_version: u32,
    pub limits: vk::PhysicalDeviceLimits,
    pub features: vk::PhysicalDeviceFeatures,
    /// A queue family with graphics (and so transfer) support.
    pub graphics_queue_family: Option<u32>,
    /// The size of the largest device-local memory heap, in bytes: what one scene's images and
    /// buffers must fit (a CPU device's heap is host memory).
    pub device_local_bytes: u64,
}

impl PhysicalDeviceInfo {
    pub fn api_version_string(&self) -> String {
        let v = self.api_version;
        format!(
            "{}.{}.{}",
            vk::api_version_major(v),
            vk::api_version_minor(v),
            vk::api_version_patch(v)
        )
    }

    pub fn type_name(&self) -> &'static str {
        match self.device_type {
            vk::PhysicalDeviceType::DISCRETE_GPU => "discrete GPU",
            vk::PhysicalDeviceType::INTEGRATED_GPU => "integrated GPU",
            vk::PhysicalDeviceType::VIRTUAL_GPU => "virtual GPU",
            vk::PhysicalDeviceType::CPU => "CPU",
            _ => "other",
        }
    }

    /// Why this device cannot run tmtechs, if it cannot.
    pub fn unusable_reason(&self) -> Option<String> {
        if self.api_version < vk::API_VERSION_1_3 {
            return Some(format!(
                "needs Vulkan 1.3 (dynamic rendering, synchronization2), has {}",
                self.api_version_string()
            ));
        }
        if self.graphics_queue_family.is_none() {
            return Some("has no graphics queue".into());
        }
        None
    }

    /// Preference order: discrete, integrated, virtual, CPU, other.
    fn rank(&self) -> u32 {
        match self.device_type {
            vk::PhysicalDeviceType::DISCRETE_GPU => 0,
            vk::PhysicalDeviceType::INTEGRATED_GPU => 1,
            vk::PhysicalDeviceType::VIRTUAL_GPU => 2,
            vk::PhysicalDeviceType::CPU => 3,
            _ => 4,
        }
    }
}

/// Every physical device the loader reports.
pub fn enumerate(instance: &Instance) -> VkResult<Vec<PhysicalDeviceInfo>> {
    let raw = &instance.raw;
    let devices = unsafe { raw.enumerate_physical_devices() }.call("vkEnumeratePhysicalDevices")?;
    Ok(devices
        .into_iter()
        .map(|pd| {
            let mut driver = vk::PhysicalDeviceDriverProperties::default();
            let mut props2 = vk::PhysicalDeviceProperties2::default().push_next(&mut driver);
            // SAFETY: pd comes from this instance; driver properties are core in 1.2, and the
            // loader fills what the device supports.
            unsafe { raw.get_physical_device_properties2(pd, &mut props2) };
            let props = props2.properties;
            let features = unsafe { raw.get_physical_device_features(pd) };
            let families = unsafe { raw.get_physical_device_queue_family_properties(pd) };
            // SAFETY: as above.
            let memory = unsafe { raw.get_physical_device_memory_properties(pd) };
            let device_local_bytes = memory.memory_heaps[..memory.memory_heap_count as usize]
                .iter()
                .filter(|h| h.flags.contains(vk::MemoryHeapFlags::DEVICE_LOCAL))
                .map(|h| h.size)
                .max()
                .unwrap_or(0);
            let graphics_queue_family = families
                .iter()
                .position(|f| f.queue_flags.contains(vk::QueueFlags::GRAPHICS))
                .map(|i| i as u32);
            PhysicalDeviceInfo {
                raw: pd,
                name: cstr(props.device_name_as_c_str()),
                device_type: props.device_type,
                driver_name: cstr(driver.driver_name_as_c_str()),
                driver_info: cstr(driver.driver_info_as_c_str()),
                api_version: props.api_version,
                limits: props.limits,
                features,
                graphics_queue_family,
                device_local_bytes,
            }
        })
        .collect())
}

fn cstr(s: Result<&CStr, std::ffi::FromBytesUntilNulError>) -> String {
    s.map(|c| c.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// Picks a device: the first whose name contains `substring` (case-insensitive), else the most
/// preferred usable one.
pub fn pick(
    devices: &[PhysicalDeviceInfo],
    substring: Option<&str>,
) -> VkResult<PhysicalDeviceInfo> {
    if let Some(sub) = substring {
        let sub_lower = sub.to_lowercase();
        let found = devices
            .iter()
            .find(|d| d.name.to_lowercase().contains(&sub_lower))
            .ok_or_else(|| {
                VkError::Unsupported(format!(
                    "no Vulkan device name contains `{sub}` (have: {}); `tmtechs devices` lists them",
                    devices.iter().map(|d| d.name.as_str()).collect::<Vec<_>>().join(", ")
                ))
            })?;
        if let Some(reason) = found.unusable_reason() {
            return Err(VkError::Unsupported(format!(
                "device `{}` {reason}",
                found.name
            )));
        }
        return Ok(found.clone());
    }
    devices
        .iter()
        .filter(|d| d.unusable_reason().is_none())
        .min_by_key(|d| d.rank())
        .cloned()
        .ok_or_else(|| {
            if devices.is_empty() {
                VkError::Unsupported(
                    "no Vulkan device found (on a machine without a GPU: apt install mesa-vulkan-drivers for lavapipe)".into(),
                )
            } else {
                VkError::Unsupported(format!(
                    "no usable Vulkan device: {}",
                    devices
                        .iter()
                        .map(|d| format!("{} {}", d.name, d.unusable_reason().unwrap_or_default()))
                        .collect::<Vec<_>>()
                        .join("; ")
                ))
            }
        })
}

/// How to create the logical device.
#[derive(Clone, Debug, Default)]
pub struct DeviceDesc {
    /// `--device SUBSTRING`.
    pub name_filter: Option<String>,
    /// Device extensions beyond the core set, e.g. `VK_KHR_swapchain` for the viewer.
    pub extensions: Vec<&'static CStr>,
}

/// Optional features that were present and enabled.
#[derive(Clone, Copy, Debug, Default)]
pub struct EnabledFeatures {
    pub tessellation: bool,
    pub wireframe: bool,
    pub pipeline_statistics: bool,
    pub anisotropy: bool,
    /// Colour attachments with blend states of their own (a blended pipeline that also writes the
    /// measurement's integer attachments, which cannot blend).
    pub independent_blend: bool,
    /// BC1-BC7 block-compressed textures (`textureCompressionBC`).
    pub texture_compression_bc: bool,
}

/// Owns the `VkDevice` and the allocator.
pub struct Device {
    pub instance: Arc<Instance>,
    pub physical: PhysicalDeviceInfo,
    pub raw: ash::Device,
    pub queue: vk::Queue,
    pub queue_family: u32,
    pub features: EnabledFeatures,
    /// Shared with the viewer's egui renderer, which must be dropped before the device. `None`
    /// only during drop.
    allocator: Mutex<Option<Arc<Mutex<Allocator>>>>,
    /// `wait_idle` calls so far: a full stall of the queue, which the viewer counts to show that
    /// a parameter change keeps its frames in flight.
    wait_idle_calls: AtomicU64,
}

impl Device {
    pub fn new(instance: Arc<Instance>, desc: &DeviceDesc) -> VkResult<Arc<Self>> {
        let devices = enumerate(&instance)?;
        let physical = pick(&devices, desc.name_filter.as_deref())?;
        let queue_family = physical.graphics_queue_family.expect("checked by pick");

        let supported = physical.features;
        let features = EnabledFeatures {
            tessellation: supported.tessellation_shader == vk::TRUE,
            wireframe: supported.fill_mode_non_solid == vk::TRUE,
            pipeline_statistics: supported.pipeline_statistics_query == vk::TRUE,
            anisotropy: supported.sampler_anisotropy == vk::TRUE,
            independent_blend: supported.independent_blend == vk::TRUE,
            texture_compression_bc: supported.texture_compression_bc == vk::TRUE,
        };
        let core = vk::PhysicalDeviceFeatures::default()
            .tessellation_shader(features.tessellation)
            .fill_mode_non_solid(features.wireframe)
            .pipeline_statistics_query(features.pipeline_statistics)
            .sampler_anisotropy(features.anisotropy)
            .independent_blend(features.independent_blend)
            .texture_compression_bc(features.texture_compression_bc);
        let mut v13 = vk::PhysicalDeviceVulkan13Features::default()
            .dynamic_rendering(true)
            .synchronization2(true)
            // SPIR-V 1.6 (our shaders' target) compiles `discard` to OpDemoteToHelperInvocation.
            .shader_demote_to_helper_invocation(true);
        let mut features2 = vk::PhysicalDeviceFeatures2::default()
            .features(core)
            .push_next(&mut v13);

        let priorities = [1.0f32];
        let queue_info = [vk::DeviceQueueCreateInfo::default()
            .queue_family_index(queue_family)
            .queue_priorities(&priorities)];
        let extensions: Vec<_> = desc.extensions.iter().map(|e| e.as_ptr()).collect();
        let info = vk::DeviceCreateInfo::default()
            .queue_create_infos(&queue_info)
            .enabled_extension_names(&extensions)
            .push_next(&mut features2);
        // SAFETY: physical comes from this instance; the info's pointers outlive the call.
        let raw = unsafe { instance.raw.create_device(physical.raw, &info, None) }
            .call("vkCreateDevice")?;
        let queue = unsafe { raw.get_device_queue(queue_family, 0) };

        let allocator = Allocator::new(&AllocatorCreateDesc {
            instance: instance.raw.clone(),
            device: raw.clone(),
            physical_device: physical.raw,
            debug_settings: Default::default(),
            buffer_device_address: false,
            allocation_sizes: Default::default(),
        });
        let allocator = match allocator {
            Ok(a) => a,
            Err(source) => {
                unsafe { raw.destroy_device(None) };
                return Err(VkError::Allocation {
                    name: "allocator".into(),
                    source,
                });
            }
        };
        Ok(Arc::new(Device {
            instance,
            physical,
            raw,
            queue,
            queue_family,
            features,
            allocator: Mutex::new(Some(Arc::new(Mutex::new(allocator)))),
            wait_idle_calls: AtomicU64::new(0),
        }))
    }

    /// The allocator, for a library that allocates on its own (egui's renderer). Whoever holds
    /// it must drop it before the device.
    pub fn allocator(&self) -> Arc<Mutex<Allocator>> {
        let guard = self.allocator.lock().unwrap_or_else(|e| e.into_inner());
        guard.clone().expect("allocator alive while the device is")
    }

    /// Allocates device memory for a resource.
    pub fn allocate(&self, desc: &AllocationCreateDesc<'_>) -> VkResult<Allocation> {
        let allocator = self.allocator();
        let mut allocator = allocator.lock().unwrap_or_else(|e| e.into_inner());
        allocator
            .allocate(desc)
            .map_err(|source| VkError::Allocation {
                name: desc.name.to_string(),
                source,
            })
    }

    /// Returns memory to the allocator. Errors here mean a double free: a bug, reported on stderr.
    pub fn free(&self, allocation: Allocation) {
        let allocator = self.allocator();
        let mut allocator = allocator.lock().unwrap_or_else(|e| e.into_inner());
        if let Err(e) = allocator.free(allocation) {
            eprintln!("tmtechs: freeing GPU memory failed: {e}");
        }
    }

    /// Bytes of device memory currently allocated through the allocator.
    pub fn allocated_bytes(&self) -> u64 {
        let allocator = self.allocator();
        let allocator = allocator.lock().unwrap_or_else(|e| e.into_inner());
        allocator.generate_report().total_allocated_bytes
    }

    /// Waits until the queue is idle (used before teardown and for readbacks).
    pub fn wait_idle(&self) -> VkResult<()> {
        self.wait_idle_calls.fetch_add(1, Ordering::Relaxed);
        unsafe { self.raw.device_wait_idle() }.call("vkDeviceWaitIdle")
    }

    /// How many times [`Device::wait_idle`] has been called.
    pub fn wait_idle_calls(&self) -> u64 {
        self.wait_idle_calls.load(Ordering::Relaxed)
    }
}

impl Drop for Device {
    fn drop(&mut self) {
        // SAFETY: every resource holds an Arc<Device>, so none is alive; wait for in-flight work,
        // drop the allocator (which reports leaks), then destroy the device.
        unsafe {
            let _ = self.raw.device_wait_idle();
        }
        let allocator = self
            .allocator
            .get_mut()
            .unwrap_or_else(|e| e.into_inner())
            .take();
        if allocator.as_ref().is_some_and(|a| Arc::strong_count(a) > 1) {
            eprintln!("tmtechs: the GPU allocator outlives its device (a holder was not dropped)");
        }
        drop(allocator);
        unsafe { self.raw.destroy_device(None) };
    }
}
