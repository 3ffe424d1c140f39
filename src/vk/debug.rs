//! The debug messenger of the validation layer. It prints every warning and error to stderr and
//! counts them, so tests can assert that a run produced none.
//!
//! Only the validation layer's own messages count. The loader reports through the same messenger
//! (it names its messages "Loader Message"): setting `VK_INSTANCE_LAYERS` makes it warn that the
//! variable is defined, which says nothing about our use of Vulkan, so loader messages are printed
//! as notices and not counted. Everything else of severity warning or error counts, leak reports
//! at device destruction included.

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
    /// Validation errors so far.
    pub fn errors(&self) -> u32 {
        self.errors.load(Ordering::SeqCst)
    }
    /// Validation warnings so far (loader notices excluded).
    pub fn warnings(&self) -> u32 {
        self.warnings.load(Ordering::SeqCst)
    }
}

/// How a message of the messenger is treated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MessageClass {
    /// A validation error: counted, fails tests and `--validate` runs.
    Error,
    /// A validation (or performance) warning: counted likewise.
    Warning,
    /// The loader speaking (e.g. "env var defined" when `VK_INSTANCE_LAYERS` is set): printed only.
    Notice,
}

/// The id name the Khronos loader gives every message it sends through a debug messenger.
pub const LOADER_MESSAGE_ID: &str = "Loader Message";

/// Classifies a message by its severity and id name (`pMessageIdName`, absent for some layers).
pub fn classify(
    severity: vk::DebugUtilsMessageSeverityFlagsEXT,
    id_name: Option<&str>,
) -> MessageClass {
    if id_name == Some(LOADER_MESSAGE_ID) {
        MessageClass::Notice
    } else if severity.contains(vk::DebugUtilsMessageSeverityFlagsEXT::ERROR) {
        MessageClass::Error
    } else {
        MessageClass::Warning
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
    // SAFETY: the strings of the callback data are valid, NUL-terminated C strings for the
    // duration of the call (or null).
    let text = |p: *const std::ffi::c_char| {
        (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy())
    };
    let (message, id_name) = if data.is_null() {
        (None, None)
    } else {
        let data = unsafe { &*data };
        (text(data.p_message), text(data.p_message_id_name))
    };
    let label = match classify(severity, id_name.as_deref()) {
        MessageClass::Error => {
            counts.errors.fetch_add(1, Ordering::SeqCst);
            "error"
        }
        MessageClass::Warning => {
            counts.warnings.fetch_add(1, Ordering::SeqCst);
            "warning"
        }
        MessageClass::Notice => "loader notice (not counted)",
    };
    let message = message.as_deref().unwrap_or("(no message)");
    eprintln!("[vulkan {label}] {message}");
    vk::FALSE
}

#[cfg(test)]
mod tests {
    use super::*;
    use vk::DebugUtilsMessageSeverityFlagsEXT as Severity;

    #[test]
    fn loader_messages_are_notices_and_layer_messages_count() {
        assert_eq!(
            classify(Severity::WARNING, Some(LOADER_MESSAGE_ID)),
            MessageClass::Notice
        );
        assert_eq!(
            classify(Severity::ERROR, Some(LOADER_MESSAGE_ID)),
            MessageClass::Notice
        );
        assert_eq!(
            classify(Severity::WARNING, Some("BestPractices-vkCreateInstance")),
            MessageClass::Warning
        );
        assert_eq!(
            classify(Severity::ERROR, Some("VUID-vkDestroyDevice-device-05137")),
            MessageClass::Error
        );
        assert_eq!(classify(Severity::ERROR, None), MessageClass::Error);
        assert_eq!(classify(Severity::WARNING, None), MessageClass::Warning);
    }
}
