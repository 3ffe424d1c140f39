//! The window's surface and swapchain: creation, recreation (resize, out of date, suboptimal),
//! acquisition and presentation. `VK_ERROR_OUT_OF_DATE_KHR` and `VK_SUBOPTIMAL_KHR` are expected
//! results, mapped to "recreate" rather than errors.

use super::device::Device;
use super::instance::Instance;
use super::{VkError, VkResult, VkResultExt};
use ash::vk;
use raw_window_handle::{HasDisplayHandle, HasWindowHandle};
use std::sync::Arc;

/// Owns a `VkSurfaceKHR`.
pub struct Surface {
    /// The surface must be destroyed before its instance.
    _instance: Arc<Instance>,
    pub loader: ash::khr::surface::Instance,
    pub raw: vk::SurfaceKHR,
}

impl Surface {
    pub fn new(
        instance: &Arc<Instance>,
        window: &(impl HasDisplayHandle + HasWindowHandle),
    ) -> VkResult<Self> {
        let display = window
            .display_handle()
            .map_err(|e| VkError::Unsupported(format!("no display handle: {e}")))?;
        let handle = window
            .window_handle()
            .map_err(|e| VkError::Unsupported(format!("no window handle: {e}")))?;
        // SAFETY: the handles are valid for the window's lifetime, which outlives the surface (the
        // viewer drops the surface before the window).
        let raw = unsafe {
            ash_window::create_surface(
                &instance.entry,
                &instance.raw,
                display.as_raw(),
                handle.as_raw(),
                None,
            )
        }
        .call("vkCreate*SurfaceKHR")?;
        Ok(Surface {
            _instance: instance.clone(),
            loader: ash::khr::surface::Instance::new(&instance.entry, &instance.raw),
            raw,
        })
    }

    /// The instance extensions a window of this display needs.
    pub fn required_extensions(
        display: &impl HasDisplayHandle,
    ) -> VkResult<Vec<&'static std::ffi::CStr>> {
        let display = display
            .display_handle()
            .map_err(|e| VkError::Unsupported(format!("no display handle: {e}")))?;
        let names = ash_window::enumerate_required_extensions(display.as_raw())
            .call("vkEnumerateInstanceExtensionProperties")?;
        // SAFETY: ash_window returns pointers to static C strings.
        Ok(names
            .iter()
            .map(|p| unsafe { std::ffi::CStr::from_ptr(*p) })
            .collect())
    }
}

impl Drop for Surface {
    fn drop(&mut self) {
        unsafe { self.loader.destroy_surface(self.raw, None) };
    }
}

/// How frames reach the screen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PresentMode {
    /// Vsync, always available.
    Fifo,
    /// Vsync without blocking, where available.
    Mailbox,
    /// No vsync, where available.
    Immediate,
}

impl PresentMode {
    pub const ALL: [PresentMode; 3] = [
        PresentMode::Fifo,
        PresentMode::Mailbox,
        PresentMode::Immediate,
    ];

    pub fn name(self) -> &'static str {
        match self {
            PresentMode::Fifo => "FIFO (vsync)",
            PresentMode::Mailbox => "MAILBOX",
            PresentMode::Immediate => "IMMEDIATE (no vsync)",
        }
    }

    fn raw(self) -> vk::PresentModeKHR {
        match self {
            PresentMode::Fifo => vk::PresentModeKHR::FIFO,
            PresentMode::Mailbox => vk::PresentModeKHR::MAILBOX,
            PresentMode::Immediate => vk::PresentModeKHR::IMMEDIATE,
        }
    }
}

/// Owns a `VkSwapchainKHR`, views of its images, and one "rendering finished" semaphore per image.
pub struct Swapchain {
    device: Arc<Device>,
    loader: ash::khr::swapchain::Device,
    pub raw: vk::SwapchainKHR,
    pub images: Vec<vk::Image>,
    pub views: Vec<vk::ImageView>,
    /// Signalled by the frame that drew image i, waited on by its presentation.
    pub rendered: Vec<vk::Semaphore>,
    pub format: vk::Format,
    pub extent: vk::Extent2D,
    pub present_mode: PresentMode,
    /// Images can be copied out (screenshots).
    pub transfer_src: bool,
}

