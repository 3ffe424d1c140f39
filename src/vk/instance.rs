//! The Vulkan instance: loader entry, optional validation layer and debug messenger.

use super::debug::{messenger_info, DebugMessenger, MessageCounts};
use super::{VkError, VkResult, VkResultExt};
use ash::vk;
use std::ffi::{c_char, CStr};
use std::sync::Arc;

pub const VALIDATION_LAYER: &CStr = c"VK_LAYER_KHRONOS_validation";

/// How to create the instance.
#[derive(Clone, Debug, Default)]
pub struct InstanceDesc {
    /// Turn on the Khronos validation layer and count its messages.
    pub validation: bool,
    /// Extra instance extensions, e.g. the surface extensions a window needs.
    pub extensions: Vec<&'static CStr>,
}

impl InstanceDesc {
    /// Validation on when asked, or when `TMTECHS_VALIDATE=1` is set.
    pub fn headless(validation: bool) -> Self {
        InstanceDesc {
            validation: validation || validation_from_env(),
            extensions: Vec::new(),
        }
    }
}

/// `TMTECHS_VALIDATE=1` (or any value but `0` and empty) turns validation on.
pub fn validation_from_env() -> bool {
    std::env::var("TMTECHS_VALIDATE").is_ok_and(|v| !v.is_empty() && v != "0")
}

/// Owns the `VkInstance` (and the messenger, destroyed first).
pub struct Instance {
    pub entry: ash::Entry,
    pub raw: ash::Instance,
    debug: Option<DebugMessenger>,
    /// The messenger chained into instance creation points here, also during `vkDestroyInstance`,
    /// so this lives until after the instance (fields drop after `Drop::drop`).
    _counts: Arc<MessageCounts>,
}

impl Instance {
    pub fn new(desc: &InstanceDesc) -> VkResult<Arc<Self>> {
        // SAFETY: loading the system's libvulkan; nothing else touches it concurrently.
        let entry = unsafe { ash::Entry::load()? };
        let app_info = vk::ApplicationInfo::default()
            .application_name(c"tmtechs")
            .engine_name(c"tmtechs")
            .api_version(vk::API_VERSION_1_3);

        let mut layers: Vec<*const c_char> = Vec::new();
        let mut extensions: Vec<*const c_char> =
            desc.extensions.iter().map(|e| e.as_ptr()).collect();
        if desc.validation {
            let available = unsafe { entry.enumerate_instance_layer_properties() }
                .call("vkEnumerateInstanceLayerProperties")?;
            let present = available
                .iter()
                .any(|l| l.layer_name_as_c_str().is_ok_and(|n| n == VALIDATION_LAYER));
            if !present {
                return Err(VkError::Unsupported(
                    "validation was asked for but VK_LAYER_KHRONOS_validation is not installed \
                     (on Debian: apt install vulkan-validationlayers)"
                        .into(),
                ));
            }
            layers.push(VALIDATION_LAYER.as_ptr());
            extensions.push(ash::ext::debug_utils::NAME.as_ptr());
        }

        let counts = Arc::new(MessageCounts::default());
        let mut chained = messenger_info(&counts);
        let mut info = vk::InstanceCreateInfo::default()
            .application_info(&app_info)
            .enabled_layer_names(&layers)
            .enabled_extension_names(&extensions);
        if desc.validation {
            info = info.push_next(&mut chained);
        }
        // SAFETY: all pointers in `info` outlive the call.
        let raw = unsafe { entry.create_instance(&info, None) }.call("vkCreateInstance")?;
        let debug = if desc.validation {
            match DebugMessenger::new(&entry, &raw, counts.clone()) {
                Ok(m) => Some(m),
                Err(result) => {
                    unsafe { raw.destroy_instance(None) };
                    return Err(VkError::Call {
                        call: "vkCreateDebugUtilsMessengerEXT",
                        result,
                    });
                }
            }
        } else {
            None
        };
        Ok(Arc::new(Instance {
            entry,
            raw,
            debug,
            _counts: counts,
        }))
    }

    /// The validation message counts, if validation is on. Keep the `Arc` to read them after the
    /// instance is gone (messages at destruction, such as leak reports, are counted too).
    pub fn validation_counts(&self) -> Option<Arc<MessageCounts>> {
        self.debug.as_ref().map(|d| d.counts.clone())
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        self.debug = None;
        // SAFETY: every child object holds an Arc<Instance>, so none is alive now.
        unsafe { self.raw.destroy_instance(None) };
    }
}
