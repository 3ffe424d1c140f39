//! The debug messenger of the validation layer. It prints every warning and error to stderr and
//! counts them, so tests can assert that a run produced none.

use ash::vk;
use std::ffi::CStr;
use std::sync::atomic::{AtomicU32, Ordering};
use std::sync::Arc;

/// Counts of validation messages, shared between the messenger callback and whoever asks.
#[derive(Debug, Default)]
pub struct MessageCounts {
    errors: AtomicU32,
    warnings: AtomicU32,
}

impl MessageCounts {
    pub fn errors(&self) -> u32 {
        self.errors.load(Ordering::SeqCst)
    }
    pub fn warnings(&self) -> u32 {
        self.warnings.load(Ordering::SeqCst)
    }
}

/// Owns a `VkDebugUtilsMessengerEXT`.
pub struct DebugMessenger {
    loader: ash::ext::debug_utils::Instance,
    raw: vk::DebugUtilsMessengerEXT,
    /// Kept alive as long as the messenger: the callback's user data points into it.
    pub counts: Arc<MessageCounts>,
}

/// The create-info used both for the messenger and chained into `VkInstanceCreateInfo`, so messages
/// from instance creation and destruction are counted too.
pub fn messenger_info(
    counts: &Arc<MessageCounts>,
) -> vk::DebugUtilsMessengerCreateInfoEXT<'static> {
    vk::DebugUtilsMessengerCreateInfoEXT::default()
        .message_severity(
            vk::DebugUtilsMessageSeverityFlagsEXT::WARNING
                | vk::DebugUtilsMessageSeverityFlagsEXT::ERROR,
        )
        .message_type(
            vk::DebugUtilsMessageTypeFlagsEXT::GENERAL
                | vk::DebugUtilsMessageTypeFlagsEXT::VALIDATION
                | vk::DebugUtilsMessageTypeFlagsEXT::PERFORMANCE,
        )
        .pfn_user_callback(Some(callback))
        .user_data(Arc::as_ptr(counts) as *mut std::ffi::c_void)
}

impl DebugMessenger {
    pub fn new(
        entry: &ash::Entry,
        instance: &ash::Instance,
        counts: Arc<MessageCounts>,
    ) -> Result<Self, vk::Result> {
        let loader = ash::ext::debug_utils::Instance::new(entry, instance);
        let info = messenger_info(&counts);
        // SAFETY: `counts` outlives the messenger (it is a field of self, dropped after `raw`).
        let raw = unsafe { loader.create_debug_utils_messenger(&info, None)? };
        Ok(DebugMessenger {
            loader,
            raw,
            counts,
        })
    }
}

impl Drop for DebugMessenger {
    fn drop(&mut self) {
        // SAFETY: created by this loader; the instance is destroyed only after this drop.
        unsafe { self.loader.destroy_debug_utils_messenger(self.raw, None) };
    }
}

unsafe extern "system" fn callback(
    severity: vk::DebugUtilsMessageSeverityFlagsEXT,
    _types: vk::DebugUtilsMessageTypeFlagsEXT,
    data: *const vk::DebugUtilsMessengerCallbackDataEXT<'_>,
    user_data: *mut std::ffi::c_void,
) -> vk::Bool32 {
    // SAFETY: user_data is the `MessageCounts` that messenger_info was given, alive while the
    // messenger (or the instance it was chained into) exists.
    let counts = unsafe { &*(user_data as *const MessageCounts) };
    let message = if data.is_null() || unsafe { (*data).p_message.is_null() } {
        std::borrow::Cow::Borrowed("(no message)")
    } else {
        unsafe { CStr::from_ptr((*data).p_message) }.to_string_lossy()
    };
    let label = if severity.contains(vk::DebugUtilsMessageSeverityFlagsEXT::ERROR) {
        counts.errors.fetch_add(1, Ordering::SeqCst);
        "error"
    } else {
        counts.warnings.fetch_add(1, Ordering::SeqCst);
        "warning"
    };
    eprintln!("[vulkan {label}] {message}");
    vk::FALSE
}