/// What `acquire` found.
pub enum Acquired {
    Image(u32),
    /// The swapchain does not match the surface any more: recreate it and try again.
    OutOfDate,
}

/// What the surface offers the device: its capabilities, formats and present modes.
struct SurfaceSupport {
    caps: vk::SurfaceCapabilitiesKHR,
    formats: Vec<vk::SurfaceFormatKHR>,
    modes: Vec<vk::PresentModeKHR>,
}

impl SurfaceSupport {
    /// Refuses a device that cannot present to the surface, then asks for what the surface offers.
    fn query(device: &Device, surface: &Surface) -> VkResult<Self> {
        let pd = device.physical.raw;
        let supported = unsafe {
            surface
                .loader
                .get_physical_device_surface_support(pd, device.queue_family, surface.raw)
        }
        .call("vkGetPhysicalDeviceSurfaceSupportKHR")?;
        if !supported {
            return Err(VkError::Unsupported(format!(
                "device `{}` cannot present to this window",
                device.physical.name
            )));
        }
        let caps = unsafe {
            surface
                .loader
                .get_physical_device_surface_capabilities(pd, surface.raw)
        }
        .call("vkGetPhysicalDeviceSurfaceCapabilitiesKHR")?;
        let formats = unsafe {
            surface
                .loader
                .get_physical_device_surface_formats(pd, surface.raw)
        }
        .call("vkGetPhysicalDeviceSurfaceFormatsKHR")?;
        let modes = unsafe {
            surface
                .loader
                .get_physical_device_surface_present_modes(pd, surface.raw)
        }
        .call("vkGetPhysicalDeviceSurfacePresentModesKHR")?;
        Ok(SurfaceSupport {
            caps,
            formats,
            modes,
        })
    }
}

/// The swapchain's format: an 8-bit sRGB one where offered, else the surface's first.
fn choose_format(formats: &[vk::SurfaceFormatKHR]) -> VkResult<vk::SurfaceFormatKHR> {
    // sRGB formats let the hardware encode what the post pass writes linearly.
    formats
        .iter()
        .find(|f| {
            matches!(
                f.format,
                vk::Format::B8G8R8A8_SRGB | vk::Format::R8G8B8A8_SRGB
            ) && f.color_space == vk::ColorSpaceKHR::SRGB_NONLINEAR
        })
        .or(formats.first())
        .copied()
        .ok_or_else(|| VkError::Unsupported("the surface offers no formats".into()))
}

/// The swapchain's extent: the surface's own, or the window's size clamped to what it allows.
fn choose_extent(caps: &vk::SurfaceCapabilitiesKHR, size: (u32, u32)) -> vk::Extent2D {
    if caps.current_extent.width != u32::MAX {
        caps.current_extent
    } else {
        vk::Extent2D {
            width: size
                .0
                .clamp(caps.min_image_extent.width, caps.max_image_extent.width),
            height: size
                .1
                .clamp(caps.min_image_extent.height, caps.max_image_extent.height),
        }
    }
}

impl Swapchain {
    /// `size` is the window's inner size, used where the surface leaves the extent to us.
    /// `old` is the swapchain being replaced, if any.
    pub fn new(
        device: &Arc<Device>,
        surface: &Surface,
        size: (u32, u32),
        wanted: PresentMode,
        old: Option<&Swapchain>,
    ) -> VkResult<Self> {
        let SurfaceSupport {
            caps,
            formats,
            modes,
        } = SurfaceSupport::query(device, surface)?;
        let format = choose_format(&formats)?;
        let present_mode = if modes.contains(&wanted.raw()) {
            wanted
        } else {
            PresentMode::Fifo
        };
        let extent = choose_extent(&caps, size);
        let mut count = caps.min_image_count + 1;
        if caps.max_image_count > 0 {
            count = count.min(caps.max_image_count);
        }
        let transfer_src = caps
            .supported_usage_flags
            .contains(vk::ImageUsageFlags::TRANSFER_SRC);
        let mut usage = vk::ImageUsageFlags::COLOR_ATTACHMENT;
        if transfer_src {
            usage |= vk::ImageUsageFlags::TRANSFER_SRC;
        }
        let info = vk::SwapchainCreateInfoKHR::default()
            .surface(surface.raw)
            .min_image_count(count)
            .image_format(format.format)
            .image_color_space(format.color_space)
            .image_extent(extent)
            .image_array_layers(1)
            .image_usage(usage)
            .image_sharing_mode(vk::SharingMode::EXCLUSIVE)
            .pre_transform(caps.current_transform)
            .composite_alpha(vk::CompositeAlphaFlagsKHR::OPAQUE)
            .present_mode(present_mode.raw())
            .clipped(true)
            .old_swapchain(old.map_or(vk::SwapchainKHR::null(), |o| o.raw));
        let loader = ash::khr::swapchain::Device::new(&device.instance.raw, &device.raw);
        let raw = unsafe { loader.create_swapchain(&info, None) }.call("vkCreateSwapchainKHR")?;
        let mut swapchain = Swapchain {
            device: device.clone(),
            loader,
            raw,
            images: Vec::new(),
            views: Vec::new(),
            rendered: Vec::new(),
            format: format.format,
            extent,
            present_mode,
            transfer_src,
        };
        // From here on Drop cleans up what exists.
        swapchain.create_image_views()?;
        Ok(swapchain)
    }

    /// Gets the swapchain's images and creates, per image, a colour view and a "rendering
    /// finished" semaphore.
    fn create_image_views(&mut self) -> VkResult<()> {
        let device = &self.device;
        self.images = unsafe { self.loader.get_swapchain_images(self.raw) }
            .call("vkGetSwapchainImagesKHR")?;
        for image in self.images.clone() {
            let view_info = vk::ImageViewCreateInfo::default()
                .image(image)
                .view_type(vk::ImageViewType::TYPE_2D)
                .format(self.format)
                .subresource_range(vk::ImageSubresourceRange {
                    aspect_mask: vk::ImageAspectFlags::COLOR,
                    base_mip_level: 0,
                    level_count: 1,
                    base_array_layer: 0,
                    layer_count: 1,
                });
            let view = unsafe { device.raw.create_image_view(&view_info, None) }
                .call("vkCreateImageView")?;
            self.views.push(view);
            let semaphore = unsafe {
                device
                    .raw
                    .create_semaphore(&vk::SemaphoreCreateInfo::default(), None)
            }
            .call("vkCreateSemaphore")?;
            self.rendered.push(semaphore);
        }
        Ok(())
    }

    /// Acquires the next image, signalling `ready` when it can be drawn into.
    pub fn acquire(&self, ready: vk::Semaphore) -> VkResult<Acquired> {
        match unsafe {
            self.loader
                .acquire_next_image(self.raw, u64::MAX, ready, vk::Fence::null())
        } {
            // A suboptimal image is still drawn and presented; `present` asks for recreation.
            Ok((index, _suboptimal)) => Ok(Acquired::Image(index)),
            Err(vk::Result::ERROR_OUT_OF_DATE_KHR) => Ok(Acquired::OutOfDate),
            Err(result) => Err(VkError::Call {
                call: "vkAcquireNextImageKHR",
                result,
            }),
        }
    }

    /// Presents image `index` once its `rendered` semaphore is signalled. Returns `true` when the
    /// swapchain should be recreated (out of date or suboptimal).
    pub fn present(&self, index: u32) -> VkResult<bool> {
        let waits = [self.rendered[index as usize]];
        let swapchains = [self.raw];
        let indices = [index];
        let info = vk::PresentInfoKHR::default()
            .wait_semaphores(&waits)
            .swapchains(&swapchains)
            .image_indices(&indices);
        match unsafe { self.loader.queue_present(self.device.queue, &info) } {
            Ok(suboptimal) => Ok(suboptimal),
            Err(vk::Result::ERROR_OUT_OF_DATE_KHR) => Ok(true),
            Err(result) => Err(VkError::Call {
                call: "vkQueuePresentKHR",
                result,
            }),
        }
    }
}

impl Drop for Swapchain {
    fn drop(&mut self) {
        // SAFETY: the viewer waits for the device to be idle before dropping a swapchain.
        unsafe {
            for s in &self.rendered {
                self.device.raw.destroy_semaphore(*s, None);
            }
            for v in &self.views {
                self.device.raw.destroy_image_view(*v, None);
            }
            self.loader.destroy_swapchain(self.raw, None);
        }
    }
}
